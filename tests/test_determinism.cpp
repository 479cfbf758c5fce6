// Determinism is a tested property (ARCHITECTURE 12): the same inputs give a bit-identical state hash.
#include <gtest/gtest.h>

#include "support.h"

namespace apex {
namespace {

uint64_t run_hash(double steer, int steps) {
  Simulation sim(test::c5(), make_ground("skidpad"), test::at_rate(120));
  DriverInputs in;
  in.gear = 1;
  in.throttle = 0.7;
  for (int i = 0; i < steps; ++i) {
    in.steer_angle = steer * (i > 200 ? 1.0 : 0.0);
    EXPECT_EQ(sim.step(in), kStepOk);
    in.gear = kGearKeep;
  }
  return sim.state_hash();
}

TEST(Determinism, SameInputsSameHash) {
  const uint64_t a = run_hash(0.05, 1500), b = run_hash(0.05, 1500);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, run_hash(0.0501, 1500));  // and the hash does see a different trajectory
}

}  // namespace
}  // namespace apex
