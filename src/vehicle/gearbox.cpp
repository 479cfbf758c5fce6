#include "vehicle/gearbox.h"

#include <algorithm>
#include <cmath>

#include "core/math.h"

namespace apex {
namespace {

double gear_ratio(const DrivelineParams& p, int gear) {
  if (gear == kGearReverse) return -p.reverse_ratio * p.final_drive;
  if (gear >= 1 && gear <= static_cast<int>(p.gear_ratios.size())) return p.gear_ratios[gear - 1] * p.final_drive;
  return 0.0;
}

double map_at(const std::vector<double>& x, const std::vector<double>& y, double v) {
  if (v <= x.front()) return y.front();
  if (v >= x.back()) return y.back();
  const size_t i = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), v) - x.begin());
  return lerp(y[i - 1], y[i], (v - x[i - 1]) / (x[i] - x[i - 1]));
}

void start_shift(const DrivelineParams& p, GearboxState& s, int to) {
  if (to == s.gear && s.shift_timer <= 0.0) return;
  s.target = to;
  s.shift_timer = p.shift_time;
  s.since_shift = 0.0;
  ++s.shifts;
  if (p.shift_time <= 0.0) s.gear = to;
  else s.gear = kGearNeutral;  // dog rings out while the lever moves
}

}  // namespace

double gearbox_ratio(const DrivelineParams& p, const GearboxState& s) {
  return s.shift_timer > 0.0 ? 0.0 : gear_ratio(p, s.gear);
}

void gearbox_update(const DrivelineParams& p, const EngineParams& e, GearboxState& s, const DriverInputs& in,
                    double engine_speed, double carrier_speed, double dt) {
  s.since_shift += dt;
  // The shift map reads a low-passed throttle, as a transmission controller does: a driver modulating the pedal
  // (or lifting for a moment) must not move the shift points up and down with every movement.
  constexpr double kThrottleFilter = 0.5;  // [s]
  s.throttle_filtered += (clamp(in.throttle, 0.0, 1.0) - s.throttle_filtered) * std::min(1.0, dt / kThrottleFilter);
  if (s.shift_timer > 0.0) {
    s.shift_timer -= dt;
    if (s.shift_timer <= 0.0) { s.shift_timer = 0.0; s.gear = s.target; }
    return;
  }
  const int n = static_cast<int>(p.gear_ratios.size());
  if (in.gear != kGearKeep && in.gear >= kGearReverse && in.gear <= n && in.gear != s.gear) {
    start_shift(p, s, in.gear);
    return;
  }
  if (in.shift_up || in.shift_down) {
    int to = s.gear + (in.shift_up ? 1 : -1);
    if (s.gear == kGearReverse && in.shift_up) to = kGearNeutral;
    to = std::clamp(to, kGearReverse, n);
    // Refuse a manual downshift that would over-rev the engine (a real box would, a sim should protect the car).
    const double new_speed = std::fabs(gear_ratio(p, to) * carrier_speed);
    if (to != s.gear && !(in.shift_down && to >= 1 && new_speed > e.redline_speed)) start_shift(p, s, to);
    return;
  }
  if (!in.automatic || s.gear < 1 || s.since_shift < p.min_time_between_shifts) return;
  const double th = s.throttle_filtered;
  const double up = map_at(p.shift_throttle, p.upshift_speed, th);
  const double down = map_at(p.shift_throttle, p.downshift_speed, th);
  // Decide on road speed (carrier_speed is what the driven wheels would turn at without slip), so wheelspin
  // does not trigger an upshift that the road speed then undoes with a kickdown. The one exception: the engine
  // sitting on the rev limiter (a slipping clutch or spinning tires) shifts up if the next gear would not be
  // below its own downshift point.
  const double w = std::fabs(gear_ratio(p, s.gear) * carrier_speed);
  const bool on_limiter = engine_speed >= e.redline_speed - e.limiter_hysteresis;
  const bool next_ok = s.gear < n && std::fabs(gear_ratio(p, s.gear + 1) * carrier_speed) > down;
  if (s.gear < n && (w > up || (on_limiter && next_ok))) {
    start_shift(p, s, s.gear + 1);
  } else if (s.gear > 1 && w < down) {
    const double after = std::fabs(gear_ratio(p, s.gear - 1) * carrier_speed);
    if (after < up) start_shift(p, s, s.gear - 1);
  }
}

}  // namespace apex
