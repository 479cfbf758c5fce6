#include "sim/wheel_mapping.h"

#include <algorithm>
#include <cmath>

namespace apex {
namespace {

double curve(double v, double dead_zone, double gamma) {
  const double a = std::fabs(v);
  if (a <= dead_zone) return 0.0;
  const double u = std::min((a - dead_zone) / std::max(1.0 - dead_zone, 1e-9), 1.0);
  return std::copysign(std::pow(u, gamma), v);
}

}  // namespace

double RawDeviceInput::axis(int d, int a) const {
  if (d < 0 || a < 0 || d >= static_cast<int>(axes.size()) || a >= static_cast<int>(axes[d].size())) return NAN;
  return axes[d][a];
}

bool RawDeviceInput::button(int d, int b) const {
  if (d < 0 || b < 0 || d >= static_cast<int>(buttons.size()) || b >= static_cast<int>(buttons[d].size())) return false;
  return buttons[d][b];
}

double steering_position(const SteeringAxis& s, double raw) {
  if (!std::isfinite(raw)) return 0.0;  // device unplugged: centred
  // Piecewise linear about the calibrated centre, so an off-centre rest position still reads 0 and both locks
  // read +-1. Positive device values are to the right on every SDL wheel seen; apex is positive left.
  double v = raw >= s.center ? (raw - s.center) / std::max(s.right - s.center, 1e-9)
                             : -(s.center - raw) / std::max(s.center - s.left, 1e-9);
  v = std::clamp(-v, -1.0, 1.0);
  if (s.invert) v = -v;
  return curve(v, s.dead_zone, s.gamma);
}

double pedal_position(const PedalAxis& p, double raw) {
  if (!p.present || !std::isfinite(raw)) return 0.0;  // unmapped or unplugged: released
  double v = std::clamp((raw - p.released) / (p.pressed - p.released), 0.0, 1.0);
  if (p.invert) v = 1.0 - v;
  return curve(v, p.dead_zone, p.gamma);
}

DriverInputs map_wheel(const WheelMapping& m, const RawDeviceInput& raw, WheelMapState& st, bool automatic) {
  DriverInputs in;
  in.automatic = automatic;
  in.steering_wheel_angle = 0.5 * m.steering.rotation *
                            steering_position(m.steering, raw.axis(m.steering.device, m.steering.axis));
  if (m.combined_pedals) {
    // One axis: released in the middle, throttle towards `pressed`, brake towards the other end.
    PedalAxis t = m.throttle, b = m.throttle;
    b.pressed = 2.0 * m.throttle.released - m.throttle.pressed;
    const double r = raw.axis(t.device, t.axis);
    in.throttle = pedal_position(t, r);
    in.brake = pedal_position(b, r);
  } else {
    in.throttle = pedal_position(m.throttle, raw.axis(m.throttle.device, m.throttle.axis));
    in.brake = pedal_position(m.brake, raw.axis(m.brake.device, m.brake.axis));
  }
  in.clutch = pedal_position(m.clutch, raw.axis(m.clutch.device, m.clutch.axis));
  in.handbrake = raw.button(m.handbrake.device, m.handbrake.button) ? 1.0 : 0.0;
  const bool up = raw.button(m.shift_up.device, m.shift_up.button);
  const bool down = raw.button(m.shift_down.device, m.shift_down.button);
  in.shift_up = up && !st.shift_up;
  in.shift_down = down && !st.shift_down;
  st.shift_up = up, st.shift_down = down;
  bool any_h = false;
  for (const ButtonRef& b : m.h_gears) any_h = any_h || b.mapped();
  if (any_h) {
    // An H-pattern shifter holds a button per gate; no button held is neutral. It implies a manual box.
    in.gear = kGearNeutral;
    in.automatic = false;
    for (int g = 0; g < static_cast<int>(m.h_gears.size()); ++g)
      if (raw.button(m.h_gears[g].device, m.h_gears[g].button)) in.gear = g == 0 ? kGearReverse : g;
  }
  return in;
}

WheelCommands wheel_commands(const WheelMapping& m, const RawDeviceInput& raw, WheelMapState& st) {
  const bool reset = raw.button(m.reset.device, m.reset.button);
  const bool restart = raw.button(m.restart.device, m.restart.button);
  WheelCommands c;
  c.reset = reset && !st.reset;
  c.restart = restart && !st.restart;
  st.reset = reset, st.restart = restart;
  return c;
}

}  // namespace apex
