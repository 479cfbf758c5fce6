// An AI racing driver for one car of a World: it follows the track's racing line (sim/racing_line.h) at a speed
// profile from its own car's grip, steers by pure pursuit with yaw-rate feedback, keeps a gap to the car ahead,
// moves to a side line to pass a slower car, leaves room to a car alongside, and gets itself going again after a
// spin or an off (reverses, rejoins; as a last resort asks to be reset). Knows the other cars only by their
// positions on the line, as a driver sees them.
#pragma once
#include <deque>
#include <memory>
#include <span>
#include <string>

#include "sim/driver_model.h"
#include "sim/racing_line.h"
#include "sim/snapshot.h"
#include "sim/speed_profile.h"
#include "vehicle/car_params.h"

namespace apex {

/// What makes one driver differ from another.
struct AiSkill {
  /// Fraction of the tires' peak force the speed profile plans with (car_accel_limits' margin). 0.7 is the
  /// measured limit of the driver model on Apex Park's road (docs/tracks.md); less is a slower, safer driver.
  double grip = 0.68;
  double reaction = 0.0;    ///< [s] the feet act this late on what the driver decides (0 to 0.3)
};

/// Another car as this driver sees it on the racing line.
struct Traffic {
  double s = 0.0;        ///< [m] along the line
  double lateral = 0.0;  ///< [m] from the line, positive left
  double speed = 0.0;    ///< [m/s]
};

/// The recovery state, for the log and the tests.
enum class AiMode { kRacing, kReversing, kWantsReset };

class AiDriver {
 public:
  /// `line` is shared by the field (one per track); the speed profile is this car's own.
  /// `shape`: the road's bank and vertical curvature at the line's points (road_shape), for the speed profile.
  AiDriver(std::shared_ptr<const RacingLine> line, const CarParams& car, const AiSkill& skill,
           const PathShape& shape = {});

  /// Inputs for the next step from the car's snapshot and the other cars (any order; this car not among them).
  /// `located`: the car's place on the line this step, found with locate_hint() (a race locates every car once a
  /// step for the whole field); without it the driver locates the car itself.
  DriverInputs update(const SimSnapshot& self, std::span<const Traffic> others, double dt,
                      const PathPosition* located = nullptr);
  /// Where the car is on the line (after update).
  const PathPosition& position() const { return pos_; }
  /// The hint this driver locates its car with (LoopPath::locate): its last segment, none before the first
  /// update or after a reset.
  const size_t* locate_hint() const { return located_ ? &pos_.segment : nullptr; }
  AiMode mode() const { return mode_; }
  /// The car was reset onto the line: forget the recovery in progress.
  void was_reset();
  double lateral_target() const { return offset_; }  ///< [m] the side line it aims at (0 = the racing line)
  double lateral_goal() const { return offset_goal_; }  ///< [m] where that side line is moving to
  double target() const { return target_; }  ///< [m/s] the speed it aims at now (plan, traffic, side line)
  const SpeedProfile& profile() const { return profile_; }
  /// A car's position on a line, as Traffic.
  static Traffic traffic_of(const RacingLine& line, const SimSnapshot& s, const size_t* hint = nullptr);
  static Traffic traffic_of(const PathPosition& p, const SimSnapshot& s) {
    return {p.s, p.lateral, s.velocity_body.x()};
  }

 private:
  double target_speed(const SimSnapshot& self, std::span<const Traffic> others, double dt);
  DriverInputs steer_and_pedals(const SimSnapshot& self, double speed, double dt);
  DriverInputs recover(const SimSnapshot& self, double dt);

  std::shared_ptr<const RacingLine> line_;
  double wheelbase_, half_width_, length_;
  AiSkill skill_;
  AccelLimits limit_;           ///< the car's own at 0.85 of the tires' peak: where it feels the limit
  SpeedProfile profile_;
  DriverModel feet_;            ///< its speed controller and pedal feel (no path)
  PathPosition pos_;
  bool located_ = false;
  double offset_ = 0.0;         ///< [m] current side-line offset from the racing line
  double offset_goal_ = 0.0;    ///< [m] where it is moving to
  double pass_timer_ = 0.0;     ///< [s] how much longer it is committed to the passing line
  int pass_side_ = 0;           ///< +1 passing on the left, -1 on the right
  double pass_lateral_ = 0.0;   ///< [m] the passing line's offset from the racing line
  AiMode mode_ = AiMode::kRacing;
  double stuck_time_ = 0.0, mode_time_ = 0.0, off_time_ = 0.0;
  Vec2 reverse_from_{0, 0};
  int reverse_tries_ = 0;
  double clock_ = 0.0;
  double target_ = 0.0;
  std::deque<std::pair<double, DriverInputs>> delayed_;  ///< pedal commands on their way to the feet
};

}  // namespace apex
