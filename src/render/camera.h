// Cameras: chase (spring-damped), bumper, orbit, free (WASD + mouse look) and trackside (TV cameras along the
// track); C cycles. Plus the matrix helpers (look-at, perspective) the renderer uses for every view.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <vector>

namespace apex {

struct CameraPose {
  Eigen::Vector3f eye{0, 0, 2}, target{1, 0, 2}, up{0, 0, 1};
  float fov_deg = 60.0f;
};

Eigen::Matrix4f look_at(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up);
/// OpenGL clip space (z in [-1, 1]).
Eigen::Matrix4f perspective(float fov_y_deg, float aspect, float near_m, float far_m);
Eigen::Matrix4f orthographic(float half_w, float half_h, float near_m, float far_m);

/// The rear-view mirror's camera for a car whose CG is at `cg` with orientation `q`: at the driver's eye point
/// (0.4 m behind and 0.7 m above the CG, about 1.15 m above the road), looking back along the car and 2 deg
/// down, with vertical field `fov_deg`. The renderer draws the mirror without the car.
CameraPose mirror_camera(const Eigen::Vector3f& cg, const Eigen::Quaternionf& q, float fov_deg);

/// What a camera follows: the car body's pose and velocity (world).
struct CameraSubject {
  Eigen::Vector3f position{0, 0, 0};
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  Eigen::Vector3f velocity{0, 0, 0};
};

/// Free-camera and orbit controls for one frame.
struct CameraControls {
  float forward = 0, right = 0, up = 0;  ///< [-1..1] WASD (+ R/F)
  float yaw_delta = 0, pitch_delta = 0;  ///< [rad] mouse look
  bool fast = false;                     ///< shift
};

/// TV-style cameras at fixed points beside the track: one every `spacing` along its line, on the outside of the
/// bend there (the left on a straight), `offset` beside the line and `height` above it, or above the ground there
/// where that is higher (a hillside beside the road: never inside it). The live one is the
/// nearest to the car, a camera ahead of it counting as nearer than one behind, and it stays live until another is
/// clearly nearer (no flicker between two at the same distance); it looks at the car with a zoom that keeps the car
/// the same size in the frame at any distance.
class TracksideCameras {
 public:
  static constexpr float kFramedHeight = 12.0f;  ///< [m] the height of the scene the frame shows at the car
  static constexpr float kMinFov = 3.0f, kMaxFov = 55.0f;  ///< [deg] the zoom's range

  /// The highest ground [m] under (x, y) at most z [m] high, or NaN where there is none.
  using GroundHeight = std::function<float(float x, float y, float z)>;
  /// `line`: the track's centreline or racing line [m] (world, in driving order; closed or not). `ground`
  /// (optional): the ground under each camera, searched from 100 m above where the line would put it.
  explicit TracksideCameras(const std::vector<Eigen::Vector3f>& line, float spacing = 120.0f, float offset = 14.0f,
                            float height = 5.0f, const GroundHeight& ground = {});
  bool empty() const { return positions_.empty(); }
  const std::vector<Eigen::Vector3f>& positions() const { return positions_; }
  int live() const { return live_; }
  /// The live camera's view of a car at `car` [m] moving at `velocity` [m/s] (picks the live one first).
  CameraPose view(const Eigen::Vector3f& car, const Eigen::Vector3f& velocity);
  /// [deg] the vertical field of view that frames kFramedHeight at distance [m].
  static float zoom_fov(float distance);

 private:
  float score(int i, const Eigen::Vector3f& car, const Eigen::Vector3f& velocity) const;
  std::vector<Eigen::Vector3f> positions_;
  int live_ = -1;
};

class CameraRig {
 public:
  enum class Mode { kChase = 0, kBumper, kOrbit, kFree, kTrackside, kCount };

  Mode mode() const { return mode_; }
  const char* mode_name() const;
  void set_mode(Mode m);
  /// The next mode; trackside only when cameras have been given (set_trackside).
  void cycle();
  /// The trackside cameras (owned by the caller, outliving the rig); null: none.
  void set_trackside(TracksideCameras* cameras) { trackside_ = cameras; }
  /// Snaps the chase camera behind the subject (after a reset).
  void snap(const CameraSubject& s);
  /// Advances the camera by dt [s] of real time.
  CameraPose update(float dt, const CameraSubject& s, const CameraControls& c);

 private:
  Mode mode_ = Mode::kChase;
  bool initialised_ = false;
  Eigen::Vector3f chase_eye_{0, 0, 0}, chase_vel_{0, 0, 0}, look_{0, 0, 0};
  float orbit_angle_ = 0.6f;
  Eigen::Vector3f free_pos_{0, 0, 0};
  float free_yaw_ = 0, free_pitch_ = -0.2f;
  CameraPose last_;
  TracksideCameras* trackside_ = nullptr;
};

}  // namespace apex
