#include "io/scenario_loader.h"

#include <filesystem>

#include "core/units.h"
#include "io/inputs_loader.h"
#include "io/solver_text.h"
#include "io/toml_reader.h"
#include "track/ground.h"

namespace apex {
namespace {

namespace fs = std::filesystem;

std::string relative_to(const std::string& file, const std::string& p) {
  if (p.empty() || fs::path(p).is_absolute()) return p;
  return (fs::path(file).parent_path() / p).lexically_normal().string();
}

/// A speed given in exactly one of KEY_km_per_h or KEY_mph, converted to m/s; `required` or 0 when absent.
double speed(const TomlTable& t, const std::string& key, bool required) {
  // Up to 500 km/h (310 mph): a road car's range, below the watchdog's runaway speed (540 km/h).
  const Range kmh_range = Range::left_open(0.0, 500.0);
  const auto kmh = t.optional_number(key + "_km_per_h", kmh_range);
  const auto mph = t.optional_number(key + "_mph", Range::left_open(0.0, 310.0));
  if (kmh && mph) t.fail(key + "_mph", "give either " + key + "_km_per_h or " + key + "_mph, not both");
  if (kmh) return units::kmh_to_m_per_s(*kmh);
  if (mph) return *mph * 0.44704;
  if (required) return units::kmh_to_m_per_s(t.number(key + "_km_per_h", kmh_range));  // records it as missing
  return 0.0;
}

bool left(const TomlTable& t) {
  return t.optional_string_enum("direction", {"left", "right"}).value_or("left") == "left";
}

/// Road-wheel steer_deg, or steering_wheel_deg (divided by the car's ratio when the maneuver runs).
void steer(const TomlTable& t, ManeuverSpec& m) {
  const auto s = t.optional_number("steer_deg", Range::open(-60.0, 60.0));
  const auto w = t.optional_number("steering_wheel_deg", Range::open(-900.0, 900.0));
  if (s && w) t.fail("steering_wheel_deg", "give either steer_deg or steering_wheel_deg, not both");
  if (s) m.steer = units::deg_to_rad(*s);
  if (w) m.steering_wheel = units::deg_to_rad(*w);
  if (s || w) m.steer_line = t.line_of(s ? "steer_deg" : "steering_wheel_deg");
}

}  // namespace

Scenario load_scenario(const std::string& path) {
  const TomlTable root = TomlTable::load(path);
  Scenario sc;
  sc.file = path;
  sc.name = fs::path(path).stem().string();
  if (auto n = root.has("name") ? root.string("name") : std::string(); !n.empty()) sc.name = n;
  // The files a scenario names must exist: their errors are the scenario's, at the line naming them.
  const auto existing = [&](const char* key) {
    const std::string f = relative_to(path, root.string(key));
    std::error_code ec;
    if (!fs::is_regular_file(f, ec)) root.fail(key, "file not found: " + f);
    return f;
  };
  if (root.has("car")) sc.car = existing("car");
  if (root.has("ground")) {
    std::vector<std::string> names = ground_names();
    sc.ground = root.string("ground");
    bool known = false;
    for (const auto& g : names) known |= g == sc.ground;
    if (!known) {
      std::string list;
      for (const auto& g : names) list += (list.empty() ? "\"" : ", \"") + g + "\"";
      root.fail("ground", "must be one of " + list);
    }
  }
  if (root.has("track")) sc.track = existing("track");
  if (root.has("area")) sc.area = root.string("area");
  if (!sc.ground.empty() && !sc.track.empty()) root.fail("track", "give either ground or track, not both");
  if (!sc.area.empty() && sc.track.empty()) root.fail("area", "is a test area of a track: needs track");

  if (root.has("sim")) {
  const TomlTable sim = root.sub("sim");
  if (auto hz = sim.optional_number("rate_hz", Range::closed(1.0, 100000.0))) sc.settings.rate_hz = *hz;
  if (auto n = sim.optional_number("substeps", Range::closed(1.0, 1000.0))) {
    if (*n != std::floor(*n)) sim.fail("substeps", "must be an integer");
    sc.settings.substeps = static_cast<int>(*n);
  }
  if (sim.has("solver")) {
    sc.solver_text = sim.string("solver");
    try {
      sc.settings.solver = parse_solver(sc.solver_text, "solver");
    } catch (const InputError& e) {
      sim.fail("solver", e.error().message);
    }
  }
  }

  const TomlTable man = root.sub("maneuver");  // a missing [maneuver] is reported by finish()
  const std::vector<std::string> names = maneuver_names();
  const std::string type = man.selector(
      "type", {"inputs", "acceleration", "braking", "coast_down", "steady_state_circle", "step_steer", "sine_steer",
               "double_lane_change", "lift_off", "flying_lap", "top_speed"});
  ManeuverSpec& m = sc.maneuver;
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == type) m.kind = static_cast<ManeuverKind>(i);
  const Range pos = Range::greater_than(0.0);
  switch (m.kind) {
    case ManeuverKind::kInputs:
      sc.inputs_file = relative_to(path, man.string("inputs"));
      m.duration = man.number("duration_s", pos);
      break;
    case ManeuverKind::kAcceleration:
      m.distance = man.optional_number("distance_m", pos).value_or(402.336);
      break;
    case ManeuverKind::kBraking:
      m.initial_speed = speed(man, "initial_speed", true);
      break;
    case ManeuverKind::kCoastDown:
      m.initial_speed = speed(man, "initial_speed", true);
      m.final_speed = speed(man, "final_speed", true);
      break;
    case ManeuverKind::kSteadyStateCircle:
      m.radius = man.number("radius_m", Range::closed(10.0, 300.0));
      m.initial_speed = speed(man, "initial_speed", false);
      m.final_speed = speed(man, "final_speed", false);
      m.speed_ramp = man.optional_number("speed_ramp_m_per_s2", Range::left_open(0.0, 2.0)).value_or(0.3);
      m.left = left(man);
      break;
    case ManeuverKind::kStepSteer:
      m.initial_speed = speed(man, "speed", true);
      steer(man, m);
      m.steer_time = man.optional_number("steer_time_s", Range::left_open(0.0, 2.0)).value_or(0.1);
      m.duration = man.optional_number("duration_s", pos).value_or(4.0);
      m.left = left(man);
      break;
    case ManeuverKind::kSineSteer:
      m.initial_speed = speed(man, "speed", true);
      steer(man, m);
      if (man.has("frequencies_hz")) {
        m.frequencies = man.number_array("frequencies_hz", Range::left_open(0.0, 10.0), 1, Order::kAscending);
        if (man.has("frequency_hz")) man.fail("frequency_hz", "give either frequency_hz or frequencies_hz, not both");
      } else {
        m.frequency = man.number("frequency_hz", Range::left_open(0.0, 10.0));
      }
      m.cycles = man.optional_number("cycles", Range::at_least(2.0)).value_or(3.0);
      break;
    case ManeuverKind::kDoubleLaneChange:
      m.initial_speed = speed(man, "speed", true);
      m.lane_offset = man.optional_number("lane_offset_m", Range::left_open(0.0, 10.0)).value_or(3.5);
      break;
    case ManeuverKind::kLiftOff:
      m.radius = man.number("radius_m", Range::closed(10.0, 300.0));
      m.lateral_accel = man.number("lateral_accel_g", Range::left_open(0.0, 1.5)) * units::kStandardGravity;
      m.duration = man.optional_number("duration_s", Range::at_least(1.0)).value_or(2.0);
      m.left = left(man);
      break;
    case ManeuverKind::kFlyingLap:
      if (auto a = man.optional_number("lateral_accel_g", Range::left_open(0.0, 2.0)))
        m.lap.limits.lateral = [g = *a * units::kStandardGravity](double) { return g; };
      if (auto v = speed(man, "max_speed", false); v > 0) m.lap.limits.v_max = v;
      break;
    case ManeuverKind::kTopSpeed:
      break;
  }

