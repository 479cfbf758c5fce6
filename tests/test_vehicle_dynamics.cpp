// Scenario tests of the whole car: straight line, standstill, slope, coast-down, steering.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "support.h"
#include "vehicle/aero.h"
#include "vehicle/steering.h"

namespace apex {
namespace {

using test::c5;
using test::g0;

// Full throttle from rest with centred steering for 400 m: a mirrored car on a mirrored ground goes straight
// (lateral drift < 0.1 m), and once launched (the rear tires have hooked up: slip ratio below 0.15 for the first
// time after the wheelspin of 1st and 2nd gear) the driven wheels' speed carries no oscillation: the residual
// from a 0.2 s local quadratic fit (Savitzky-Golay: it follows the smooth curve of the tires hooking up, an
// oscillation it does not) stays below 1 % outside the gear shifts and clutch slip (a slipping clutch locking up
// is a real corner in the wheel speed, not an oscillation). Traction control off: its cuts (after a shift's clutch
// lock-up spins the wheels) are deliberate corners in the wheel speed too; test_driver_aids covers them.
TEST(StraightLine, FullThrottle400m) {
  CarParams car = c5();
  car.traction_control.enabled = false;
  Simulation sim(car, make_ground("dragstrip"), test::at_rate(250));
  DriverInputs in;
  in.gear = 1;
  in.throttle = 1.0;
  std::vector<double> w, t;
  std::vector<int> gear;
  double launched_at = -1.0;
  double max_dev = 0.0;
  while (sim.snapshot().chassis.position.x() < 400.0) {
    ASSERT_EQ(sim.step(in), kStepOk);
    in.gear = kGearKeep;
    const SimSnapshot& s = sim.snapshot();
    max_dev = std::max(max_dev, std::fabs(s.chassis.position.y()));
    w.push_back(0.5 * (s.wheels[kRearLeft].spin + s.wheels[kRearRight].spin));
    t.push_back(s.time);
    const double slip = 0.5 * (s.wheels[kRearLeft].slip_ratio + s.wheels[kRearRight].slip_ratio);
    if (launched_at < 0.0 && s.time > 1.0 && s.clutch_engagement == 1.0 && slip < 0.15) launched_at = s.time;
    gear.push_back(s.gear + (s.clutch_engagement < 1.0 ? 100 : 0) + (s.clutch_locked ? 0 : 200));
    ASSERT_LT(s.time, 40.0);
  }
  EXPECT_LT(max_dev, 0.1);
  const int half = 25;  // 0.1 s at 250 Hz
  // Savitzky-Golay weights of the centre point of a quadratic fit over 2 half + 1 samples.
  std::vector<double> sg;
  const double m = half;
  for (int j = -half; j <= half; ++j)
    sg.push_back((3.0 * (3.0 * m * m + 3.0 * m - 1.0) - 15.0 * j * j) / ((2 * m + 3) * (2 * m + 1) * (2 * m - 1)));
  double worst = 0.0;
  for (size_t i = half; i + half < w.size(); ++i) {
    if (launched_at < 0.0 || t[i] < launched_at) continue;
    bool steady = true;
    for (size_t j = i - half; j <= i + half; ++j) steady &= gear[j] == gear[i];
    if (!steady) continue;
    double fit = 0.0;
    for (size_t j = i - half; j <= i + half; ++j) fit += sg[j + half - i] * w[j];
    worst = std::max(worst, std::fabs(w[i] - fit) / fit);
  }
  EXPECT_GT(launched_at, 0.0);
  EXPECT_LT(worst, 0.01);
}

// At rest on flat ground, brakes off: the car stays within 1 cm over 60 s, at 30 Hz and at 1 kHz.
TEST(Standstill, FlatGroundNoDrift) {
  for (double hz : {30.0, 1000.0}) {
    Simulation sim(c5(), make_ground("flat"), test::at_rate(hz));
    ASSERT_TRUE(run_for(sim, DriverInputs{}, 2.0));  // settle on the springs
    const Vec3 p0 = sim.snapshot().chassis.position;
    double worst = 0.0;
    for (long i = 0; i < std::lround(60.0 * hz); ++i) {
      ASSERT_EQ(sim.step(DriverInputs{}), kStepOk);
      const Vec3 d = sim.snapshot().chassis.position - p0;
      worst = std::max(worst, std::hypot(d.x(), d.y()));
    }
    EXPECT_LT(worst, 0.01) << hz << " Hz";
  }
}

// Handbrake on the 15 % slope at 60 Hz: creep along the slope < 1 cm in 30 s (after the 2 s settle).
TEST(Standstill, HandbrakeHoldsOn15PercentSlope) {
  Simulation sim(c5(), make_ground("slope15"), test::at_rate(60));
  DriverInputs in;
  in.handbrake = 1.0;
  ASSERT_TRUE(run_for(sim, in, 2.0));
  const Vec3 p0 = sim.snapshot().chassis.position;
  ASSERT_TRUE(run_for(sim, in, 30.0));
  EXPECT_LT((sim.snapshot().chassis.position - p0).norm(), 0.01);
}

// Without the handbrake the same car rolls down the slope (the hold above is the brake's, not a stuck tire).
TEST(Standstill, RollsDownSlopeWithoutBrakes) {
  Simulation sim(c5(), make_ground("slope15"), test::at_rate(60));
  ASSERT_TRUE(run_for(sim, DriverInputs{}, 5.0));
  EXPECT_LT(sim.snapshot().velocity_body.x(), -1.0);
}

// Coast-down from 100 km/h in neutral against the force balance: (m + sum I/R^2) dv/dt = -(k v^2 + F_rr(v)),
// F_rr the tires' rolling resistance moments over their radii at the static loads (the Magic Formula's My grows
// with speed: QSY3, QSY4), integrated finely; speeds after 10 s and 30 s within 5 % of the balance's speed loss.
TEST(CoastDown, MatchesDragAndRollingFormula) {
  const CarParams car = c5();
  Simulation sim(car, make_ground("dragstrip"), test::at_rate(250));
  const double v0 = units::kmh_to_m_per_s(100.0);
  sim.set_initial_speed(v0);
  DriverInputs in;
  in.gear = kGearNeutral;
  const double k = drag_constant(car.aero), m = car.chassis.total_mass;
  double m_eff = m;
  std::array<std::unique_ptr<TireModel>, kNumWheels> tire;
  std::array<double, kNumWheels> fz{};
  for (int i = 0; i < kNumWheels; ++i) {
    m_eff += car.tire(i).spin_inertia / (car.tire(i).radius * car.tire(i).radius);
    tire[i] = make_tire_model(car.tire(i));
    const double share = i < 2 ? car.chassis.front_weight_fraction : 1.0 - car.chassis.front_weight_fraction;
    fz[i] = 0.5 * share * m * g0;
  }
  const auto rolling = [&](double v) {
    double f = 0.0;
    for (int i = 0; i < kNumWheels; ++i) f += tire[i]->rolling_resistance_moment(fz[i], v, 0.0) / car.tire(i).radius;
    return f;
  };
  ASSERT_TRUE(run_for(sim, in, 0.5));  // settle on the springs; the comparison starts here
  const double v_start = sim.snapshot().velocity_body.x();
  double v = v_start, t = 0.0;
  for (const double t_check : {10.0, 30.0}) {
    for (; t < t_check - 1e-9; t += 1e-3) v -= 1e-3 * (k * v * v + rolling(v)) / m_eff;
    ASSERT_TRUE(run_for(sim, in, 10.0 * (t_check == 10.0 ? 1.0 : 2.0)));
    const double sim_loss = v_start - sim.snapshot().velocity_body.x(), formula_loss = v_start - v;
    EXPECT_NEAR(sim_loss, formula_loss, 0.05 * formula_loss) << "after " << t_check << " s";
  }
}

// The spinning wheels' gyroscopic moment: in a steady left turn at 130 km/h each wheel's moment on the car is
// I w r about the car's forward axis (w the wheel's spin, r the yaw rate: the spin axis turns with the car), and
// it rolls the car outward (positive about +x in a left turn), as the precession of L = I w a requires.
TEST(Gyroscopic, WheelSpinRollsTheCarOutwardInATurn) {
  const CarParams car = c5();
  Simulation sim(car, make_ground("flat"), test::at_rate(250));
  sim.set_initial_speed(units::kmh_to_m_per_s(130.0), 5);
  DriverInputs in;
  in.gear = kGearKeep;
  in.automatic = false;
  in.throttle = 0.35;
  in.steer_angle = units::deg_to_rad(0.4);
  ASSERT_TRUE(run_for(sim, in, 4.0));
  const SimSnapshot& s = sim.snapshot();
  const double r = s.angular_velocity_body.z();
  ASSERT_GT(r, 0.05);
  const Vec3 fwd = s.chassis.orientation * Vec3::UnitX();
  for (int i = 0; i < kNumWheels; ++i) {
    const double w = s.speed / car.tire(i).radius;
    const double expect = car.tire(i).spin_inertia * w * r;
    EXPECT_NEAR(s.wheels[i].gyro_torque.dot(fwd), expect, 0.05 * expect) << i;
  }
  // The order of magnitude: about 26 N m a wheel at 130 km/h and 0.2 rad/s.
  EXPECT_NEAR(car.front_tire.spin_inertia * units::kmh_to_m_per_s(130.0) / car.front_tire.radius * 0.2, 26.0, 2.0);
}

// Ackermann geometry: both front wheels roll about one centre on the rear axle line.
TEST(Steering, AckermannCommonCentre) {
  const CarParams car = c5();
  const double L = car.wheelbase, t = car.front.track;
  for (double d : {0.05, -0.2, 0.4}) {
    const auto a = wheel_steer_angles(car.steering, L, t, d);
    const double inner = std::fabs(d > 0 ? a[kFrontLeft] : a[kFrontRight]);
    const double outer = std::fabs(d > 0 ? a[kFrontRight] : a[kFrontLeft]);
    EXPECT_GT(inner, outer);
    EXPECT_NEAR(1.0 / std::tan(outer) - 1.0 / std::tan(inner), t / L, 1e-9);
    EXPECT_EQ(a[kRearLeft], 0.0);
  }
}

// A left steer at speed turns the car left (positive yaw rate), rear wheels stay straight, and the front tires'
// aligning torque reaches the steering axis (force feedback source).
TEST(Steering, LeftSteerTurnsLeft) {
  Simulation sim(c5(), make_ground("flat"), test::at_rate(250));
  sim.set_initial_speed(15.0);
  DriverInputs in;
  in.gear = kGearNeutral;
  in.steer_angle = units::deg_to_rad(3.0);
  ASSERT_TRUE(run_for(sim, in, 2.0));
  const SimSnapshot& s = sim.snapshot();
  EXPECT_GT(s.angular_velocity_body.z(), 0.05);
  EXPECT_NEAR(s.wheels[kRearLeft].steer, 0.0, 1e-3);
  EXPECT_GT(s.wheels[kFrontLeft].steer, s.wheels[kFrontRight].steer);  // inner wheel (left) turns more
  EXPECT_GT(std::fabs(s.steer_axis_torque[0]), 1.0);
}

}  // namespace
}  // namespace apex
