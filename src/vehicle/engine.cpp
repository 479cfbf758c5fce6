#include "vehicle/engine.h"

#include <algorithm>
#include <cmath>

#include "core/math.h"

namespace apex {

double engine_full_torque(const EngineParams& p, double w) {
  // A NaN speed (a diverged step: the watchdog reports it) reads as standstill, never past the table's end.
  w = std::isfinite(w) ? std::max(w, 0.0) : 0.0;
  if (p.curve == TorqueCurveKind::kQuadratic) return std::max(0.0, p.quad_c0 + p.quad_c1 * w + p.quad_c2 * w * w);
  const auto& x = p.table_speed;
  const auto& y = p.table_torque;
  if (w <= x.front()) return y.front();
  if (w >= x.back()) return y.back();
  const auto it = std::upper_bound(x.begin(), x.end(), w);
  const size_t i = static_cast<size_t>(it - x.begin());
  return lerp(y[i - 1], y[i], (w - x[i - 1]) / (x[i] - x[i - 1]));
}

double engine_friction_torque(const EngineParams& p, double w) {
  return p.friction_torque + p.friction_per_speed * std::max(w, 0.0);
}

double engine_torque(const EngineParams& p, EngineState& s, double pedal) {
  if (s.speed > p.redline_speed) s.limiter_cut = true;
  else if (s.speed < p.redline_speed - p.limiter_hysteresis) s.limiter_cut = false;
  double th = std::pow(clamp(pedal, 0.0, 1.0), p.throttle_gamma);
  const double idle_th = clamp(p.idle_gain * (p.idle_speed - s.speed), 0.0, 1.0);
  th = std::max(th, idle_th);
  if (s.limiter_cut || s.stalled) th = 0.0;
  s.throttle = th;
  const double fr = engine_friction_torque(p, s.speed);
  // Friction vanishes smoothly at standstill so a stopped crank is not driven backwards.
  const double fr_eff = fr * clamp(s.speed / 10.0, 0.0, 1.0);
  return th * (engine_full_torque(p, s.speed) + fr_eff) - fr_eff;
}

void engine_stall_update(const EngineParams& p, EngineState& s, bool free_to_start) {
  if (p.stall_speed <= 0.0) return;
  if (!s.stalled && s.speed < p.stall_speed) s.stalled = true;
  if (s.stalled && free_to_start) {
    s.stalled = false;
    s.speed = std::max(s.speed, p.idle_speed);
  }
}

}  // namespace apex
