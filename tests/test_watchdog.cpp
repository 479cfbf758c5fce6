// The watchdog turns a broken state into a status flag with a message instead of a silent garbage trajectory.
#include <gtest/gtest.h>

#include <limits>

#include "sim/watchdog.h"
#include "support.h"

namespace apex {
namespace {

// Driving off the edge of the 1 km flat pad: the car falls, and the step that takes it 5 m below the lowest
// point of the ground reports kStepFellOff (and nothing before it leaves the pad).
TEST(Watchdog, CarDrivingOffTheGroundIsReported) {
  Simulation sim(test::c5(), make_ground("flat"), test::at_rate(250));
  sim.set_initial_speed(40.0, 5);
  DriverInputs in;
  in.automatic = false;
  in.throttle = 0.5;
  uint32_t status = kStepOk;
  while (status == kStepOk && sim.snapshot().time < 30.0) status = sim.step(in);
  EXPECT_EQ(status, static_cast<uint32_t>(kStepFellOff));
  EXPECT_GT(sim.snapshot().chassis.position.x(), 500.0);  // the pad's edge
  EXPECT_NE(describe_status(status, sim.snapshot()).find("fell below the ground"), std::string::npos);
}

// The messages name each condition and the time.
TEST(Watchdog, DescribesEachCondition) {
  SimSnapshot s;
  s.time = 3.25;
  EXPECT_NE(describe_status(kStepNonFinite, s).find("non-finite state"), std::string::npos);
  EXPECT_NE(describe_status(kStepRunaway, s).find("runaway"), std::string::npos);
  EXPECT_NE(describe_status(kStepNonFinite | kStepRunaway, s).find("t = 3.250 s"), std::string::npos);
}

}  // namespace
}  // namespace apex
