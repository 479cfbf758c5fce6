// The car at rest and in steady maneuvers: loads, sag, load transfer against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/driver_model.h"
#include "sim/weight_transfer.h"
#include "support.h"

namespace apex {
namespace {

using test::c5;
using test::g0;

double axle_load(const SimSnapshot& s, int axle) { return s.wheels[2 * axle].fz + s.wheels[2 * axle + 1].fz; }

// At rest the contact forces carry the whole weight (0.5 %), split front/rear as the CG position says (2 %); each
// spring is compressed from its free length by m_corner g / k (2 %), and the body rides at its design height
// (the CG height less the tire's static deflection, 2 %).
TEST(Statics, WheelLoadsAndSag) {
  const CarParams car = c5();
  Simulation sim(car, make_ground("flat"), test::at_rate(250));
  ASSERT_TRUE(run_for(sim, DriverInputs{}, 3.0));
  double total = 0.0;
  for (const auto& w : sim.snapshot().wheels) total += w.fz;
  const double W = car.chassis.total_mass * g0;
  EXPECT_NEAR(total, W, 0.005 * W);
  const double front = axle_load(sim.snapshot(), 0);
  EXPECT_NEAR(front / total, car.chassis.front_weight_fraction, 0.02 * car.chassis.front_weight_fraction);
  for (int i = 0; i < kNumWheels; ++i) {
    const double m_corner = 0.5 * car.chassis.total_mass * (is_front(i) ? car.chassis.front_weight_fraction
                                                                        : 1.0 - car.chassis.front_weight_fraction) -
                            car.tire(i).mass;
    const double sag = m_corner * g0 / car.axle(i).spring_rate;
    const double measured = sim.snapshot().wheels[i].travel + sim.static_sag(i);  // compression from free length
    EXPECT_NEAR(measured, sag, 0.02 * sag) << kWheelSuffix[i];
  }
  const double tire_defl = 0.5 * (car.front_tire.radius - sim.snapshot().wheels[0].center.z() +
                                  car.rear_tire.radius - sim.snapshot().wheels[2].center.z());
  const double ride = car.chassis.cg_height - tire_defl;
  EXPECT_NEAR(sim.snapshot().chassis.position.z(), ride, 0.02 * ride);
  EXPECT_NEAR(tire_defl, 0.25 * W / car.front_tire.vertical_stiffness, 0.003);  // tire spring carries its share
}

// Longitudinal load transfer in steady braking and acceleration: the front axle gains m a h / L (10 %).
TEST(LoadTransfer, SteadyBrakingAndAcceleration) {
  const CarParams car = c5();
  const double W = car.chassis.total_mass * g0;
  const double static_front = W * car.chassis.front_weight_fraction;
  for (const bool braking : {true, false}) {
    Simulation sim(car, make_ground("dragstrip"), test::at_rate(250));
    DriverInputs in;
    if (braking) {
      sim.set_initial_speed(30.0);
      in.gear = kGearNeutral;
      in.brake = 0.35;  // about 0.7 g, no wheel locks
    } else {
      sim.set_initial_speed(15.0, 3);
      in.gear = 3;
      in.automatic = false;
      in.throttle = 1.0;
    }
    ASSERT_TRUE(run_for(sim, in, 1.5));  // pitch settles
    double ax = 0.0, front = 0.0;
    const int n = 200;
    for (int i = 0; i < n; ++i) {
      ASSERT_EQ(sim.step(in), kStepOk);
      ax += sim.snapshot().accel_body.x() / n;
      front += axle_load(sim.snapshot(), 0) / n;
    }
    const double expected = -car.chassis.total_mass * ax * car.chassis.cg_height / car.wheelbase;
    EXPECT_GT(std::fabs(ax), 2.0) << (braking ? "braking" : "accelerating");
    EXPECT_NEAR(front - static_front, expected, 0.10 * std::fabs(expected)) << (braking ? "braking" : "accelerating");
  }
}

// Skidpad: lateral load transfer per axle against the steady-state split by roll stiffness. Hinge-2 joints pass
// the lateral force into the body at the wheel centre, so the roll centre of each axle is at wheel-centre height.
TEST(LoadTransfer, SkidpadLateralByRollStiffness) {
  const CarParams car = c5();
  const GroundMesh g = make_ground("skidpad");
  Simulation sim(car, g, test::at_rate(250));
  DriverModel driver(g.path, g.path_closed, car.wheelbase);
  DriverInputs in;
  in.gear = 2;
  ASSERT_TRUE(run_for(sim, in, 0.5));
  for (int i = 0; i < 250 * 25; ++i) ASSERT_EQ(sim.step(driver.update(sim.snapshot(), 17.0, sim.dt())), kStepOk);
  double ay = 0.0, wheel_moment = 0.0;
  std::array<double, 2> dfz{};
  const int n = 500;
  for (int i = 0; i < n; ++i) {
    ASSERT_EQ(sim.step(driver.update(sim.snapshot(), 17.0, sim.dt())), kStepOk);
    const SimSnapshot& s = sim.snapshot();
    ay += s.accel_body.y() / n;
    wheel_moment += WeightTransfer::wheel_roll_moment(s) / n;
    for (int a = 0; a < 2; ++a) dfz[a] += 0.5 * (s.wheels[2 * a + 1].fz - s.wheels[2 * a].fz) / n;  // outer = right
  }
  ASSERT_GT(ay, 4.0);  // turning left at about 0.55 g
  const double m = car.chassis.total_mass, f = car.chassis.front_weight_fraction;
  double mu = 0.0;
  for (int i = 0; i < kNumWheels; ++i) mu += car.tire(i).mass;
  const double ms = m - mu;
  const double h_s = (m * car.chassis.cg_height - mu * 0.5 * (car.front_tire.radius + car.rear_tire.radius)) / ms;
  const std::array<double, 2> K = {car.front.spring_rate * car.front.track * car.front.track / 2 + car.front.anti_roll_rate,
                                   car.rear.spring_rate * car.rear.track * car.rear.track / 2 + car.rear.anti_roll_rate};
  for (int a = 0; a < 2; ++a) {
    const AxleSuspensionParams& ax = a == 0 ? car.front : car.rear;
    const double R = a == 0 ? car.front_tire.radius : car.rear_tire.radius;
    const double ms_axle = (a == 0 ? f : 1 - f) * m - 2 * (a == 0 ? car.front_tire.mass : car.rear_tire.mass);
    const double h_rc = R;
    const double share = K[a] / (K[0] + K[1]);
    // The wheels' own roll moments (tire overturning couples, gyroscopic) reach the body through the joints and
    // are shared by roll stiffness too (sim/weight_transfer.h).
    const double expected = (ms_axle * ay * h_rc + share * (ms * ay * (h_s - h_rc) + wheel_moment) +
                             2 * car.tire(2 * a).mass * ay * R) / ax.track;
    EXPECT_NEAR(dfz[a], expected, 0.10 * expected) << (a == 0 ? "front" : "rear");
  }
}

}  // namespace
}  // namespace apex
