// The stability battery of `apex bench stability`: its metrics on synthetic trajectories with known answers, the
// thresholds file's strict loading, and a quick battery that fails if the apex car's stability verdict regresses.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/error.h"
#include "io/stability_thresholds.h"
#include "sim/stability.h"
#include "support.h"

namespace apex {
namespace {

// A trajectory of n samples at dt [s] whose position, energy, yaw come from f(sample, t).
template <class F>
Trajectory synthetic(int n, double dt, F f) {
  Trajectory t(n);
  for (int i = 0; i < n; ++i) {
    t[i].time = i * dt;
    f(t[i], i * dt);
  }
  return t;
}

// A car crawling at 1 mm/s along x and 0.5 mm/s along y for 60 s drifts sqrt(60^2 + 30^2) mm horizontally, its
// speed is the crawl speed, and a 2 mm vertical offset does not count as horizontal drift.
TEST(StabilityMetrics, KnownDriftAndSpeed) {
  const Trajectory t = synthetic(601, 0.1, [](TrajectorySample& s, double time) {
    s.position = {1e-3 * time, 0.5e-3 * time, 0.3 + 2e-3 * time / 60.0};
    s.velocity = {1e-3, 0.5e-3, 0.0};
  });
  EXPECT_NEAR(max_horizontal_drift(t), std::hypot(0.06, 0.03), 1e-12);
  EXPECT_NEAR(max_displacement(t), std::sqrt(0.06 * 0.06 + 0.03 * 0.03 + 0.002 * 0.002), 1e-12);
  EXPECT_NEAR(max_speed(t), std::hypot(1e-3, 0.5e-3), 1e-15);
}

// A CG height oscillating as z0 + A sin(2 pi f t) over whole periods has RMS jitter A / sqrt(2) (the mean z0 is
// removed), to 0.1 % with 100 samples per period.
TEST(StabilityMetrics, SinusoidalJitterRms) {
  const double A = 0.4e-3, f = 2.0;
  const Trajectory t = synthetic(1000, 0.005, [&](TrajectorySample& s, double time) {
    s.position = {0.0, 0.0, 0.35 + A * std::sin(2.0 * units::kPi * f * time)};
  });
  EXPECT_NEAR(rms_vertical_jitter(t), A / std::sqrt(2.0), 1e-3 * A);
}

// Lateral deviation is measured perpendicular to the reference line, whatever its heading: a car driving along a
// 30 deg line, offset sideways by 0.25 m at its end, deviates 0.25 m; the final yaw change wraps across +-pi.
TEST(StabilityMetrics, LateralDeviationAndFinalYaw) {
  const double h = units::deg_to_rad(30.0);
  const Vec2 dir(std::cos(h), std::sin(h)), left(-std::sin(h), std::cos(h));
  const Trajectory t = synthetic(101, 0.1, [&](TrajectorySample& s, double time) {
    const Vec2 p = 20.0 * time * dir + 0.025 * time * left + Vec2(3.0, -1.0);
    s.position = {p.x(), p.y(), 0.0};
    s.yaw = units::kPi - 0.01 + 0.002 * time;  // crosses +pi at t = 5 s
  });
  EXPECT_NEAR(max_lateral_deviation(t, {3.0, -1.0}, h), 0.25, 1e-12);
  EXPECT_NEAR(final_yaw(t, units::kPi - 0.01), 0.02, 1e-12);
}

// Steady-state means take only the samples from t_from on: yaw rate ramps to 0.3 rad/s in 2 s then holds.
TEST(StabilityMetrics, SteadyStateWindow) {
  const Trajectory t = synthetic(401, 0.01, [](TrajectorySample& s, double time) {
    s.yaw_rate = 0.3 * std::min(time / 2.0, 1.0);
    s.lateral_accel = 4.0 * std::min(time / 2.0, 1.0);
  });
  const SteadyState ss = steady_state(t, 2.0);
  EXPECT_NEAR(ss.yaw_rate, 0.3, 1e-12);
  EXPECT_NEAR(ss.lateral_accel, 4.0, 1e-12);
  EXPECT_NEAR(relative_error(0.285, 0.3), 0.05, 1e-12);
}

// Energy injected is the largest rise above the running minimum: a coasting energy that only falls gives 0; a
// 7 J bump after falling 100 J gives 7 J, not the distance from the start.
TEST(StabilityMetrics, EnergyInjectedIsTheLargestRise) {
  const Trajectory falling = synthetic(100, 0.1, [](TrajectorySample& s, double time) { s.energy = 3e5 - 50.0 * time; });
  EXPECT_EQ(energy_injected(falling), 0.0);
  const Trajectory bump = synthetic(100, 0.1, [](TrajectorySample& s, double time) {
    s.energy = 3e5 - 100.0 * std::min(time, 1.0) + (time > 5.0 ? 7.0 : 0.0);
  });
  EXPECT_NEAR(energy_injected(bump), 7.0, 1e-9);
}

// The verdict is the lowest rate from which every higher rate passes: a pass at 30 Hz below a failure at 60 Hz
// does not count; no verdict when the top rate fails.
TEST(StabilityMetrics, LowestStableRate) {
  EXPECT_EQ(lowest_stable_rate({{30, true}, {60, false}, {120, true}, {240, true}}), 120.0);
  EXPECT_EQ(lowest_stable_rate({{30, true}, {60, true}}), 30.0);
  EXPECT_FALSE(lowest_stable_rate({{30, true}, {60, false}}).has_value());
}

// The shipped thresholds file loads; a table the loader does not know is reported at its header line as
// file:line: key: unknown key.
TEST(StabilityThresholdsFile, ShippedLoadsAndTyposAreErrors) {
  const StabilityThresholds t = load_stability_thresholds(test::source_path("bench/stability_thresholds.toml"));
  EXPECT_GT(t.rest_drift, 0.0);
  EXPECT_NEAR(t.joint_error, units::deg_to_rad(0.5), 1e-12);
  const std::string bad = testing::TempDir() + "/bad_thresholds.toml";
  std::ifstream in(test::source_path("bench/stability_thresholds.toml"));
  std::ofstream out(bad);
  out << in.rdbuf() << "\n[extra]\ndrfit_m = 1\n";
  out.close();
  int line = 0;
  {
    std::ifstream f(bad);
    std::string l;
    for (int n = 1; std::getline(f, l); ++n)
      if (l.rfind("drfit_m", 0) == 0) line = n;
  }
  try {
    load_stability_thresholds(bad);
    FAIL() << "a misspelt key must be an error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), bad + ":" + std::to_string(line - 1) + ": extra: unknown key");
  }
}

// Quick battery (short durations) on the apex car: stable by every criterion of the shipped thresholds at 60 Hz
// and at 30 Hz, both without substeps (the full battery's verdict is 30 Hz for every solver, see bench/README.md;
// the bar is 60 Hz without substeps); a regression in any scenario fails here, with the failing criteria
// named.
TEST(StabilityBattery, QuickBatteryKeepsTheVerdict) {
  const CarParams car = test::c5();
  const StabilityThresholds th = load_stability_thresholds(test::source_path("bench/stability_thresholds.toml"));
  const BatteryDurations d = BatteryDurations::quick();
  const BatteryResult ref = run_battery(StudyCarKind::kApex, car, reference_config(), d, nullptr, Battery::kManeuversOnly);
  ASSERT_EQ(ref.status, 0u) << ref.exploded_in;
  for (const auto& [hz, sub] : {std::pair{60.0, 1}, std::pair{30.0, 1}}) {
    StabilityConfig c;
    c.rate_hz = hz;
    c.substeps = sub;
    const auto criteria = judge(run_battery(StudyCarKind::kApex, car, c, d, nullptr), ref, th);
    for (const auto& x : criteria) EXPECT_TRUE(x.pass) << hz << " Hz x " << sub << ": " << x.name << " = " << x.value << " > " << x.limit;
  }
}

// The lap scenario on a built-in closed path (the skidpad circle, R = 50 m): the driver completes the lap from a
// standing start in about the circle's length over the lap speed sqrt(6 m/s^2 * 50 m) = 17.3 m/s plus the launch
// (within 20..35 s). It starts on the first chord (heading 0.5 deg for the 1-deg chords) and stays within 2.5 m
// of the circle: pure pursuit with a 14 m lookahead cuts 0.5 m inside a R = 50 m circle, plus the launch.
TEST(StabilityBattery, LapOfAClosedPath) {
  GroundMesh pad = make_ground("skidpad");
  EXPECT_NEAR(lap_speed(pad), std::sqrt(6.0 * 50.0), 0.05);
  const SpawnPose p = path_start(pad);
  EXPECT_NEAR(p.heading, units::deg_to_rad(0.5), 1e-9);
  pad.spawn_position = p.position;
  pad.spawn_heading = p.heading;
  auto car = make_study_car(StudyCarKind::kApex, test::c5(), pad, test::at_rate(120));
  const LapMetrics m = run_battery_lap(*car, pad, test::c5().wheelbase, 60.0);
  ASSERT_TRUE(m.ran);
  EXPECT_GT(m.lap_time, 20.0);
  EXPECT_LT(m.lap_time, 35.0);
  EXPECT_LT(m.max_deviation, 2.5);
}

}  // namespace
}  // namespace apex
