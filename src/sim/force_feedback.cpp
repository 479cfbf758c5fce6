#include "sim/force_feedback.h"

#include <algorithm>
#include <cmath>

namespace apex {

double kingpin_torque(const TireForces& fl, const TireForces& fr, double trail) {
  return fl.mz + fr.mz - trail * (fl.fy + fr.fy);
}

double ffb_output(const FfbParams& p, FfbState& s, const FfbInput& in, double dt) {
  const double fade = p.centring_speed > 0.0 ? std::clamp(1.0 - in.speed / p.centring_speed, 0.0, 1.0) : 0.0;
  const double raw = p.gain * in.steering_wheel_torque - p.damping * in.steering_wheel_rate -
                     fade * p.centring * in.steering_wheel_angle;
  if (p.filter_hz > 0.0 && dt > 0.0) {
    const double a = 1.0 - std::exp(-2.0 * M_PI * p.filter_hz * dt);  // exact for a first-order lag at this step
    s.filtered += a * (raw - s.filtered);
  } else {
    s.filtered = raw;
  }
  double t = s.filtered;
  if (p.min_torque > 0.0 && std::fabs(t) > 1e-6) t += std::copysign(p.min_torque, t);
  const double knee = p.limiter_knee * p.max_torque, room = p.max_torque - knee;
  ++s.samples;
  if (std::fabs(t) > knee) {
    ++s.clipped;
    t = std::copysign(knee + room * std::tanh((std::fabs(t) - knee) / std::max(room, 1e-9)), t);
  }
  return t;
}

}  // namespace apex
