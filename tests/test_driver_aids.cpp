// ABS and traction control (vehicle/driver_aids.h): the controllers alone (modulator and throttle rates, the fixed
// control period whatever the step), then in the C5 (100-0 km/h with ABS on and off, a full-throttle launch in 1st
// with traction control on and off) at 250 Hz and 60 Hz.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "support.h"
#include "vehicle/driver_aids.h"

namespace apex {
namespace {

using test::c5;

// The controllers' own parameters, independent of the car file (round values near the C5's).
AbsParams abs_params() {
  AbsParams p;
  p.enabled = true;
  p.release_slip = 0.15;
  p.reapply_slip = 0.08;
  p.release_rate = 30.0;
  p.apply_rate = 8.0;
  p.rebuild_fraction = 0.8;
  p.probe_rate = 1.0;
  p.control_period = 0.01;
  p.min_speed = 2.0;
  return p;
}

AbsInputs braking(double slip, double speed = 20.0) {
  AbsInputs in;
  in.slip.fill(slip);
  in.speed = speed;
  in.pedal = true;
  return in;
}

// ---- ABS modulator alone ------------------------------------------------------------------------------------

// Contract: the first decision is at the first control instant (one period after the start), whatever the step;
// from there the modulator dumps at release_rate down to 0, and the returned factor is its exact mean over each
// step (the brake impulse does not depend on the step). Checked against the closed form 1 - r (t - T) and its
// integral at 1 kHz, 250 Hz and 100 Hz (steps up to the control period), to rounding (1e-12).
TEST(AbsModulator, DumpStartsAtTheControlInstantAndRunsAtTheReleaseRate) {
  const AbsParams p = abs_params();
  const double T = p.control_period, r = p.release_rate;
  const auto closed = [&](double t) { return std::clamp(1.0 - r * (t - T), 0.0, 1.0); };
  const auto impulse = [&](double t) {  // integral of the closed form from 0 to t
    if (t <= T) return t;
    if (t <= T + 1.0 / r) return t - 0.5 * r * (t - T) * (t - T);
    return T + 0.5 / r;
  };
  for (double hz : {1000.0, 250.0, 100.0}) {
    AbsState s;
    const double h = 1.0 / hz;
    double sum = 0.0;
    for (long k = 0; k < std::lround(0.1 * hz); ++k) {
      const auto m = abs_step(p, s, braking(-0.5), h);
      const double t = (k + 1) * h;
      sum += m[0] * h;
      for (int i = 0; i < kNumWheels; ++i) EXPECT_NEAR(s.channel[i].modulator, closed(t), 1e-12) << hz << " Hz";
      EXPECT_NEAR(sum, impulse(t), 1e-12) << hz << " Hz, t " << t;
      EXPECT_EQ(s.channel[0].active, t >= T - 1e-12) << hz << " Hz, t " << t;
    }
    EXPECT_EQ(s.channel[0].phase, AbsPhase::kDump);
  }
}

// Contract: with steps longer than the control period the sim supplies one sample per step, and an instant that
// finds no new sample holds instead of acting twice on the same one. At 60 Hz with the wheel locked throughout:
// step 1 has the instant at 10 ms (dump to 16.7 ms: 0.8), step 2 those at 20 ms (dump) and 30 ms (no new sample:
// hold; 0.4), step 3 holds to 40 ms, dumps to 50 ms (0.1), step 4 dumps from 60 ms to 0. Tolerance 1e-12.
TEST(AbsModulator, AnInstantWithoutANewSampleHolds) {
  const AbsParams p = abs_params();
  AbsState s;
  const double expected[] = {0.8, 0.4, 0.1, 0.0};
  for (double e : expected) {
    abs_step(p, s, braking(-0.5), 1.0 / 60.0);
    EXPECT_NEAR(s.channel[0].modulator, e, 1e-12);
  }
}

// Contract: the three phases and the pressure memory. Past -release the modulator dumps, or holds once the wheel
// is recovering (its slip back up since the last sample); a slip inside the band (between -release and -reapply)
// holds; above -reapply the modulator builds at apply_rate up to rebuild_fraction x the level at which the wheel
// began to lock, then at probe_rate; the channel stays active until an instant finds it at full pressure with the
// wheel stable. 1 kHz; each input applies from the first instant after it is given. Tolerance 1e-9.
TEST(AbsModulator, DumpHoldBuildWithPressureMemory) {
  const AbsParams p = abs_params();
  AbsState s;
  double t = 0.0;
  auto run_to = [&](double slip, double t_end) {
    for (; t < t_end - 1e-9; t += 0.001) abs_step(p, s, braking(slip), 0.001);
  };
  const AbsChannelState& c = s.channel[0];
  run_to(-0.5, 0.02);  // dump from the instant at 10 ms: 1 - 30 x 0.01
  EXPECT_NEAR(c.modulator, 0.7, 1e-9);
  EXPECT_NEAR(c.lock_level, 1.0, 1e-12);
  run_to(-0.3, 0.03);  // still past the threshold but recovering (-0.5 -> -0.3): hold from the instant at 30 ms
  EXPECT_EQ(c.phase, AbsPhase::kHold);
  run_to(-0.10, 0.04);  // in the band: held
  EXPECT_EQ(c.phase, AbsPhase::kHold);
  EXPECT_NEAR(c.modulator, 0.4, 1e-9);
  EXPECT_TRUE(c.active);
  run_to(-0.02, 0.09);  // recovered: build from 50 ms at 8/s towards the knee 0.8 x 1.0
  EXPECT_EQ(c.phase, AbsPhase::kBuild);
  EXPECT_NEAR(c.modulator, 0.4 + 8.0 * 0.04, 1e-9);
  run_to(-0.02, 0.12);  // knee reached at 100 ms, then the probe at 1/s
  EXPECT_NEAR(c.modulator, 0.8 + 1.0 * 0.02, 1e-9);
  run_to(-0.5, 0.14);  // locks again at the instant at 130 ms, at 0.83: the new lock level
  EXPECT_NEAR(c.lock_level, 0.83, 1e-9);
  EXPECT_NEAR(c.modulator, 0.83 - 0.3, 1e-9);
  run_to(-0.02, 0.25);  // dump to 150 ms (0.23), fast to 0.8 x 0.83 = 0.664 at 204.25 ms, probe after
  EXPECT_NEAR(c.modulator, 0.664 + 1.0 * (0.25 - 0.20425), 1e-9);
  run_to(-0.02, 0.62);  // full pressure at 0.540 s; the next instant finds it there with the wheel stable
  EXPECT_DOUBLE_EQ(c.modulator, 1.0);
  EXPECT_FALSE(c.active);
}

// Contract: decisions happen on the control period's grid, not per step: a slip signal that changes only at the
// control instants gives the same modulator every 20 ms at 1 kHz, 500, 250, 200 and 100 Hz (1e-12), 250 Hz
// included although its steps straddle the instants. The signal drives full dump, hold and build cycles.
TEST(AbsModulator, SameCycleOnTheControlGridWhateverTheStep) {
  const AbsParams p = abs_params();
  // Per 10 ms interval, in a 100 ms pattern: locked 30 ms, recovering in the band 20 ms, stable 50 ms.
  const auto slip = [](double t) {
    const int k = static_cast<int>(std::floor(t / 0.01 + 1e-9)) % 10;
    return k < 3 ? -0.4 : (k < 5 ? -0.1 : -0.03);
  };
  std::vector<std::vector<double>> traces;
  for (double hz : {1000.0, 500.0, 250.0, 200.0, 100.0}) {
    AbsState s;
    const double h = 1.0 / hz;
    const long per = std::lround(0.02 * hz);
    std::vector<double> m;
    for (long k = 0; k < std::lround(0.6 * hz); ++k) {
      abs_step(p, s, braking(slip(k * h)), h);
      if ((k + 1) % per == 0) m.push_back(s.channel[2].modulator);
    }
    traces.push_back(m);
  }
  for (size_t r = 1; r < traces.size(); ++r) {
    ASSERT_EQ(traces[r].size(), traces[0].size());
    for (size_t i = 0; i < traces[0].size(); ++i) EXPECT_NEAR(traces[r][i], traces[0][i], 1e-12) << r << ", " << i;
  }
  const auto [lo, hi] = std::minmax_element(traces[0].begin(), traces[0].end());
  EXPECT_LT(*lo, 0.3);  // it dumped
  EXPECT_GT(*hi, 0.5);  // and built back
}

// Contract: below min_speed, or with the pedal released, the ABS stands aside at its next control instant: full
// driver pressure, inactive, so a car can stop and hold on its brakes. Disabled, the factor is exactly 1.
TEST(AbsModulator, StandsAsideBelowMinSpeedOrPedalUpAndWhenDisabled) {
  AbsParams p = abs_params();
  AbsState s;
  for (int k = 0; k < 30; ++k) abs_step(p, s, braking(-1.0, 10.0), 0.001);
  EXPECT_TRUE(s.channel[0].active);
  EXPECT_LT(s.channel[0].modulator, 1.0);
  for (int k = 0; k < 10; ++k) abs_step(p, s, braking(-1.0, 1.9), 0.001);
  EXPECT_FALSE(s.channel[0].active);
  EXPECT_EQ(s.channel[0].modulator, 1.0);
  for (int k = 0; k < 30; ++k) abs_step(p, s, braking(-1.0, 10.0), 0.001);
  AbsInputs up = braking(-1.0, 10.0);
  up.pedal = false;
  for (int k = 0; k < 10; ++k) abs_step(p, s, up, 0.001);
  EXPECT_FALSE(s.channel[0].active);
  EXPECT_EQ(s.channel[0].modulator, 1.0);
  p.enabled = false;
  AbsState off;
  EXPECT_EQ(abs_step(p, off, braking(-1.0), 0.004)[0], 1.0);
  EXPECT_EQ(off.channel[0].modulator, 1.0);
}

// ---- traction control alone ---------------------------------------------------------------------------------

TractionControlParams tc_params() {
  TractionControlParams p;
  p.enabled = true;
  p.slip_target = 0.08;
  p.slip_band = 0.05;
  p.cut_rate = 10.0;
  p.restore_rate = 2.0;
  p.control_period = 0.01;
  p.min_reference_speed = 1.0;
  return p;
}

// Contract: from the first control instant on, a slip a band or more above the target cuts the throttle factor
// at cut_rate, a slip a band or more below it restores it at restore_rate, and in between the rate is in
// proportion (half a band above: half the cut rate); each rate applies from the first instant after the slip is
// given. A closed throttle resets the factor to 1. 250 Hz and 100 Hz against the closed form, 1e-12.
TEST(TractionControl, CutRestoreAndProportionalRates) {
  const TractionControlParams p = tc_params();
  const auto next_instant = [](double t) { return (std::floor(t / 0.01 + 1e-9) + 1.0) * 0.01; };
  for (double hz : {250.0, 100.0}) {
    TractionControlState s;
    const double h = 1.0 / hz;
    long k = 0;
    const auto run_to = [&](double slip, double t_end) {
      for (; (k + 1) * h <= t_end + 1e-12; ++k) traction_control_step(p, s, slip, true, h);
      return k * h;
    };
    const double t1 = run_to(0.5, 0.05);
    EXPECT_NEAR(s.throttle_factor, 1.0 - p.cut_rate * (t1 - 0.01), 1e-12) << hz;
    EXPECT_TRUE(s.active);
    const double f1 = s.throttle_factor, t2 = run_to(0.0, 0.2), i1 = next_instant(t1);
    EXPECT_NEAR(s.throttle_factor, f1 - p.cut_rate * (i1 - t1) + p.restore_rate * (t2 - i1), 1e-12) << hz;
    const double f2 = s.throttle_factor, t3 = run_to(p.slip_target + 0.5 * p.slip_band, 0.3), i2 = next_instant(t2);
    EXPECT_NEAR(s.throttle_factor, f2 + p.restore_rate * (i2 - t2) - 0.5 * p.cut_rate * (t3 - i2), 1e-12) << hz;
    traction_control_step(p, s, 0.5, false, 0.02);  // throttle closed: reset at the next instant
    EXPECT_EQ(s.throttle_factor, 1.0);
    EXPECT_FALSE(s.active);
  }
  TractionControlParams off = p;
  off.enabled = false;
  TractionControlState s;
  EXPECT_EQ(traction_control_step(off, s, 5.0, true, 0.004), 1.0);
}

// Contract: a slip still above the target but falling since the last sample holds the factor (the cut so far is
// working; cutting on would overshoot while the driveline catches up); once it stops falling the cut resumes.
// 100 Hz (one instant at the end of each step), against the closed form, 1e-12.
TEST(TractionControl, HoldsWhileTheSlipIsAlreadyFalling) {
  const TractionControlParams p = tc_params();
  TractionControlState s;
  const auto step = [&](double slip) {
    traction_control_step(p, s, slip, true, 0.01);
    return s.throttle_factor;
  };
  for (int k = 0; k < 5; ++k) step(0.5);   // cut from the instant at 10 ms: 0.6 at 50 ms
  EXPECT_NEAR(step(0.3), 0.5, 1e-12);      // still cutting to the instant at 60 ms, which sees 0.3 < 0.5: hold
  EXPECT_NEAR(step(0.2), 0.5, 1e-12);      // held; 0.2 < 0.3 at 70 ms: hold again
  EXPECT_NEAR(step(0.2), 0.5, 1e-12);      // held; 0.2 is not falling: cut from 80 ms
  EXPECT_NEAR(step(0.2), 0.4, 1e-12);
}

// ---- in the C5 ----------------------------------------------------------------------------------------------

struct StopRun {
  bool stopped = false;
  double distance = 0.0;                          // [m] from the brake application to rest
  double max_lateral = 0.0;                       // [m] |y| drift
  double max_yaw = 0.0;                           // [rad] heading change
  std::array<double, kNumWheels> min_slip{};      // above 5 m/s
  std::array<double, kNumWheels> longest_lock{};  // [s] longest run of slip < -0.5 above 3 m/s
  std::array<bool, kNumWheels> abs_seen{};
  bool held = false;                              // still at rest 0.5 s after stopping, pedal down
  bool reset_clears = false;                      // reset_car leaves every channel inactive at full pressure
};

// Full pedal from v0 [m/s] in neutral on the flat pad, after 0.2 s to settle on the suspension.
StopRun stop_from(const CarParams& car, double hz, double v0) {
  Simulation sim(car, make_ground("flat"), test::at_rate(hz));
  for (long k = 0; k < std::lround(0.2 * hz); ++k) sim.step(DriverInputs{});
  sim.set_initial_speed(v0);
  const SimSnapshot start = sim.snapshot();
  DriverInputs in;
  in.gear = kGearNeutral;
  in.brake = 1.0;
  StopRun r;
  std::array<double, kNumWheels> lock{};
  for (long k = 0; k < std::lround(8.0 * hz) && !r.stopped; ++k) {
    EXPECT_EQ(sim.step(in), kStepOk);
    const SimSnapshot& s = sim.snapshot();
    r.max_lateral = std::max(r.max_lateral, std::fabs(s.chassis.position.y() - start.chassis.position.y()));
    r.max_yaw = std::max(r.max_yaw, std::fabs(s.yaw - start.yaw));
    for (int i = 0; i < kNumWheels; ++i) {
      r.abs_seen[i] = r.abs_seen[i] || s.wheels[i].abs_active;
      if (s.velocity_body.x() < 3.0) continue;
      const double sr = s.wheels[i].slip_ratio;
      // The deepest slip is taken above 5 m/s: below, the tire's slip lags over sigma / v (0.6 m at 3 m/s is
      // 0.2 s, 12 steps at 60 Hz) while one step of brake torque stops the slow wheel, so a 60 Hz loop can touch
      // -1 for a step or two there (the lock bound below still holds it to 0.05 s).
      if (s.velocity_body.x() > 5.0) r.min_slip[i] = std::min(r.min_slip[i], sr);
      lock[i] = sr < -0.5 ? lock[i] + sim.dt() : 0.0;
      r.longest_lock[i] = std::max(r.longest_lock[i], lock[i]);
    }
    if (s.speed < 0.05) {
      r.stopped = true;
      r.distance = s.chassis.position.x() - start.chassis.position.x();
    }
  }
  if (r.stopped) {
    for (long k = 0; k < std::lround(0.5 * hz); ++k) sim.step(in);
    r.held = sim.snapshot().speed < 0.05;
  }
  sim.reset_car(sim.last_valid_pose());
  r.reset_clears = true;
  for (const AbsChannelState& c : sim.abs_state().channel) r.reset_clears &= !c.active && c.modulator == 1.0;
  return r;
}

CarParams without_abs() {
  CarParams car = c5();
  car.abs.enabled = false;
  return car;
}

void print(const char* what, double hz, const StopRun& r) {
  std::printf("%s at %.0f Hz: 100-0 km/h in %.2f m; min slip %.2f %.2f %.2f %.2f; longest lock %.3f %.3f %.3f %.3f s\n",
              what, hz, r.distance, r.min_slip[0], r.min_slip[1], r.min_slip[2], r.min_slip[3], r.longest_lock[0],
              r.longest_lock[1], r.longest_lock[2], r.longest_lock[3]);
}

// 100-0 km/h at full pedal, 250 Hz and 60 Hz. With ABS (the C5 as shipped): every channel regulates, no wheel
// stays locked (slip beyond -0.5 for at most 0.05 s at a time above 3 m/s, where a locked wheel would sit at -1
// for seconds), the car stops and then holds on its brakes (ABS stands aside below 2 m/s), straight (drift
// < 5 cm, heading < 0.5 deg: a symmetric car on flat ground), and reset_car clears the controller. Without ABS all
// four wheels lock (slip below -0.9 for more than 1 s). ABS stops shorter than the locked wheels, or at worst
// equal within 3 %: it works the tires near their peak, a locked tire slides at less (89 % of the peak with the
// '89 set, 72 % with the MF 6.1 set); the tolerance covers a tire whose sliding grip is close to its peak.
// At 60 Hz the controller sees one slip sample per 16.7 ms step (its 200 Hz loop holds in between): on the first
// cycle, from full pedal at once, the front wheels pass the threshold within a step and stay beyond -0.5 slip for
// up to 5 steps (83 ms; about -0.6 at worst) while the modulator dumps, one a step longer than the other (the
// .tir's asymmetric terms), which yaws the car by 0.6-0.7 deg and moves it 0.2 m sideways in the 36 m stop. The
// 60 Hz limits are those: 0.1 s, -0.8 slip, 0.3 m, 1 deg (a locked wheel: 2.9 s at -1). Until 2026-12-18 the 60 Hz
// case passed the 250 Hz limits only because the start set the ODE wheel bodies spinning and their lock to the
// chassis then kicked it in pitch (400 N m s at 100 km/h); without that kick the old code gave these same figures.
TEST(AbsInTheCar, BrakingFrom100KmhWithAndWithoutAbs) {
  struct Limits {
    double hz, lock_s, min_slip, lateral_m, yaw_deg;
  };
  for (const Limits lim : {Limits{250.0, 0.05, -0.6, 0.05, 0.5}, Limits{60.0, 0.1, -0.8, 0.3, 1.0}}) {
    const double hz = lim.hz;
    const StopRun on = stop_from(c5(), hz, 100.0 / 3.6), off = stop_from(without_abs(), hz, 100.0 / 3.6);
    print("ABS on ", hz, on);
    print("ABS off", hz, off);
    ASSERT_TRUE(on.stopped) << hz;
    ASSERT_TRUE(off.stopped) << hz;
    for (int i = 0; i < kNumWheels; ++i) {
      EXPECT_TRUE(on.abs_seen[i]) << kWheelSuffix[i] << " at " << hz << " Hz";
      EXPECT_LE(on.longest_lock[i], lim.lock_s) << kWheelSuffix[i] << " at " << hz << " Hz";
      EXPECT_GT(on.min_slip[i], lim.min_slip) << kWheelSuffix[i] << " at " << hz << " Hz";
      EXPECT_FALSE(off.abs_seen[i]);
      EXPECT_LT(off.min_slip[i], -0.9) << kWheelSuffix[i] << " at " << hz << " Hz";
      EXPECT_GT(off.longest_lock[i], 1.0) << kWheelSuffix[i] << " at " << hz << " Hz";
    }
    EXPECT_TRUE(on.held) << hz;
    EXPECT_TRUE(on.reset_clears) << hz;
    EXPECT_LT(on.max_lateral, lim.lateral_m) << hz;
    EXPECT_LT(on.max_yaw, units::deg_to_rad(lim.yaw_deg)) << hz;
    EXPECT_LT(on.distance, 1.03 * off.distance) << hz << " Hz: ABS " << on.distance << " m, locked " << off.distance;
  }
}

struct LaunchRun {
  double max_slip = 0.0;   // worst driven wheel, from 1 s to the end
  double mean_slip = 0.0;  // mean of the worst driven wheel over the same window
  double speed = 0.0;      // [m/s] at the end
  bool tc_seen = false;
};

// Full throttle from rest in 1st, automatic shifter off, on the flat pad (the launch clutch bites from 1000 rpm).
LaunchRun launch(const CarParams& car, double hz, double duration) {
  Simulation sim(car, make_ground("flat"), test::at_rate(hz));
  DriverInputs in;
  in.gear = 1;
  in.automatic = false;
  in.throttle = 1.0;
  LaunchRun r;
  double sum = 0.0;
  long n = 0;
  for (long k = 0; k < std::lround(duration * hz); ++k) {
    EXPECT_EQ(sim.step(in), kStepOk);
    const SimSnapshot& s = sim.snapshot();
    r.tc_seen = r.tc_seen || s.tc_active;
    if (s.time < 1.0) continue;
    const double slip = std::max(s.wheels[kRearLeft].slip_ratio, s.wheels[kRearRight].slip_ratio);
    r.max_slip = std::max(r.max_slip, slip);
    sum += slip;
    ++n;
  }
  r.mean_slip = n ? sum / n : 0.0;
  r.speed = sim.snapshot().speed;
  return r;
}

// Full throttle from rest in 1st for 2.5 s at 250 Hz and 60 Hz. With traction control (the C5 as shipped) it acts
// (tc_active seen) and, once the launch's first spin is caught (from 1 s on), holds the rear wheels' slip near the
// target: mean within 0.03 of it, never more than 0.2 above it. Without it the rear tires spin up (mean slip above
// 0.5 and 4 x the controlled one). It does not cost acceleration: at 2.5 s the controlled car is at least 95 % as
// fast as the spinning one (2-3 % faster with the '89 tire, whose spinning grip is 89 % of its peak).
TEST(TractionControlInTheCar, FullThrottleFromRestIn1st) {
  for (double hz : {250.0, 60.0}) {
    CarParams off_car = c5();
    off_car.traction_control.enabled = false;
    const LaunchRun on = launch(c5(), hz, 2.5), off = launch(off_car, hz, 2.5);
    const double target = c5().traction_control.slip_target;
    std::printf("TC on  at %.0f Hz: slip from 1 s max %.3f mean %.3f, %.2f m/s at 2.5 s\n", hz, on.max_slip,
                on.mean_slip, on.speed);
    std::printf("TC off at %.0f Hz: slip from 1 s max %.3f mean %.3f, %.2f m/s at 2.5 s\n", hz, off.max_slip,
                off.mean_slip, off.speed);
    EXPECT_TRUE(on.tc_seen) << hz;
    EXPECT_FALSE(off.tc_seen) << hz;
    EXPECT_NEAR(on.mean_slip, target, 0.03) << hz;
    EXPECT_LT(on.max_slip, target + 0.2) << hz;
    EXPECT_GT(off.mean_slip, 0.5) << hz;
    EXPECT_GT(off.mean_slip, 4.0 * on.mean_slip) << hz;
    EXPECT_GT(on.speed, 0.95 * off.speed) << hz;
  }
}

}  // namespace
}  // namespace apex
