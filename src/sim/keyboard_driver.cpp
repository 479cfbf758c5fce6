#include "sim/keyboard_driver.h"

#include <algorithm>
#include <cmath>

namespace apex {

const char* const kKeyActionNames[kNumKeyActions] = {
    "throttle", "brake", "steer_left", "steer_right", "shift_up", "shift_down", "horn", "handbrake", "clutch",
    "reset", "camera_cycle", "toggle_gearbox", "pause", "mouse_look", "camera_forward", "camera_back",
    "camera_left", "camera_right", "replay_pause", "replay_slower", "replay_faster", "replay_back",
    "replay_forward", "replay_back_long", "replay_forward_long", "replay_previous_lap", "replay_next_lap",
    "replay_previous_car", "replay_next_car", "restart"};
const char* const kDefaultOptionalKeys[kNumKeyActions - kFirstOptionalKeyAction] = {
    "Space", "-", "=", "Left", "Right", "Down", "Up", "PageDown", "PageUp", ",", ".", "Backspace"};

namespace {

double ramp(double x, bool on, double rate, double dt) {
  return std::clamp(x + (on ? rate : -rate) * dt, 0.0, 1.0);
}

}  // namespace

DriverInputs KeyboardDriver::update(const bool (&down)[kNumKeyActions], double speed, double dt) {
  const double rate = s_.rate_standstill / (1.0 + std::fabs(speed) / s_.rate_half_speed);
  const int dir = (down[kActSteerLeft] ? 1 : 0) - (down[kActSteerRight] ? 1 : 0);
  if (dir != 0) {
    // Turning back through the centre is as quick as centring.
    const double r = (dir * angle_ < 0.0 ? s_.return_rate : 1.0) * rate;
    angle_ = std::clamp(angle_ + dir * r * dt, -s_.lock, s_.lock);
  } else {
    const double step = s_.return_rate * rate * dt;
    angle_ = std::fabs(angle_) <= step ? 0.0 : angle_ - std::copysign(step, angle_);
  }
  throttle_ = ramp(throttle_, down[kActThrottle], s_.pedal_rate, dt);
  brake_ = ramp(brake_, down[kActBrake], s_.pedal_rate, dt);
  clutch_ = ramp(clutch_, down[kActClutch], 2.0 * s_.pedal_rate, dt);
  const auto pressed = [&](int a) { return down[a] && !prev_[a]; };
  if (pressed(kActToggleGearbox)) automatic_ = !automatic_;
  DriverInputs in;
  in.steering_wheel_angle = angle_;
  in.throttle = throttle_;
  in.brake = brake_;
  in.clutch = clutch_;
  in.handbrake = down[kActHandbrake] ? 1.0 : 0.0;
  in.shift_up = pressed(kActShiftUp);
  in.shift_down = pressed(kActShiftDown);
  in.automatic = automatic_;
  std::copy(std::begin(down), std::end(down), std::begin(prev_));
  return in;
}

}  // namespace apex
