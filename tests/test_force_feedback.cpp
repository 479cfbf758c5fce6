// Force feedback: the torque at the rim comes from the front tires (aligning moment + lateral force through the
// caster trail), returns the wheel to centre, grows with lateral load, and lightens past the front tires' peak slip
// angle; the device layer's gain, damping, centring, filter and limiter do what they say.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/force_feedback.h"
#include "support.h"

namespace apex {
namespace {

struct SteadyState {
  double torque = 0.0;      // [N m] at the steering wheel
  double ay = 0.0;          // [m/s^2]
  double front_alpha = 0.0; // [rad] mean front slip angle
};

// Constant speed (PI on the throttle through the driver model's pedals), constant road-wheel steer, 6 s on the
// flat pad; means over the last second.
SteadyState steady_turn(double steer_deg, double v) {
  Simulation sim(test::c5(), make_ground("flat"), test::at_rate(250));
  sim.set_initial_speed(v, 2);
  DriverInputs in;
  in.steer_angle = units::deg_to_rad(steer_deg);
  SteadyState r;
  int n = 0;
  for (int i = 0; i < 250 * 6; ++i) {
    const SimSnapshot& s = sim.snapshot();
    in.throttle = std::clamp(0.3 + 0.5 * (v - s.speed), 0.0, 1.0);
    in.gear = i == 0 ? 2 : kGearKeep;
    sim.step(in);
    if (i >= 250 * 5) {
      r.torque += sim.snapshot().steering_wheel_torque;
      r.ay += sim.snapshot().accel_body.y();
      r.front_alpha += 0.5 * (sim.snapshot().wheels[kFrontLeft].slip_angle + sim.snapshot().wheels[kFrontRight].slip_angle);
      ++n;
    }
  }
  r.torque /= n, r.ay /= n, r.front_alpha /= n;
  return r;
}

TEST(ForceFeedback, KingpinTorqueFromAligningMomentAndTrail) {
  // Mz adds directly; Fy acts 3.5 cm behind the axis: -0.035 * Fy.
  TireForces l{0, 2000, -40}, r{0, 3000, -60};
  EXPECT_DOUBLE_EQ(kingpin_torque(l, r, 0.035), -100.0 - 0.035 * 5000.0);
}

TEST(ForceFeedback, ReturnsToCentreGrowsWithLoadAndLightensPastThePeak) {
  // Left steer sweep at 15 m/s. In ISO signs a left turn has negative front slip angles and a negative (rightward,
  // centring) torque. |torque| rises with lateral acceleration while the fronts grip, peaks, and falls again once
  // the front slip angle passes the tire's peak (Mz collapses before Fy does): what a driver feels as lightening.
  std::vector<SteadyState> sweep;
  for (double d : {1.0, 2.0, 4.0, 6.0, 9.0, 13.0, 18.0}) {
    sweep.push_back(steady_turn(d, 15.0));
    std::printf("steer %4.1f deg: torque %6.2f N m, ay %5.2f m/s^2, front alpha %6.2f deg\n", d, sweep.back().torque,
                sweep.back().ay, units::rad_to_deg(sweep.back().front_alpha));
  }
  for (const SteadyState& s : sweep) EXPECT_LT(s.torque, 0.0);       // always centring
  EXPECT_GT(-sweep[1].torque, -sweep[0].torque * 1.5);                 // grows with lateral load
  EXPECT_GT(-sweep[2].torque, -sweep[1].torque * 1.3);
  EXPECT_GT(sweep[2].ay, sweep[1].ay);
  size_t peak = 0;
  for (size_t i = 1; i < sweep.size(); ++i) if (-sweep[i].torque > -sweep[peak].torque) peak = i;
  ASSERT_LT(peak + 1, sweep.size()) << "no lightening within the sweep";
  EXPECT_LT(-sweep.back().torque, 0.8 * -sweep[peak].torque);          // at least 20 % lighter past the peak
  EXPECT_GT(sweep.back().ay, 0.9 * sweep[peak].ay);                    // while the car still corners as hard
}

TEST(ForceFeedback, DeviceLayerGainDampingCentringFilterLimiter) {
  FfbParams p;
  p.filter_hz = 0.0;
  p.damping = 0.0;
  p.centring = 0.0;
  FfbState s;
  FfbInput in;
  in.speed = 20.0;
  in.steering_wheel_torque = 2.0;
  EXPECT_DOUBLE_EQ(ffb_output(p, s, in, 0.004), 2.0);  // gain 1, below the knee: passed through
  p.gain = 2.0;
  EXPECT_DOUBLE_EQ(ffb_output(p, s, in, 0.004), 4.0);
  in.steering_wheel_torque = 50.0;                     // far over full scale: limited below max, counted
  const double t = ffb_output(p, s, in, 0.004);
  EXPECT_LE(t, p.max_torque);
  EXPECT_GT(t, 0.99 * p.max_torque);
  EXPECT_NEAR(s.clipping_fraction(), 1.0 / 3.0, 1e-12);
  // Damping opposes the rim's rate; centring acts at rest and is gone by centring_speed.
  p = FfbParams{};
  p.filter_hz = 0.0;
  FfbState s2;
  FfbInput rest;
  rest.steering_wheel_angle = 0.5;
  EXPECT_NEAR(ffb_output(p, s2, rest, 0.004), -p.centring * 0.5, 1e-12);
  rest.speed = p.centring_speed;
  rest.steering_wheel_rate = 2.0;
  EXPECT_NEAR(ffb_output(p, s2, rest, 0.004), -p.damping * 2.0, 1e-12);
  // The filter: a step reaches 1 - exp(-1) of its value after one time constant.
  p = FfbParams{};
  p.damping = p.centring = 0.0;
  p.filter_hz = 10.0;
  FfbState s3;
  FfbInput step;
  step.speed = 20.0;
  step.steering_wheel_torque = 1.0;
  double y = 0.0;
  const double tau = 1.0 / (2.0 * M_PI * p.filter_hz), dt = tau / 50.0;
  for (int i = 0; i < 50; ++i) y = ffb_output(p, s3, step, dt);
  EXPECT_NEAR(y, 1.0 - std::exp(-1.0), 1e-9);
}

}  // namespace
}  // namespace apex
