// The ghost: a lap's trajectory (the chassis' and the wheels' poses, sampled at a fixed rate from the instant the
// car crossed the start/finish line), played back by time since the driver's own crossing as a translucent car
// that touches nothing. GhostRecorder samples the lap under way from a car's snapshots; GhostLap interpolates a
// pose between its samples; encode_ghost/decode_ghost are the bytes the lap database keeps (store/lap_database.h).
// Plain data and logic: no physics, no rendering.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "sim/lap_timer.h"
#include "sim/snapshot.h"

namespace apex {

struct GhostWheel {
  Eigen::Vector3f center{0, 0, 0};  ///< [m] world
  float steer = 0.0f;               ///< [rad] road-wheel angle, positive left
  float spin_angle = 0.0f;          ///< [rad] rolling angle since the lap's start (not wrapped: it interpolates)
};

struct GhostSample {
  Eigen::Vector3f position{0, 0, 0};  ///< [m] chassis CG, world
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  std::array<GhostWheel, kNumWheels> wheels;
};

struct GhostLap {
  static constexpr double kDefaultHz = 30.0;  ///< [Hz] 1.5 m apart at 160 km/h; a 2 min lap is 390 kB
  double lap_time = 0.0;                      ///< [s] the lap's recorded time
  double sample_hz = kDefaultHz;              ///< [Hz]
  bool valid = false;                         ///< the lap counted (track limits): only a valid lap becomes a ghost
  /// Sample i at i / sample_hz [s] after the crossing that started the lap; the last one at lap_time.
  std::vector<GhostSample> samples;

  bool empty() const { return samples.empty(); }
  /// The pose t [s] after the lap's start: linear between the two samples around it (positions, steer, rolling
  /// angles), spherical for the chassis orientation; none before 0 or after lap_time (the ghost has finished).
  std::optional<GhostSample> at(double t) const;
};

/// The samples as bytes: per sample 27 little-endian float32 (position 3, quaternion w x y z 4, per wheel centre 3,
/// steer, rolling angle).
std::string encode_ghost(const GhostLap& lap);
/// The samples of encode_ghost's bytes; throws std::invalid_argument for a length that is not whole samples, no
/// sample, or a value that is not finite.
std::vector<GhostSample> decode_ghost(const std::string& bytes);

/// Samples a car's laps as it drives them. After each step, update() with the car's snapshots before and after it
/// and the lap timer that timed it; a lap is sampled from the timer's crossing of the line (interpolated within the
/// step) to the crossing that ends it. A lap abandoned (a reset: LapTimer::relocate), the out-lap and a standing
/// start's lap 1 (timed from the grid, LapTimer::start) are not sampled: a ghost is a flying lap.
class GhostRecorder {
 public:
  explicit GhostRecorder(double sample_hz = GhostLap::kDefaultHz) : hz_(sample_hz) {}
  /// The lap this step completed, with its samples and validity; none otherwise.
  std::optional<GhostLap> update(const SimSnapshot& prev, const SimSnapshot& cur, const LapTimer& timer);

 private:
  /// Samples due in (prev.time, min(cur.time, until)], interpolated between the two snapshots.
  void sample(const SimSnapshot& prev, const SimSnapshot& cur, double until);
  void rebase();
  double hz_;
  bool recording_ = false;
  bool standing_ = false;                     ///< in a standing start's lap 1
  double lap_start_ = 0.0;                    ///< [s] simulation time of the lap's crossing
  size_t laps_seen_ = 0;
  std::array<double, kNumWheels> spin_prev_{}, spin_cur_{};  ///< [rad] rolling angles at prev and cur
  std::vector<GhostSample> samples_;
};

}  // namespace apex
