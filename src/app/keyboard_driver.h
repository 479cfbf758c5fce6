// Minimal keyboard driving (arrows): throttle and brake pedals ramp, steering moves at a speed-sensitive rate
// and returns to centre. The full, rebindable input layer is issue 6; this is what lets a person drive now.
#pragma once
#include "sim/driver_inputs.h"

namespace apex {

struct KeyboardState {
  bool up = false, down = false, left = false, right = false, handbrake = false;
};

class KeyboardDriver {
 public:
  explicit KeyboardDriver(double max_steer_rad) : max_steer_(max_steer_rad) {}
  /// Advances the pedals and steering by dt [s] at the car's speed [m/s]; `reverse` selects R.
  DriverInputs update(const KeyboardState& k, double speed, double dt);
  void toggle_reverse() { reverse_ = !reverse_; }
  bool reverse() const { return reverse_; }

 private:
  double max_steer_;
  double throttle_ = 0, brake_ = 0, steer_ = 0;
  bool reverse_ = false;
  bool was_reverse_ = false;
};

}  // namespace apex
