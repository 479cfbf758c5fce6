// Timed driver inputs for `apex run --inputs FILE.toml`, or constant inputs from the command-line flags.
//
// The file is a list of [[keyframe]] tables, each with time_s (required, strictly ascending) and any of the
// channels below (docs/params.md):
//   throttle, brake, clutch, handbrake [0..1], steer_deg, steering_wheel_deg   continuous: linear interpolation
//       between the keyframes that set that channel; held before the first and after the last of them.
//   gear ("R", "N", "1".."9"), automatic (bool)   steps: in effect from their keyframe on.
// A channel that no keyframe sets keeps its DriverInputs default (pedals 0, steering 0, gear kGearKeep,
// automatic true).
#pragma once
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"  // apex::InputError, thrown by load()
#include "vehicle/driver_inputs.h"

namespace apex {

class InputSchedule {
 public:
  InputSchedule() = default;  ///< DriverInputs{} at all times

  /// Parses an inputs file; throws apex::InputError "file:line: key: message".
  static InputSchedule load(const std::string& path);
  /// The same inputs at every time (shift_up/shift_down are cleared: edges have no place in a schedule).
  static InputSchedule constant(const DriverInputs& inputs);

  /// Inputs at time t_s [s]. Angles in rad; gear is the last gear step at or before t_s (kGearKeep before any);
  /// shift_up and shift_down are always false.
  DriverInputs at(double t_s) const;
  /// [s] time of the last keyframe; 0 for constant inputs. The run's duration is the caller's choice.
  double end_time() const { return end_time_; }
  /// Throws apex::InputError "file:line: keyframe.gear: ..." for a forward gear the car does not have (a gear the
  /// gearbox cannot select would leave the car in neutral without a word).
  void check_gears(int forward_gears) const;

 private:
  enum Channel { kThrottle, kBrake, kClutch, kHandbrake, kSteer, kSteeringWheel, kChannelCount };
  struct Point {
    double t;  // [s]
    double v;  // channel value, SI
  };

  DriverInputs base_;  // values of channels that no keyframe sets
  std::array<std::vector<Point>, kChannelCount> channels_;
  std::vector<std::pair<double, int>> gear_steps_;        // (time, gear)
  std::vector<Error> gear_where_;                         // each gear step's file, line and key
  std::vector<std::pair<double, bool>> automatic_steps_;  // (time, automatic)
  double end_time_ = 0.0;
};

}  // namespace apex
