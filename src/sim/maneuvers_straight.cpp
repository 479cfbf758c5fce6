// The straight-line maneuvers: scripted inputs, acceleration from rest, braking, coast-down, top speed.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <utility>

#include "sim/demo.h"
#include "sim/maneuver_run.h"
#include "vehicle/tire.h"

namespace apex::maneuver_detail {

bool do_inputs(Runner& run, const ManeuverSpec& m) {
  const long n = std::lround(m.duration / run.dt());
  double max_speed = 0, peak_ax = 0, min_ax = 0, peak_ay = 0;
  const double t0 = run.s().time;
  for (long i = 0; i < n; ++i) {
    const DriverInputs in = m.inputs ? m.inputs(run.s().time - t0) : DriverInputs{};
    if (!run.step(in)) return false;
    const SimSnapshot& s = run.s();
    max_speed = std::max(max_speed, s.speed);
    peak_ax = std::max(peak_ax, s.accel_body.x());
    min_ax = std::min(min_ax, s.accel_body.x());
    peak_ay = std::max(peak_ay, std::fabs(s.accel_body.y()));
  }
  run.add("final speed", units::m_per_s_to_kmh(run.s().speed), "km/h");
  run.add("max speed", units::m_per_s_to_kmh(max_speed), "km/h");
  run.add("peak longitudinal accel", peak_ax / kG, "g");
  run.add("peak deceleration", -min_ax / kG, "g");
  run.add("peak lateral accel", peak_ay / kG, "g");
  return true;
}

// A driver's feet for a straight-line run: the pedals move at a human rate, and back off at wheelspin and lock-up
// only where the car has no traction control or ABS to do it (a road tester keeps the pedal down then).
static DriverModel feet_for(const CarParams& car) {
  DriverModelSettings s;
  if (car.traction_control.enabled) s.max_drive_slip = 0.0;
  if (car.abs.enabled) s.max_brake_slip = 0.0;
  return DriverModel({}, false, 0.0, s);
}

// Full throttle from rest in 1st, the launch clutch biting with the revs, with a driver's feet.
bool do_acceleration(Runner& run, const ManeuverSpec& m) {
  DriverInputs in;
  in.gear = 1;
  if (!run.hold(in, 1.0)) return false;
  in.gear = kGearKeep;
  DriverModel feet = feet_for(run.sim().car());
  const double t0 = run.s().time, x0 = run.s().chassis.position.x();
  double t60 = -1, t100 = -1, t_roll = -1, t_quarter = -1, v_quarter = 0, peak = 0;
  while (t_quarter < 0 || t100 < 0 || run.s().chassis.position.x() - x0 < m.distance) {
    in.throttle = 1.0;
    feet.pedals(run.s(), in, run.dt());
    if (!run.step(in)) return false;
    const SimSnapshot& s = run.s();
    const double t = s.time - t0, x = s.chassis.position.x() - x0, v = s.velocity_body.x();
    peak = std::max(peak, s.accel_body.x());
    if (t_roll < 0 && x >= kFoot) t_roll = t;
    if (t60 < 0 && v >= kMph60) t60 = t;
    if (t100 < 0 && v >= kKmh100) t100 = t;
    if (t_quarter < 0 && x >= 402.336) { t_quarter = t; v_quarter = v; }
    if (t > 120.0) { run.result().message = "did not finish the run in 120 s"; return false; }
  }
  run.add("0-60 mph", t60, "s");
  run.add("0-60 mph (1 ft rollout)", t60 - t_roll, "s");
  run.add("0-100 km/h", t100, "s");
  run.add("quarter mile", t_quarter, "s");
  run.add("quarter mile trap speed", v_quarter / 0.44704, "mph");
  run.add("peak longitudinal accel", peak / kG, "g");
  run.add("distance", run.s().chassis.position.x() - x0, "m");
  return true;
}

bool do_braking(Runner& run, const ManeuverSpec& m) {
  run.sim().set_initial_speed(m.initial_speed, kGearNeutral);
  DriverInputs in;
  in.gear = kGearNeutral;
  if (!run.hold(in, 0.2)) return false;
  DriverModel feet = feet_for(run.sim().car());
  const double t0 = run.s().time, v0 = run.s().velocity_body.x();
  const Vec2 p0 = xy(run.s());
  double peak = 0.0;
  while (run.s().velocity_body.x() > 0.01) {
    in.brake = 1.0;
    feet.pedals(run.s(), in, run.dt());
    if (!run.step(in)) return false;
    peak = std::max(peak, -run.s().accel_body.x());
    if (run.s().time - t0 > 30.0) { run.result().message = "did not stop in 30 s"; return false; }
  }
  const double t = run.s().time - t0, d = (xy(run.s()) - p0).norm();
  run.add("initial speed", units::m_per_s_to_kmh(v0), "km/h");
  run.add("stopping distance", d, "m");
  run.add("stopping distance", d / kFoot, "ft");
  run.add("stopping time", t, "s");
  run.add("mean deceleration", v0 * v0 / (2.0 * d) / kG, "g");
  run.add("peak deceleration", peak / kG, "g");
  return true;
}

bool do_coast_down(Runner& run, const ManeuverSpec& m) {
  run.sim().set_initial_speed(m.initial_speed, kGearNeutral);
  DriverInputs in;
  in.gear = kGearNeutral;
  const double t0 = run.s().time;
  const Vec2 p0 = xy(run.s());
  while (run.s().velocity_body.x() > m.final_speed) {
    if (!run.step(in)) return false;
    if (run.s().time - t0 > 600.0) { run.result().message = "still rolling after 600 s"; return false; }
  }
  const double t = run.s().time - t0;
  // Force balance: m_eff dv/dt = -(F_rr(v) + k v^2), F_rr the tires' rolling resistance moments over their radii
  // at the static loads (Crr m g for '89 tires; the Magic Formula's My grows with speed), k = 0.5 rho Cd A,
  // m_eff = m + sum(I_wheel / r^2) (the wheels' spin energy); integrated from v0 to v1 in 1 ms steps.
  const CarParams& c = run.sim().car();
  const double m_car = c.chassis.total_mass, wf = c.chassis.front_weight_fraction;
  const double k = c.aero.drag == DragModel::kCombined
                       ? c.aero.drag_constant
                       : 0.5 * c.aero.air_density * c.aero.drag_coefficient * c.aero.frontal_area;
  double m_eff = m_car;
  std::array<std::unique_ptr<TireModel>, kNumWheels> tire;
  for (int i = 0; i < kNumWheels; ++i) {
    m_eff += c.tire(i).spin_inertia / (c.tire(i).radius * c.tire(i).radius);
    tire[i] = make_tire_model(c.tire(i));
  }
  const auto rolling = [&](double v) {
    double f = 0.0;
    for (int i = 0; i < kNumWheels; ++i) {
      const double fz = 0.5 * m_car * kG * (is_front(i) ? wf : 1.0 - wf);
      f += tire[i]->rolling_resistance_moment(fz, v, 0.0) / c.tire(i).radius;
    }
    return f;
  };
  const double F0 = rolling(0.0);
  double t_closed = 0.0;
  for (double v = m.initial_speed; v > m.final_speed && t_closed < 3600.0; t_closed += 1e-3) {
    v -= 1e-3 * (rolling(v) + k * v * v) / m_eff;
  }
  run.add("coast-down time", t, "s");
  run.add("coast-down time, closed form", t_closed, "s");
  run.add("distance", (xy(run.s()) - p0).norm(), "m");
  run.add("rolling resistance F0", F0, "N");
  run.add("drag constant k", k, "N s^2/m^2");
  return true;
}

/// Mean longitudinal acceleration [m/s^2] over 1 s at full throttle from v in `gear` (a fresh car each time).
static double accel_at(const Simulation& sim, double v, int gear) {
  Simulation probe(sim.car(), sim.ground(), sim.settings());
  probe.set_initial_speed(v, gear);
  DriverInputs in;
  in.throttle = 1.0;
  in.automatic = false;
  if (!run_for(probe, in, 0.3)) return std::numeric_limits<double>::quiet_NaN();
  const double v0 = probe.snapshot().velocity_body.x();
  if (!run_for(probe, in, 1.0)) return std::numeric_limits<double>::quiet_NaN();
  return probe.snapshot().velocity_body.x() - v0;
}

// Top speed: the speed where full-throttle acceleration is zero, found by the secant method in each of the top
// three gears (a direct run would need tens of kilometres: near the top the speed approaches it exponentially
// with a time constant of ~30 s).
bool do_top_speed(Runner& run, const ManeuverSpec&) {
  const CarParams& c = run.sim().car();
  const int n = static_cast<int>(c.driveline.gear_ratios.size());
  double best = 0.0;
  int best_gear = 0;
  for (int g = std::max(1, n - 2); g <= n; ++g) {
    // The engine's redline in this gear bounds the search.
    const double v_red = c.engine.redline_speed * c.tire(kRearLeft).radius / (c.driveline.gear_ratios[g - 1] * c.driveline.final_drive);
    double va = std::min(v_red * 0.8, 60.0), vb = std::min(v_red * 0.98, 90.0);
    double fa = accel_at(run.sim(), va, g), fb = accel_at(run.sim(), vb, g);
    double v = vb;
    if (fb > 0) { v = vb; }  // still accelerating at the redline: the top speed in this gear is the limiter
    else {
      for (int it = 0; it < 12 && std::fabs(fb) > 1e-3 && std::fabs(fb - fa) > 1e-9; ++it) {
        const double vn = std::clamp(vb - fb * (vb - va) / (fb - fa), 10.0, v_red);
        va = vb; fa = fb; vb = vn; fb = accel_at(run.sim(), vb, g);
      }
      v = vb;
    }
    if (fa > 0 || fb > -0.05) {
      if (v > best) { best = v; best_gear = g; }
    }
  }
  // A short full-throttle run at the top speed for the telemetry.
  run.sim().set_initial_speed(best, best_gear);
  DriverInputs in;
  in.throttle = 1.0;
  in.automatic = false;
  if (!run.hold(in, 2.0)) return false;
  run.add("top speed", units::m_per_s_to_kmh(best), "km/h");
  run.add("top speed", best / 0.44704, "mph");
  run.add("gear", best_gear, "");
  return true;
}

}  // namespace apex::maneuver_detail
