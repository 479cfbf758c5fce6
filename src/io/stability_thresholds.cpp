#include "io/stability_thresholds.h"

#include "core/units.h"
#include "io/toml_reader.h"

namespace apex {

StabilityThresholds load_stability_thresholds(const std::string& path) {
  const TomlTable root = TomlTable::load(path);
  const Range positive = Range::greater_than(0.0);
  StabilityThresholds t;
  t.rest_max_speed = root.number("rest.max_speed_m_per_s", positive);
  t.rest_jitter = root.number("rest.jitter_rms_m", positive);
  t.rest_drift = root.number("rest.drift_m", positive);
  t.slope_creep = root.number("slope.creep_m", positive);
  t.straight_deviation = root.number("straight.deviation_m", positive);
  t.straight_yaw = units::deg_to_rad(root.number("straight.final_yaw_deg", positive));
  t.maneuver_error = root.number("maneuver.steady_state_error", positive);
  t.lap_time_error = root.number("lap.time_error", positive);
  t.lap_deviation_error = root.number("lap.deviation_error_m", positive);
  t.joint_error = units::deg_to_rad(root.number("joints.hinge2_error_deg", positive));
  t.penetration = root.number("joints.penetration_m", positive);
  t.energy_injected = root.number("coast.energy_injected_J", positive);
  root.finish();
  return t;
}

}  // namespace apex
