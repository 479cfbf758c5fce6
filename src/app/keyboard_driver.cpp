#include "app/keyboard_driver.h"

#include <algorithm>
#include <cmath>

namespace apex {

namespace {
double approach(double v, double target, double rate, double dt) {
  return v < target ? std::min(target, v + rate * dt) : std::max(target, v - rate * dt);
}
}  // namespace

DriverInputs KeyboardDriver::update(const KeyboardState& k, double speed, double dt) {
  // Pedals reach full travel in 0.25 s and release in 0.15 s: digital keys without wheelspin stabs.
  throttle_ = approach(throttle_, k.up ? 1.0 : 0.0, k.up ? 4.0 : 6.7, dt);
  brake_ = approach(brake_, k.down ? 1.0 : 0.0, k.down ? 4.0 : 6.7, dt);
  // Steering: the reachable angle shrinks with speed (half at 90 km/h) so a key press is not a spin at
  // 200 km/h; the rate is 2.5 rad/s at the road wheels, and the return to centre twice as fast.
  const double reach = max_steer_ / (1.0 + std::abs(speed) / 25.0);
  const double target = (k.left ? reach : 0.0) - (k.right ? reach : 0.0);
  const double rate = (target == 0.0 || target * steer_ < 0) ? 5.0 : 2.5;
  steer_ = approach(steer_, target, rate * max_steer_ / 0.6, dt);
  DriverInputs in;
  in.throttle = throttle_;
  in.brake = brake_;
  in.steer_angle = steer_;
  in.handbrake = k.handbrake ? 1.0 : 0.0;
  in.automatic = true;
  if (reverse_ != was_reverse_) in.gear = reverse_ ? kGearReverse : 1;
  was_reverse_ = reverse_;
  return in;
}

}  // namespace apex
