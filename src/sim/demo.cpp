#include "sim/demo.h"

#include <cmath>

#include "sim/driver_model.h"
#include "sim/watchdog.h"

namespace apex {

bool run_for(Simulation& sim, const DriverInputs& in, double t) {
  const long n = std::lround(t / sim.dt());
  for (long i = 0; i < n; ++i)
    if (sim.step(in) != kStepOk) return false;
  return true;
}

LaunchResult run_launch_and_brake(const CarParams& car, const SimSettings& s, double v_target) {
  LaunchResult r;
  Simulation sim(car, make_ground("dragstrip"), s);
  DriverInputs in;
  in.gear = 1;
  if (!run_for(sim, in, 1.0)) { r.message = describe_status(sim.snapshot().status, sim.snapshot()); return r; }
  in.gear = kGearKeep;
  in.throttle = 1.0;
  const double t0 = sim.snapshot().time, x0 = sim.snapshot().chassis.position.x();
  const int shifts0 = sim.driveline().gearbox.shifts;
  DriverModel driver;
  while (sim.snapshot().velocity_body.x() < v_target) {
    in.throttle = 1.0;
    driver.pedals(sim.snapshot(), in, sim.dt());
    if (sim.step(in) != kStepOk) { r.message = describe_status(sim.snapshot().status, sim.snapshot()); return r; }
    if (sim.snapshot().time - t0 > 60.0) { r.message = "did not reach the target speed in 60 s"; return r; }
  }
  r.accel_time = sim.snapshot().time - t0;
  r.accel_distance = sim.snapshot().chassis.position.x() - x0;
  r.shifts = sim.driveline().gearbox.shifts - shifts0;
  in.throttle = 0.0;
  in.brake = 1.0;
  const double t1 = sim.snapshot().time, x1 = sim.snapshot().chassis.position.x();
  while (sim.snapshot().velocity_body.x() > 0.01) {
    in.brake = 1.0;
    driver.pedals(sim.snapshot(), in, sim.dt());
    if (sim.step(in) != kStepOk) { r.message = describe_status(sim.snapshot().status, sim.snapshot()); return r; }
    r.peak_decel = std::max(r.peak_decel, -sim.snapshot().accel_body.x());
    if (sim.snapshot().time - t1 > 30.0) { r.message = "did not stop in 30 s"; return r; }
  }
  r.brake_time = sim.snapshot().time - t1;
  r.brake_distance = sim.snapshot().chassis.position.x() - x1;
  r.ok = true;
  return r;
}

SkidpadResult run_skidpad_lap(const CarParams& car, const SimSettings& s, double radius, double v) {
  SkidpadResult r;
  if (std::fabs(radius - 50.0) > 1e-9) { r.message = "only the built-in R = 50 m skidpad exists"; return r; }
  const GroundMesh g = make_ground("skidpad");
  Simulation sim(car, g, s);
  DriverModelSettings ds;
  ds.max_throttle = 0.5;  // a steady-state test is approached gently (ISO 4138); no power-on oversteer
  DriverModel driver(g.path, g.path_closed, car.wheelbase, ds);
  const double lap = driver.path_length();
  auto fail = [&] { r.message = describe_status(sim.snapshot().status, sim.snapshot()); return r; };
  DriverInputs in;
  in.gear = 1;
  if (!run_for(sim, in, 0.5)) return fail();
  // Run-in: one and a half laps to reach a steady state, then the timed lap.
  PathProgress progress(driver);
  double travelled = progress.update({0.0, 0.0});  // the spawn: the circle's start
  auto advance = [&] {
    const SimSnapshot& sn = sim.snapshot();
    travelled = progress.update({sn.chassis.position.x(), sn.chassis.position.y()});
  };
  while (travelled < 1.5 * lap) {
    in = driver.update(sim.snapshot(), v, sim.dt());
    if (sim.step(in) != kStepOk) return fail();
    advance();
    if (sim.snapshot().time > 120.0) { r.message = "run-in did not finish in 120 s"; return r; }
  }
  const double t0 = sim.snapshot().time, start = travelled;
  double sum_ay = 0.0, sum_v = 0.0;
  long n = 0;
  while (travelled - start < lap) {
    in = driver.update(sim.snapshot(), v, sim.dt());
    if (sim.step(in) != kStepOk) return fail();
    advance();
    const SimSnapshot& sn = sim.snapshot();
    sum_ay += sn.accel_body.y();
    sum_v += sn.speed;
    ++n;
    r.peak_lateral_accel = std::max(r.peak_lateral_accel, std::fabs(sn.accel_body.y()));
    r.max_path_error = std::max(r.max_path_error,
                                std::fabs(driver.lateral_deviation({sn.chassis.position.x(), sn.chassis.position.y()})));
  }
  r.lap_time = sim.snapshot().time - t0;
  r.mean_lateral_accel = sum_ay / n;
  r.speed = sum_v / n;
  r.ok = true;
  return r;
}

}  // namespace apex
