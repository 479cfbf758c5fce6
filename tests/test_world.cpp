// A world of many cars (sim/world.h): each car is a full apex car in one ODE world; cars that never touch do not
// change each other's trajectories by a single bit; a race repeats bit for bit; car-to-car contact is ordinary
// ODE friction and never a tire patch.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "support.h"

namespace apex {
namespace {

std::shared_ptr<const GroundMesh> flat() { return std::make_shared<const GroundMesh>(make_flat_grid(600.0, 60)); }

SimSettings settings(Solver solver, double hz = 120.0) {
  SimSettings s = test::at_rate(hz);
  s.solver.solver = solver;
  return s;
}

// Car 0 accelerates and turns from the origin; each opponent, parked 40 m apart from the others on a line 100 m
// to the side, does its own thing. Returns car 0's state hash after `steps`, and the closest any opponent came.
struct Trace {
  uint64_t car0 = 0;
  uint64_t world = 0;
  double closest = 1e300;  // [m] between car 0's CG and any other car's
};

Trace drive(int opponents, Solver solver, int steps) {
  World w(flat(), settings(solver));
  const CarParams c5 = test::c5();
  w.add_car(c5, SpawnPose{Vec3(0, 0, 0), 0.0});
  for (int k = 0; k < opponents; ++k) w.add_car(c5, SpawnPose{Vec3(-100.0 + 40.0 * k, -100.0, 0), 0.3 * k});
  std::vector<DriverInputs> in(w.car_count());
  for (size_t k = 0; k < in.size(); ++k) {
    in[k].gear = 1;
    in[k].throttle = 0.4 + 0.1 * static_cast<double>(k % 3);
  }
  Trace r;
  for (int i = 0; i < steps; ++i) {
    for (size_t k = 0; k < in.size(); ++k) in[k].steer_angle = i > 150 ? 0.03 * (k % 2 == 0 ? 1.0 : -1.0) : 0.0;
    EXPECT_EQ(w.step(in), kStepOk);
    for (auto& x : in) x.gear = kGearKeep;
    for (int k = 1; k < w.car_count(); ++k)
      r.closest = std::min(r.closest, (w.car(k).snapshot().chassis.position - w.car(0).snapshot().chassis.position).norm());
  }
  r.car0 = w.car(0).state_hash();
  r.world = w.state_hash();
  return r;
}

// The contract of the default solver (dWorldStep: each island of touching bodies is solved on its own, with no
// random reordering): car 0's trajectory does not depend on cars it never touches.
TEST(World, CarAloneAndAmongCarsThatNeverTouchItIsBitIdentical) {
  ASSERT_EQ(SolverSettings{}.solver, Solver::kWorldStep);
  const Trace alone = drive(0, Solver::kWorldStep, 1200);
  for (int n : {1, 5}) {
    const Trace traffic = drive(n, Solver::kWorldStep, 1200);
    EXPECT_GT(traffic.closest, 20.0) << "the opponents were meant never to come near car 0";
    EXPECT_EQ(alone.car0, traffic.car0) << n << " opponents";
  }
}

// Why QuickStep is not the default: it reorders each island's constraints with ODE's one process-wide random
// generator, so cars that never touch car 0 still change its trajectory (if ODE stops doing that, this fails and
// the solver choice in physics/world.h should be measured again).
TEST(World, QuickStepLetsCarsThatNeverTouchChangeEachOther) {
  const Trace alone = drive(0, Solver::kQuickStep, 600), traffic = drive(3, Solver::kQuickStep, 600);
  EXPECT_GT(traffic.closest, 20.0);
  EXPECT_NE(alone.car0, traffic.car0);
}

// A race repeats bit for bit: same cars, same order, same inputs, same world hash (both solvers; QuickStep only
// because ODE's generator is reseeded when a world is made).
TEST(World, SameRaceTwiceSameHash) {
  for (Solver s : {Solver::kWorldStep, Solver::kQuickStep}) {
    const Trace a = drive(3, s, 600), b = drive(3, s, 600);
    EXPECT_EQ(a.world, b.world);
    EXPECT_NE(a.world, drive(2, s, 600).world);  // and the hash sees the field
  }
}

// A C5 coasting at 100 km/h into a stationary C5 in neutral: the state stays finite, the striking car loses most of
// its speed, the struck car is pushed ahead and then both slow down, and the tires only ever touch the ground
// (every contact patch lies on the flat ground at z = 0: no tire force from the other car's body).
TEST(World, CrashAt100KmhIntoAStationaryCar) {
  World w(flat(), settings(Solver::kWorldStep, 250.0));
  const CarParams c5 = test::c5();
  const CarId a = w.add_car(c5, SpawnPose{Vec3(-30, 0, 0), 0.0});
  const CarId b = w.add_car(c5, SpawnPose{Vec3(0, 0, 0), 0.0});
  const double v0 = 100.0 / 3.6;
  w.car(a).set_initial_speed(v0);
  std::vector<DriverInputs> in(2);
  int contact_steps = 0;
  double b_peak = 0.0, a_after = v0;
  bool off_ground_patch = false;
  for (int i = 0; i < 4 * 250; ++i) {
    const uint32_t status = w.step(in);
    ASSERT_EQ(status & kStepNonFinite, 0u) << "step " << i;
    if (w.car(a).body().car_contacts() > 0) ++contact_steps;
    b_peak = std::max(b_peak, w.car(b).snapshot().speed);
    if (i == 250) a_after = w.car(a).snapshot().speed;  // 1 s in: the impact (at ~0.9 s) is over
    for (CarId c : {a, b})
      for (int k = 0; k < kNumWheels; ++k) {
        const ContactPatch& p = w.car(c).body().patch(k);
        if (p.contacts > 0 && std::fabs(p.point.z()) > 0.01) off_ground_patch = true;
      }
  }
  EXPECT_GT(contact_steps, 0) << "the cars never touched";
  EXPECT_FALSE(off_ground_patch) << "a tire patch lay off the ground (on the other car)";
  // Equal masses, restitution 0.1: momentum conservation leaves the striker about 0.45 v0 and gives the struck car
  // about 0.55 v0; the tires and the friction of the sliding contact take some of it.
  EXPECT_LT(a_after, 0.7 * v0);
  EXPECT_GT(b_peak, 0.3 * v0);
  EXPECT_LT(b_peak, 1.0 * v0);
  // Afterwards both coast down (rolling resistance and drag; neither car accelerates on its own).
  EXPECT_LT(w.car(b).snapshot().speed, b_peak);
  EXPECT_LT(w.car(a).snapshot().speed, a_after + 0.5);
  for (CarId c : {a, b})
    for (double x : w.car(c).body().state_vector()) ASSERT_TRUE(std::isfinite(x));
}

// World::step takes one input per car and says so otherwise.
TEST(World, StepWantsOneInputPerCar) {
  World w(flat(), settings(Solver::kWorldStep));
  w.add_car(test::c5());
  w.add_car(test::c5(), SpawnPose{Vec3(20, 0, 0), 0.0});
  std::vector<DriverInputs> one(1);
  EXPECT_THROW(w.step(one), std::invalid_argument);
}

}  // namespace
}  // namespace apex
