// Maneuvers: names, the grounds they run on, their paths, and run_maneuver's dispatch to the maneuver functions
// (sim/maneuver_run.h; maneuvers_straight.cpp, maneuvers_handling.cpp).
#include "sim/maneuver.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.h"
#include "core/units.h"
#include "sim/maneuver_run.h"

namespace apex {
namespace {

constexpr const char* kNames[] = {"inputs",          "acceleration", "braking",        "coast_down",
                                  "steady_state_circle", "step_steer", "sine_steer",   "double_lane_change",
                                  "lift_off",        "flying_lap",   "top_speed"};

}  // namespace

const char* maneuver_name(ManeuverKind k) { return kNames[static_cast<int>(k)]; }
std::vector<std::string> maneuver_names() { return {std::begin(kNames), std::end(kNames)}; }

double ManeuverResult::value(const std::string& name) const {
  for (const Metric& m : metrics)
    if (m.name == name) return m.value;
  return std::numeric_limits<double>::quiet_NaN();
}

std::string default_ground_for(ManeuverKind k) {
  switch (k) {
    case ManeuverKind::kAcceleration:
    case ManeuverKind::kBraking:
    case ManeuverKind::kCoastDown:
    case ManeuverKind::kTopSpeed:
      return "dragstrip";
    case ManeuverKind::kFlyingLap:
      return "";
    default:
      return "flat";
  }
}

void place_for_maneuver(ManeuverKind k, GroundMesh& g) {
  if (g.name == "flat" && k != ManeuverKind::kInputs) g.spawn_position = {-400.0, 0.0, 0.0};
}

int cruise_gear(const CarParams& c, double v) {
  const auto& gr = c.driveline.gear_ratios;
  const double wheel = v / c.tire(kRearLeft).radius;
  int best = 1;
  for (int g = 1; g <= static_cast<int>(gr.size()); ++g)
    if (wheel * gr[g - 1] * c.driveline.final_drive >= 0.45 * c.engine.redline_speed) best = g;
  return best;
}

int lowest_gear_to(const CarParams& c, double v) {
  const auto& gr = c.driveline.gear_ratios;
  const double wheel = v / c.tire(kRearLeft).radius;
  for (int g = 1; g <= static_cast<int>(gr.size()); ++g)
    if (wheel * gr[g - 1] * c.driveline.final_drive <= 0.95 * c.engine.redline_speed) return g;
  return static_cast<int>(gr.size());
}

std::vector<Vec2> circle_path(double r, double x0, double y0, bool left) {
  std::vector<Vec2> p;
  const int n = std::max(72, static_cast<int>(2.0 * units::kPi * r / 1.0));  // about 1 m segments
  const double s = left ? 1.0 : -1.0;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * units::kPi * i / n;
    p.emplace_back(x0 + r * std::sin(a), y0 + s * r * (1.0 - std::cos(a)));
  }
  return p;
}

std::vector<Vec2> double_lane_change_path(double offset, double x0, double y0) {
  // ISO 3888-1 sections: entry lane 15 m, lane change 30 m, offset lane 25 m, lane change 25 m, exit lane 30 m
  // (then 50 m more to leave the test), with half-cosine transitions between the lane centres.
  std::vector<Vec2> p;
  auto y_at = [&](double x) {
    const double u = x - x0;
    if (u < 15.0) return 0.0;
    if (u < 45.0) return offset * 0.5 * (1.0 - std::cos(units::kPi * (u - 15.0) / 30.0));
    if (u < 70.0) return offset;
    if (u < 95.0) return offset * 0.5 * (1.0 + std::cos(units::kPi * (u - 70.0) / 25.0));
    return 0.0;
  };
  for (double x = x0; x <= x0 + 175.0 + 1e-9; x += 0.5) p.emplace_back(x, y0 + y_at(x));
  return p;
}

void check_maneuver(const CarParams& car, const ManeuverSpec& spec) {
  // A step or sine past the rack's lock would be clipped by the steering, and its gains divided by an angle the
  // wheels never reached.
  const double steer = spec.steering_wheel != 0.0 ? spec.steering_wheel / car.steering.steering_ratio : spec.steer;
  const double lock = car.steering.max_steer;
  if ((spec.kind == ManeuverKind::kStepSteer || spec.kind == ManeuverKind::kSineSteer) && std::fabs(steer) > lock) {
    char b[160];
    std::snprintf(b, sizeof b, "a road-wheel angle of %.4g deg is beyond the car's steering lock (max_steer_deg = %g)",
                  units::rad_to_deg(std::fabs(steer)), units::rad_to_deg(lock));
    throw InputError(
        Error{"", 0, spec.steering_wheel != 0.0 ? "maneuver.steering_wheel_deg" : "maneuver.steer_deg", b});
  }
}

ManeuverResult run_maneuver(Simulation& sim, const ManeuverSpec& spec, const StepObserver& observe,
                            const StopRequest& stop) {
  using namespace maneuver_detail;
  ManeuverResult r;
  Runner run(sim, observe, stop, r);
  ManeuverSpec m = spec;
  if (m.steering_wheel != 0.0) m.steer = m.steering_wheel / sim.car().steering.steering_ratio;
  check_maneuver(sim.car(), spec);
  switch (m.kind) {
    case ManeuverKind::kInputs: r.ok = do_inputs(run, m); break;
    case ManeuverKind::kAcceleration: r.ok = do_acceleration(run, m); break;
    case ManeuverKind::kBraking: r.ok = do_braking(run, m); break;
    case ManeuverKind::kCoastDown: r.ok = do_coast_down(run, m); break;
    case ManeuverKind::kSteadyStateCircle: r.ok = do_circle(run, m); break;
    case ManeuverKind::kStepSteer: r.ok = do_step_steer(run, m); break;
    case ManeuverKind::kSineSteer: r.ok = do_sine_steer(run, m); break;
    case ManeuverKind::kDoubleLaneChange: r.ok = do_lane_change(run, m); break;
    case ManeuverKind::kLiftOff: r.ok = do_lift_off(run, m); break;
    case ManeuverKind::kFlyingLap: r.ok = do_flying_lap(run, m, observe, stop); break;
    case ManeuverKind::kTopSpeed: r.ok = do_top_speed(run, m); break;
  }
  return r;
}

}  // namespace apex
