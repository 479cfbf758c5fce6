// Weight-transfer decomposition (sim/weight_transfer): the parts add up to each tire's load, and in steady
// cornering and braking they match the closed forms (m a h / L; lateral split by roll stiffness with the roll
// centre at the ground, which is what the Hinge-2 slider suspension has).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/maneuver.h"
#include "sim/weight_transfer.h"
#include "support.h"

namespace apex {
namespace {

WeightTransferRecorder::Window run(ManeuverSpec m, std::vector<LoadParts>* all = nullptr) {
  GroundMesh g = make_ground(default_ground_for(m.kind));
  place_for_maneuver(m.kind, g);
  const CarParams car = test::c5();
  Simulation sim(car, g, test::at_rate(250));
  WeightTransferRecorder rec(car);
  const WeightTransfer wt(car);
  const ManeuverResult r = run_maneuver(sim, m, [&](const SimSnapshot& s) {
    rec.record(s);
    if (all) all->push_back(wt.simulated(s));
  });
  EXPECT_TRUE(r.ok) << r.message;
  return rec.peak_window();
}

double sum(const WheelLoadParts& p) { return p.static_load + p.aero + p.longitudinal + p.lateral; }

// Every step of a steady-state circle run to the limit: static + aero + longitudinal + lateral is the tire load
// within 1 %, and springs + ARB + geometric is the lateral part. At the peak (the limit) the lateral transfer of each
// axle, and its springs and ARB shares, are the closed form (roll stiffness of suspension and tires in series, with
// the roll-gravity couple) within 3 %, and each total within 3 %.
TEST(WeightTransfer, CorneringDecompositionAddsUpAndMatchesTheRollStiffnessSplit) {
  ManeuverSpec m;
  m.kind = ManeuverKind::kSteadyStateCircle;
  m.radius = 40.0;
  m.initial_speed = 4.0;
  m.speed_ramp = 0.5;
  std::vector<LoadParts> all;
  const auto w = run(m, &all);
  ASSERT_TRUE(w.ok);
  for (const LoadParts& p : all)
    for (const WheelLoadParts& q : p) {
      ASSERT_NEAR(sum(q), q.total, 0.01 * std::max(q.total, 100.0));
      ASSERT_NEAR(q.springs + q.arb + q.geometric, q.lateral, 1e-6);
    }
  EXPECT_GT(std::fabs(w.ay), 0.6 * test::g0);
  for (int i = 0; i < kNumWheels; ++i) {
    const WheelLoadParts &s = w.simulated[i], &c = w.closed[i];
    EXPECT_NEAR(s.lateral, c.lateral, 0.03 * std::fabs(c.lateral)) << kWheelSuffix[i];
    EXPECT_NEAR(s.springs, c.springs, 0.03 * std::fabs(c.springs)) << kWheelSuffix[i];
    EXPECT_NEAR(s.arb, c.arb, 0.03 * std::fabs(c.arb)) << kWheelSuffix[i];
    EXPECT_NEAR(s.total, c.total, 0.03 * c.total) << kWheelSuffix[i];
  }
}

// Braking from 100 km/h at ~1 g: the front gains what the rear loses (within 1 %: the rest is the body's heave in
// the window, which the ABS's cycling excites), m ax h / L within 6 % (the residual is the chassis-side joint
// anchor's offset by the dynamic travel, docs/design.md), and no lateral part.
TEST(WeightTransfer, BrakingTransferIsMAHOverL) {
  ManeuverSpec m;
  m.kind = ManeuverKind::kBraking;
  m.initial_speed = 100.0 / 3.6;
  const auto w = run(m);
  ASSERT_TRUE(w.ok);
  EXPECT_LT(w.ax, -0.8 * test::g0);
  for (int i = 0; i < kNumWheels; ++i) {
    EXPECT_NEAR(w.simulated[i].longitudinal, w.closed[i].longitudinal, 0.06 * std::fabs(w.closed[i].longitudinal));
    EXPECT_NEAR(w.simulated[i].lateral, 0.0, 20.0);
  }
  EXPECT_NEAR(w.simulated[kFrontLeft].longitudinal, -w.simulated[kRearLeft].longitudinal,
              0.01 * std::fabs(w.simulated[kFrontLeft].longitudinal));
}

}  // namespace
}  // namespace apex