  if (root.has("telemetry")) {
    const TomlTable tel = root.sub("telemetry");
    if (tel.has("csv")) sc.telemetry_csv = tel.string("csv");
    sc.telemetry_rate = tel.optional_number("rate_hz", Range::greater_than(0.0)).value_or(0.0);
    if (tel.has("channels")) {
      sc.channels = tel.string_array("channels", 1);
      sc.channels_origin = path + ":" + std::to_string(tel.line_of("channels")) + ": telemetry.channels";
    }
  }
  if (root.has("plots")) {
    sc.plots = root.string_array("plots", 1);
    for (size_t i = 0; i < sc.plots.size(); ++i) {
      const std::string& k = sc.plots[i];
      if (k != "gg" && k != "wheel-load" && k != "understeer" && !(k.rfind("time:", 0) == 0 && k.size() > 5))
        root.fail_element("plots", i, "must be \"gg\", \"wheel-load\", \"understeer\" or \"time:CHANNEL,...\"");
    }
  }
  root.finish();
  if (m.kind == ManeuverKind::kCoastDown && !(m.final_speed < m.initial_speed))
    man.fail(man.has("final_speed_mph") ? "final_speed_mph" : "final_speed_km_per_h",
             "must be below the initial speed");
  if (m.kind == ManeuverKind::kSteadyStateCircle && m.final_speed > 0 && m.final_speed <= m.initial_speed)
    man.fail(man.has("final_speed_mph") ? "final_speed_mph" : "final_speed_km_per_h",
             "must be above the initial speed");
  if (m.kind == ManeuverKind::kInputs) {
    sc.inputs = InputSchedule::load(sc.inputs_file);
    m.inputs = [schedule = sc.inputs](double t) { return schedule.at(t); };
  }
  return sc;
}

}  // namespace apex
