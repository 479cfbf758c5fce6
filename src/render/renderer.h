// The renderer: reads a FrameView (camera, interpolated car pose, time of day) and draws the track and the car
// with sun shadows, normal maps, a dynamic environment cube map, an O'Neil sky, HDR bloom, tone mapping, camera
// and per-object motion blur, into the current default framebuffer; and on request the rear-view mirror's view
// into an off-screen texture the HUD shows. Knows nothing of ODE or the simulation.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "assets/mesh_data.h"
#include "render/camera.h"
#include "render/gpu_mesh.h"
#include "render/settings.h"
#include "render/shader.h"
#include "render/sky.h"
#include "render/targets.h"
#include "render/terrain_lod.h"
#include "render/texture.h"

namespace apex {

/// Where the car model sits relative to the simulated chassis, and the wheels' size.
struct CarModelPlacement {
  Eigen::Vector3f body_offset{0, 0, 0};  ///< [m] model origin in the chassis (CG) frame
  float wheel_scale = 1.0f;              ///< tire radius / model wheel radius
};

struct WheelPose {
  Eigen::Vector3f center{0, 0, 0};  ///< [m] world
  float steer = 0.0f;               ///< [rad] positive left
  float spin_angle = 0.0f;          ///< [rad] rolling angle, positive rolling forward
  bool left = true;
};

struct CarPose {
  Eigen::Vector3f position{0, 0, 0};  ///< [m] chassis CG, world
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  std::array<WheelPose, 4> wheels;
  bool braking = false;
  /// Where the model sits on this car (another car file than the renderer's own); none: the renderer's.
  std::optional<CarModelPlacement> placement;
};

struct FrameView {
  CameraPose camera;
  CarPose car;
  /// The other cars (opponents), drawn and shadowed like the car and seen in the mirror; left out of the
  /// reflection cube map (it is drawn from the car's roof, among them, and refreshed only every few frames).
  std::vector<CarPose> others;
  /// The ghost car (the best lap driving again): drawn translucent (ghost_alpha) after the opaque scene, with no
  /// shadow, not in the reflections or the mirror, and behind nothing it is behind (depth tested, not written).
  std::optional<CarPose> ghost;
  float ghost_alpha = 0.35f;  ///< [-] its opacity
  float time_of_day = 14.0f;  ///< [h]
  bool mirror = false;        ///< also draw the rear-view mirror (mirror_camera of the car) into mirror_texture()
};

struct RenderStats {
  double cpu_ms = 0;  ///< [ms] CPU time of the last render() call (GL work is asynchronous)
  int env_updates = 0;
  int track_draws = 0;         ///< the track's draws in the last frame, all passes (chunks out of view skipped)
  size_t track_triangles = 0;  ///< the triangles those draws covered
  size_t terrain_triangles = 0;  ///< the height-map terrain's triangles in the last frame, all passes
};

class GpuTerrain;

class Renderer {
 public:
  /// Compiles the shaders in `shader_dir` and uploads the meshes; throws RenderError naming the file.
  Renderer(const RenderSettings& settings, const std::string& shader_dir, const MeshData& track,
           const MeshData& car_body, const MeshData& wheel, const CarModelPlacement& placement);
  ~Renderer();

  RenderSettings& settings() { return settings_; }
  /// Draws `t` too (a height-map terrain, level of detail by distance: render/terrain_lod.h, settings
  /// terrain_detail_distance and terrain_view_distance), from now on.
  void set_terrain(const Terrain& t);
  const SkyState& sky() const { return sky_; }
  /// Draws one frame into the default framebuffer of size w x h [px].
  void render(const FrameView& view, int w, int h);
  /// Forget the previous frame's matrices (no motion blur across a cut, e.g. after a reset or camera change).
  void reset_history() { have_prev_ = false; }
  /// Forces the environment cube map to be redrawn on the next frame.
  void invalidate_environment() { env_age_ = 1 << 20; }
  const RenderStats& stats() const { return stats_; }
  /// The last frame's HDR scene colour (RGBA float, bottom row first), for tests that look for NaN and range.
  std::vector<float> read_hdr() const;
  int hdr_width() const { return hdr_.width; }
  int hdr_height() const { return hdr_.height; }
  /// The rear-view mirror's last image: RGBA8, the rear camera's view reversed left to right as a mirror shows
  /// it; 0 until a frame with FrameView::mirror has been drawn.
  GLuint mirror_texture() const { return mirror_ldr_.color; }
  int mirror_width() const { return mirror_ldr_.width; }
  int mirror_height() const { return mirror_ldr_.height; }
  /// The mirror image as RGBA8, bottom row first, for tests.
  std::vector<uint8_t> read_mirror() const;

 private:
  struct DrawCtx;
  void ensure_targets(int w, int h);
  void draw_shadow(const FrameView& v);
  void draw_environment(const FrameView& v);
  void draw_scene(const DrawCtx& ctx, bool with_car);
  void draw_sky(const DrawCtx& ctx);
  /// The ghost over the scene drawn in `ctx` (its uniforms still set): alpha-blended into the colour only.
  void draw_ghost(const CarPose& ghost, float alpha);
  /// `cull`: the pass's view-projection, to skip the mesh's chunks out of view (world-frame meshes: the track).
  void draw_mesh(const GpuMesh& mesh, const Eigen::Matrix4f& model, const Eigen::Matrix4f& prev_model, bool car,
                 const Eigen::Matrix4f* cull = nullptr);
  void post(int w, int h);
  void composite(GLuint scene, bool bloom, bool motion_blur);
  void draw_mirror(const FrameView& v, int w, int h);
  float exposure() const;
  void set_sky_uniforms(const Shader& s) const;
  std::array<Eigen::Matrix4f, 5> car_matrices(const CarPose& c) const;

  RenderSettings settings_;
  CarModelPlacement placement_;
  TextureCache textures_{settings_.anisotropy};
  std::unique_ptr<GpuMesh> track_, body_, wheel_;
  std::unique_ptr<GpuTerrain> terrain_;
  TerrainLodSettings terrain_lod() const { return {settings_.terrain_detail_distance, settings_.terrain_view_distance}; }
  Shader mesh_, shadow_, sky_shader_, bright_, blur_, composite_;
  RenderTarget hdr_, bloom_a_, bloom_b_, mirror_hdr_, mirror_ldr_;
  ShadowMap shadow_map_;
  EnvCube env_;
  GLuint empty_vao_ = 0;
  SkyParams sky_params_;
  SkyState sky_;
  Eigen::Matrix4f light_view_proj_ = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f prev_view_proj_ = Eigen::Matrix4f::Identity(), prev_sky_view_proj_ = Eigen::Matrix4f::Identity();
  std::array<Eigen::Matrix4f, 5> prev_car_{};
  std::vector<std::array<Eigen::Matrix4f, 5>> prev_others_;  ///< last frame's, for their motion blur
  bool have_prev_ = false;
  int env_age_ = 1 << 20;
  int env_size_ = 0;
  RenderStats stats_;
  const Shader* active_ = nullptr;
};

}  // namespace apex
