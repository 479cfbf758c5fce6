#include "sim/stability_metrics.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"

namespace apex {

double max_speed(const Trajectory& t) {
  double v = 0.0;
  for (const auto& s : t) v = std::max(v, s.velocity.norm());
  return v;
}

double rms_vertical_jitter(const Trajectory& t) {
  if (t.empty()) return 0.0;
  double mean = 0.0;
  for (const auto& s : t) mean += s.position.z() / t.size();
  double sq = 0.0;
  for (const auto& s : t) sq += (s.position.z() - mean) * (s.position.z() - mean) / t.size();
  return std::sqrt(sq);
}

double max_horizontal_drift(const Trajectory& t) {
  double d = 0.0;
  for (const auto& s : t) d = std::max(d, (s.position - t.front().position).head<2>().norm());
  return d;
}

double max_displacement(const Trajectory& t) {
  double d = 0.0;
  for (const auto& s : t) d = std::max(d, (s.position - t.front().position).norm());
  return d;
}

double max_lateral_deviation(const Trajectory& t, const Vec2& origin, double heading) {
  const Vec2 left(-std::sin(heading), std::cos(heading));
  double d = 0.0;
  for (const auto& s : t) d = std::max(d, std::fabs((s.position.head<2>() - origin).dot(left)));
  return d;
}

double final_yaw(const Trajectory& t, double heading) {
  if (t.empty()) return 0.0;
  return std::remainder(t.back().yaw - heading, 2.0 * units::kPi);
}

SteadyState steady_state(const Trajectory& t, double t_from) {
  SteadyState ss;
  long n = 0;
  for (const auto& s : t) {
    if (s.time < t_from) continue;
    ss.yaw_rate += s.yaw_rate;
    ss.lateral_accel += s.lateral_accel;
    ++n;
  }
  if (n > 0) {
    ss.yaw_rate /= n;
    ss.lateral_accel /= n;
  }
  return ss;
}

double energy_injected(const Trajectory& t) {
  double lowest = 1e300, rise = 0.0;
  for (const auto& s : t) {
    lowest = std::min(lowest, s.energy);
    rise = std::max(rise, s.energy - lowest);
  }
  return rise;
}

double max_joint_error(const Trajectory& t) {
  double e = 0.0;
  for (const auto& s : t) e = std::max(e, s.joint_error);
  return e;
}

double max_penetration(const Trajectory& t) {
  double d = 0.0;
  for (const auto& s : t) d = std::max(d, s.penetration);
  return d;
}

uint32_t status_flags(const Trajectory& t) {
  uint32_t f = 0;
  for (const auto& s : t) f |= s.status;
  return f;
}

double relative_error(double value, double reference) {
  const double d = std::fabs(value - reference);
  return reference != 0.0 ? d / std::fabs(reference) : d;
}

}  // namespace apex
