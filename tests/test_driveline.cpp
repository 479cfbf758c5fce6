// Drivetrain: engine steady states, clutch launch, shifter without hunting, reverse, differential.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "support.h"
#include "vehicle/aero.h"
#include "vehicle/driveline.h"
#include "vehicle/engine.h"
#include "vehicle/tire.h"

namespace apex {
namespace {

using test::c5;
using test::g0;

// Free-revving in neutral at constant throttle, the crank settles where th (T_full + T_fric) = T_fric: the torque
// curve's steady state for that throttle (1 %).
TEST(Engine, FreeRevSteadyStateOnTheCurve) {
  const CarParams car = c5();
  Simulation sim(car, make_ground("flat"), test::at_rate(250));
  DriverInputs in;
  in.gear = kGearNeutral;
  in.throttle = 0.08;
  ASSERT_TRUE(run_for(sim, in, 60.0));  // crank inertia against a small net torque: a slow approach
  const double w = sim.snapshot().engine_speed;
  // Closed form: bisect the net torque.
  double lo = car.engine.idle_speed, hi = car.engine.redline_speed;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double net = in.throttle * (engine_full_torque(car.engine, mid) + engine_friction_torque(car.engine, mid)) -
                       engine_friction_torque(car.engine, mid);
    (net > 0 ? lo : hi) = mid;
  }
  EXPECT_NEAR(w, lo, 0.01 * lo);
}

// In gear at constant throttle, the engine's net torque through the gearing balances drag, rolling resistance
// and the inertia of the car and its wheels: F = k v^2 + F_rr + m_eff a (3 %), F_rr the tires' rolling resistance
// moments over their radii at their loads, with F = (T - Ie dw/dt) G eta / R
// when the engine drives and F = (T - Ie dw/dt) G / (eta R) on overrun (engine braking: the wheels drive the
// engine, the losses are still the gearbox's); dw/dt = G a / R with the clutch locked. (The approach to top speed
// takes about a minute, so a is not zero.)
double in_gear_force_error(double throttle, double v0) {
  const CarParams car = c5();
  Simulation sim(car, make_ground("dragstrip"), test::at_rate(250));
  sim.set_initial_speed(v0, 4);
  DriverInputs in;
  in.gear = 4;
  in.automatic = false;
  in.throttle = throttle;
  if (!run_for(sim, in, 5.0)) return 1e9;
  double m_eff = car.chassis.total_mass;
  std::array<std::unique_ptr<TireModel>, kNumWheels> tire;
  for (int i = 0; i < kNumWheels; ++i) {
    m_eff += car.tire(i).spin_inertia / std::pow(car.tire(i).radius, 2);
    tire[i] = make_tire_model(car.tire(i));
  }
  const double G = car.driveline.gear_ratios[3] * car.driveline.final_drive, eta = car.driveline.efficiency;
  double drive = 0.0, resist = 0.0;
  const int n = 250;
  for (int i = 0; i < n; ++i) {
    if (sim.step(in) != kStepOk) return 1e9;
    const SimSnapshot& s = sim.snapshot();
    const double v = s.velocity_body.x();
    const double loss = s.engine_torque >= 0.0 ? eta : 1.0 / eta;
    const double R = car.rear_tire.radius;
    drive += (s.engine_torque - car.engine.inertia * G * s.accel_body.x() / R) * G * loss / R / n;
    double rolling = 0.0;  // the tires' rolling resistance moments over their radii (speed-dependent My)
    for (int w = 0; w < kNumWheels; ++w) rolling += tire[w]->rolling_resistance_moment(s.wheels[w].fz, v, 0.0) / car.tire(w).radius;
    resist += (drag_constant(car.aero) * v * v + rolling + m_eff * s.accel_body.x()) / n;
  }
  EXPECT_GT(std::fabs(drive), 200.0);  // a force worth measuring
  return (drive - resist) / std::fabs(resist);
}

TEST(Engine, InGearForceBalance) { EXPECT_NEAR(in_gear_force_error(0.2, 30.0), 0.0, 0.03); }
TEST(Engine, EngineBrakingForceBalanceOnOverrun) { EXPECT_NEAR(in_gear_force_error(0.0, 35.0), 0.0, 0.03); }

// Stall and restart: with stall_rpm set and no launch clutch, braking to rest in gear drags the engine below the
// stall speed and it stops; pressing the clutch lets the starter bring it back to idle.
TEST(Engine, StallsInGearAndRestartsWithClutch) {
  CarParams car = c5();
  car.engine.stall_speed = units::rpm_to_rad_per_s(400.0);
  car.clutch.auto_launch = false;
  Simulation sim(car, make_ground("dragstrip"), test::at_rate(250));
  sim.set_initial_speed(8.0);
  DriverInputs in;
  in.gear = 1;
  in.automatic = false;
  in.brake = 1.0;
  ASSERT_TRUE(run_for(sim, in, 4.0));
  EXPECT_TRUE(sim.driveline().engine.stalled);
  EXPECT_LT(sim.snapshot().engine_speed, car.engine.stall_speed);
  EXPECT_LT(sim.snapshot().speed, 0.05);
  in.clutch = 1.0;
  ASSERT_TRUE(run_for(sim, in, 1.0));
  EXPECT_FALSE(sim.driveline().engine.stalled);
  EXPECT_NEAR(sim.snapshot().engine_speed, car.engine.idle_speed, 0.05 * car.engine.idle_speed);
}

// Automatic shifter: through a full-throttle run, a lift and part-throttle cruising near shift points, no two
// shifts come closer than 0.5 s (no hunting), and the car does reach the upper gears.
// No energy from nowhere: with the throttle closed the engine only drags and the tires only hold the spinning
// rear wheels back (Fx > 0 at positive slip), so nothing drives the engine-and-wheels assembly forward and its
// speed cannot rise, whatever the clutch does; also past the tire's peak, where Fx falls as slip grows. (The
// linearised clutch solve once slaved a locked engine to wheels it had over-driven there: a C5 that went on
// accelerating at 0.6 g for 0.7 s with the throttle shut, engine speed climbing 1500 rpm/s.)
TEST(Driveline, ClosedThrottleNeverSpeedsUpTheEngineOrTheSpinningWheels) {
  const CarParams car = c5();
  const double v = 8.6, R = 0.33, Fz = 4000.0, dt = 1.0 / 250.0;
  // A tire curve with its peak at 12 % slip and Fx falling to 75 % of it by 60 % (like a road tire on asphalt).
  auto tire_fx = [=](double w) {
    const double kappa = (w * R - v) / v;
    return Fz * 1.0 * std::sin(1.5 * std::atan(12.0 * kappa - 0.6 * (12.0 * kappa - std::atan(12.0 * kappa))));
  };
  for (double slip0 : {0.05, 0.15, 0.3, 0.5}) {
    std::array<WheelSpinInput, kNumWheels> wheels;
    for (int i = 0; i < kNumWheels; ++i) {
      wheels[i].inertia = 1.2, wheels[i].radius = R, wheels[i].friction_torque = 4.0;
      // No slopes given (NaN): the solve's secant path.
      wheels[i].fx = [=](double w, double* slope) {
        if (slope) *slope = std::nan("");
        return is_front(i) ? 20.0 * Fz * (w * R - v) / v : tire_fx(w);
      };
    }
    DrivelineState s;
    s.gearbox.gear = 1;
    s.clutch.engagement = 1.0, s.clutch.closed = true;
    for (int i = 0; i < kNumWheels; ++i) s.wheel_speed[i] = (is_front(i) ? 1.0 : 1.0 + slip0) * v / R;
    const double G = car.driveline.gear_ratios[0] * car.driveline.final_drive;
    s.engine.speed = G * s.wheel_speed[2];
    DriverInputs in;
    in.throttle = 0.0;
    in.automatic = false;
    for (int step = 0; step < 100; ++step) {
      const double we = s.engine.speed, wr = 0.5 * (s.wheel_speed[2] + s.wheel_speed[3]);
      driveline_step(car, s, in, wheels, dt);
      ASSERT_LE(s.engine.speed, we + 1e-9) << "slip " << slip0 << ", step " << step;
      ASSERT_LE(0.5 * (s.wheel_speed[2] + s.wheel_speed[3]), wr + 1e-9) << "slip " << slip0 << ", step " << step;
    }
  }
}

// The wheel-spin solve with the tire's own slope (Newton, warm-started from the last root of the step) lands on the
// root the slope-free solve (secant slopes) finds, for the C5's rear tyre from hard braking through the peak to
// wheelspin: both leave |h| under the solve's tolerance 1e-7 (I/h + 1) [N m], so they agree to 1e-6 rad/s (h's
// slope is at least I/h = 1.3e3 N m s/rad here), and so do the responses d(omega)/dT to 1e-3 relative (the
// secant's slope is the chord of iterates a fraction of a rad/s apart).
TEST(Driveline, SpinSolveWithTireSlopesFindsTheSecantSolvesRoot) {
  const CarParams car = c5();
  const TireParams& tp = car.tire(kRearLeft);
  const auto model = make_tire_model(tp);
  const double dt = 1e-3, v = 20.0, Tf = 5.0;
  PatchKinematics k;
  k.fz = 4500, k.vx = v, k.vy = 0.4, k.camber = 0.01, k.corner_mass = 4500 / 9.81, k.dt = dt;
  const TireState st{0.0, 0.0, 0.02, 0.01};
  set_relaxation(*model, st, k);
  const PatchFx fx(*model, st, k);
  WheelSpinInput with, without;
  with.inertia = without.inertia = tp.spin_inertia;
  with.radius = without.radius = tp.radius;
  with.friction_torque = without.friction_torque = Tf;
  with.fx = [&](double w, double* s) { return fx(w, s); };
  without.fx = [&](double w, double* s) {
    if (s) *s = std::nan("");
    return fx(w);
  };
  const double Ih = tp.spin_inertia / dt, tol = 1e-7 * (Ih + 1.0);
  for (double slip0 : {-0.2, 0.0, 0.1})
    for (double T : {-4000.0, -800.0, 0.0, 300.0, 1500.0, 5000.0}) {
      const double w0 = (1.0 + slip0) * v / tp.radius;
      double r1 = 0.0, r2 = 0.0, r3 = 0.0;
      WheelSpinCache cache;
      solve_wheel_spin(with, w0, T - 200.0, dt, nullptr, &cache);  // a first solve of the step, then warm
      const double x1 = solve_wheel_spin(with, w0, T, dt, &r1, &cache);
      const double x2 = solve_wheel_spin(without, w0, T, dt, &r2);
      const double x3 = solve_wheel_spin(with, w0, T, dt, &r3);
      const double residual = tp.spin_inertia / dt * (x1 - w0) - T + tp.radius * fx(x1) + Tf * (x1 > 0 ? 1 : -1);
      EXPECT_LT(std::fabs(residual), tol) << "slip " << slip0 << " T " << T;
      EXPECT_NEAR(x1, x2, 1e-6) << "slip " << slip0 << " T " << T;
      EXPECT_NEAR(x1, x3, 1e-6) << "slip " << slip0 << " T " << T;
      EXPECT_NEAR(r1, r2, 1e-3 * r2) << "slip " << slip0 << " T " << T;
      EXPECT_NEAR(r1, r3, 1e-6 * r3);
    }
}

TEST(Gearbox, AutoshifterNeverHunts) {
  Simulation sim(c5(), make_ground("dragstrip"), test::at_rate(250));
  std::vector<double> shifts;
  int last = 0, top = 0;
  auto drive = [&](double throttle, double t) {
    DriverInputs in;
    in.throttle = throttle;
    for (long i = 0; i < std::lround(t / sim.dt()); ++i) {
      in.gear = sim.snapshot().time < 0.01 ? 1 : kGearKeep;
      ASSERT_EQ(sim.step(in), kStepOk);
      const int n = sim.driveline().gearbox.shifts;
      if (n != last) { shifts.push_back(sim.snapshot().time); last = n; }
      top = std::max(top, sim.snapshot().gear);
    }
  };
  drive(1.0, 15.0);
  drive(0.0, 5.0);
  drive(0.3, 20.0);
  drive(0.6, 10.0);
  drive(0.1, 10.0);
  ASSERT_GE(shifts.size(), 4u);
  EXPECT_GE(top, 4);
  for (size_t i = 1; i < shifts.size(); ++i) EXPECT_GE(shifts[i] - shifts[i - 1], 0.5) << "shift " << i;
}

// Reverse gear drives the car backwards.
TEST(Gearbox, ReverseDrivesBackwards) {
  Simulation sim(c5(), make_ground("flat"), test::at_rate(250));
  DriverInputs in;
  in.gear = kGearReverse;
  in.throttle = 0.3;
  ASSERT_TRUE(run_for(sim, in, 4.0));
  EXPECT_LT(sim.snapshot().velocity_body.x(), -2.0);
  EXPECT_EQ(sim.snapshot().gear, kGearReverse);
}

// Launch clutch: from standstill in 1st with no clutch input the car pulls away, and the clutch ends up closed.
TEST(Clutch, AutomaticLaunchFromStandstill) {
  Simulation sim(c5(), make_ground("flat"), test::at_rate(250));
  DriverInputs in;
  in.gear = 1;
  in.automatic = false;
  in.throttle = 0.3;
  ASSERT_TRUE(run_for(sim, in, 8.0));
  EXPECT_GT(sim.snapshot().velocity_body.x(), 5.0);
  EXPECT_NEAR(sim.snapshot().clutch_engagement, 1.0, 1e-9);  // closed once it has locked up
  EXPECT_TRUE(sim.driveline().clutch.locked);
  // Pressing the clutch pedal opens it: no drive torque reaches the wheels.
  in.clutch = 1.0;
  ASSERT_TRUE(run_for(sim, in, 0.5));
  EXPECT_NEAR(sim.snapshot().wheels[kRearLeft].drive_torque, 0.0, 1e-6);  // round-off of the spin solve only
}

// Brakes can lock a wheel: full pedal at 100 km/h stops the front wheels' rotation while the car still moves (the
// brakes' capacity, so with the C5's ABS off; test_driver_aids checks that ABS keeps them turning).
TEST(Brakes, FullPedalLocksTheFrontWheels) {
  CarParams car = c5();
  car.abs.enabled = false;
  Simulation sim(car, make_ground("dragstrip"), test::at_rate(250));
  sim.set_initial_speed(27.8);
  DriverInputs in;
  in.gear = kGearNeutral;
  in.brake = 1.0;
  ASSERT_TRUE(run_for(sim, in, 0.5));
  EXPECT_GT(sim.snapshot().velocity_body.x(), 10.0);
  EXPECT_EQ(sim.snapshot().wheels[kFrontLeft].spin, 0.0);
  EXPECT_LT(sim.snapshot().wheels[kFrontLeft].slip_ratio, -0.9);
}

}  // namespace
}  // namespace apex

