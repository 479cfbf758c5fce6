// Drivetrain: engine steady states, clutch launch, shifter without hunting, reverse, differential.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "support.h"
#include "vehicle/aero.h"
#include "vehicle/engine.h"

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

// In gear at constant part throttle, the engine's curve torque through the gearing balances drag, rolling
// resistance and the inertia of the car and its wheels: T(w, th) G eta / R = k v^2 + Crr m g + m_eff a (3 %).
// (The approach to top speed has a time constant of about a minute, so a is not yet zero.)
TEST(Engine, InGearForceBalance) {
  const CarParams car = c5();
  Simulation sim(car, make_ground("dragstrip"), test::at_rate(250));
  sim.set_initial_speed(30.0);
  DriverInputs in;
  in.gear = 4;
  in.automatic = false;
  in.throttle = 0.2;
  ASSERT_TRUE(run_for(sim, in, 5.0));
  double m_eff = car.chassis.total_mass;
  for (int i = 0; i < kNumWheels; ++i) m_eff += car.tire(i).spin_inertia / std::pow(car.tire(i).radius, 2);
  const double G = car.driveline.gear_ratios[3] * car.driveline.final_drive;
  double drive = 0.0, resist = 0.0;
  const int n = 250;
  for (int i = 0; i < n; ++i) {
    ASSERT_EQ(sim.step(in), kStepOk);
    const SimSnapshot& s = sim.snapshot();
    const double v = s.velocity_body.x();
    drive += s.engine_torque * G * car.driveline.efficiency / car.rear_tire.radius / n;
    resist += (drag_constant(car.aero) * v * v + car.rear_tire.rolling_resistance * car.chassis.total_mass * g0 +
               m_eff * s.accel_body.x()) / n;
  }
  EXPECT_NEAR(drive, resist, 0.03 * resist);
}

// Automatic shifter: through a full-throttle run, a lift and part-throttle cruising near shift points, no two
// shifts come closer than 0.5 s (no hunting), and the car does reach the upper gears.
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
  EXPECT_NEAR(sim.snapshot().wheels[kRearLeft].drive_torque, 0.0, 1e-9);
}

// Brakes can lock a wheel: full pedal at 100 km/h stops the front wheels' rotation while the car still moves.
TEST(Brakes, FullPedalLocksTheFrontWheels) {
  Simulation sim(c5(), make_ground("dragstrip"), test::at_rate(250));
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
