#include "vehicle/clutch.h"

#include <algorithm>

#include "core/math.h"

namespace apex {

double clutch_update(const ClutchParams& p, ClutchState& s, double pedal, double engine_speed, bool in_gear,
                     bool shifting, double reengage_time, double dt) {
  double e = 1.0 - clamp(pedal, 0.0, 1.0);
  if (p.auto_launch) {
    const double bite = smoothstep(p.launch_engage_start, p.launch_engage_full, engine_speed);
    if (!in_gear) s.closed = false;
    // Stay closed while the engine is above the bite-point region once locked; open again near idle so the car
    // can stop in gear without stalling.
    const double release = p.launch_engage_start + 0.1 * (p.launch_engage_full - p.launch_engage_start);
    if (s.closed && engine_speed < release) s.closed = false;
    // Closed once the launch is over: the clutch has locked up with the engine above the bite point.
    if (!s.closed && s.locked && engine_speed > p.launch_engage_start) s.closed = true;
    e = std::min(e, s.closed ? 1.0 : bite);
  }
  if (shifting) s.reengage = 0.0;
  else s.reengage = reengage_time > 0.0 ? std::min(1.0, s.reengage + dt / reengage_time) : 1.0;
  e = std::min(e, s.reengage);
  s.engagement = e;
  return e * p.max_torque;
}

}  // namespace apex