namespace apex {
namespace {

// Sequential manual shifting: an up request moves one gear up after the shift time; a down request that would
// over-rev the engine is refused, one that does not is taken.
TEST(Gearbox, SequentialShiftingWithOverRevProtection) {
  const CarParams car = test::c5();
  Simulation sim(car, make_ground("dragstrip"), test::at_rate(250));
  sim.set_initial_speed(30.0, 2);
  DriverInputs in;
  in.automatic = false;
  in.throttle = 0.2;
  in.shift_up = true;
  ASSERT_EQ(sim.step(in), kStepOk);
  in.shift_up = false;
  ASSERT_TRUE(run_for(sim, in, car.driveline.shift_time + 0.1));
  EXPECT_EQ(sim.snapshot().gear, 3);
  // 30 m/s in 1st would be 30 / 0.339 * 2.66 * 3.42 = 805 rad/s, far past the 628 rad/s redline: refused.
  in.shift_down = true;
  ASSERT_EQ(sim.step(in), kStepOk);
  in.shift_down = false;
  ASSERT_TRUE(run_for(sim, in, car.driveline.shift_time + 0.1));
  EXPECT_EQ(sim.snapshot().gear, 2);  // 3 -> 2 is fine (about 470 rad/s)
  in.shift_down = true;
  ASSERT_EQ(sim.step(in), kStepOk);
  in.shift_down = false;
  ASSERT_TRUE(run_for(sim, in, car.driveline.shift_time + 0.1));
  EXPECT_EQ(sim.snapshot().gear, 2);  // 2 -> 1 would over-rev
}

}  // namespace
}  // namespace apex
