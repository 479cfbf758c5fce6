// Physics faults (issue 13): violent but legal situations (full lock at 250 km/h, a 500 m drop, a wall at 200 km/h,
// a car on its roof) never give a NaN, a crash or an ODE abort: the state stays finite and either
// the car comes to rest or the watchdog says what happened; reset_car then puts it back on its wheels. And ODE's own
// error paths are apex's: an ODE assertion throws PhysicsEngineError instead of aborting the process.
#include <ode/ode.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.h"
#include "physics/ode_library.h"
#include "sim/watchdog.h"
#include "support.h"
#include "track/ground.h"

namespace apex {
namespace {

bool finite(const SimSnapshot& s) {
  const auto& c = s.chassis;
  return std::isfinite(c.position.squaredNorm() + c.velocity.squaredNorm() + c.angular_velocity.squaredNorm() +
                       c.orientation.coeffs().squaredNorm() + s.engine_speed);
}

struct Outcome {
  bool all_finite = true;
  uint32_t status = kStepOk;  // the first non-ok status, if any
  double end_speed = 0.0;     // [m/s]
};

// Runs `seconds` with `in`, stopping at the watchdog's first report (as `apex run` does).
Outcome run(Simulation& sim, const DriverInputs& in, double seconds) {
  Outcome o;
  const long n = std::lround(seconds / sim.dt());
  for (long i = 0; i < n; ++i) {
    const uint32_t st = sim.step(in);
    o.all_finite &= finite(sim.snapshot());
    if (st != kStepOk) {
      o.status = st;
      break;
    }
  }
  o.end_speed = sim.snapshot().speed;
  return o;
}

// After any fault the car can be put back where it last stood on its wheels, and it settles there.
void expect_reset_recovers(Simulation& sim) {
  sim.reset_car(sim.last_valid_pose());
  const Outcome o = run(sim, DriverInputs{}, 3.0);
  EXPECT_TRUE(o.all_finite);
  EXPECT_EQ(o.status, kStepOk) << describe_status(o.status, sim.snapshot());
  EXPECT_LT(o.end_speed, 0.5);
  EXPECT_GT((sim.snapshot().chassis.orientation * Vec3::UnitZ()).z(), 0.9);  // upright
}

// Full lock at 250 km/h in 5th on a big flat: the car spins (and may roll); finite all the way, no runaway.
TEST(PhysicsFaults, FullLockAt250Kmh) {
  Simulation sim(test::c5(), make_flat_grid(4000.0, 40), test::at_rate(250));
  sim.set_initial_speed(250.0 / 3.6, 5);
  DriverInputs in;
  in.steer_angle = 1.0;  // beyond the rack's lock: the steering clamps it
  const Outcome o = run(sim, in, 10.0);
  EXPECT_TRUE(o.all_finite);
  EXPECT_EQ(o.status & kStepNonFinite, 0u) << describe_status(o.status, sim.snapshot());
  expect_reset_recovers(sim);
}

// A drop from 500 m (10 s of free fall, ~99 m/s at the ground): finite; the car lands or the watchdog reports
// that it went through the ground, never a NaN.
TEST(PhysicsFaults, DropFrom500m) {
  GroundMesh g = make_flat_grid(400.0, 8);
  g.spawn_position = {0.0, 0.0, 500.0};
  g.spawn_at_height = true;
  Simulation sim(test::c5(), g, test::at_rate(250));
  EXPECT_GT(sim.snapshot().chassis.position.z(), 499.0);
  const Outcome o = run(sim, DriverInputs{}, 14.0);
  EXPECT_TRUE(o.all_finite);
  EXPECT_EQ(o.status & kStepNonFinite, 0u) << describe_status(o.status, sim.snapshot());
  if (o.status == kStepOk) {
    EXPECT_LT(o.end_speed, 2.0);  // landed and stopped
  }
  expect_reset_recovers(sim);
}

// Flat ground with a wall (a barrier quad 3 m high across the road at x = wall_x).
GroundMesh ground_with_wall(double wall_x) {
  GroundMesh g = make_flat_grid(600.0, 12);
  const uint32_t base = static_cast<uint32_t>(g.vertices.size() / 3);
  for (double y : {-50.0, 50.0})
    for (double z : {0.0, 3.0}) g.vertices.insert(g.vertices.end(), {wall_x, y, z});
  // Facing -x (towards the car): counter-clockwise seen from the drivable side.
  g.indices.insert(g.indices.end(), {base, base + 1, base + 3, base, base + 3, base + 2});
  g.surfaces.push_back(Surface{"wall", 0.6, 1.0, SurfaceKind::kBarrier});
  const auto wall = static_cast<uint16_t>(g.surfaces.size() - 1);
  g.triangle_surface.insert(g.triangle_surface.end(), {wall, wall});
  return g;
}

// Into a wall at 200 km/h: finite; the car stops against it (or rebounds) instead of passing through.
TEST(PhysicsFaults, WallAt200Kmh) {
  Simulation sim(test::c5(), ground_with_wall(60.0), test::at_rate(250));
  sim.set_initial_speed(200.0 / 3.6, 4);
  const Outcome o = run(sim, DriverInputs{}, 5.0);
  EXPECT_TRUE(o.all_finite);
  EXPECT_EQ(o.status & kStepNonFinite, 0u) << describe_status(o.status, sim.snapshot());
  EXPECT_LT(sim.snapshot().chassis.position.x(), 60.0);  // did not go through the wall
  expect_reset_recovers(sim);
}

// Dropped on its roof from 3 m, it lands and lies upside down: finite, no ODE abort, the watchdog quiet (a car
// on its roof is not a fault), and reset_car puts it back on its wheels.
TEST(PhysicsFaults, UpsideDown) {
  Simulation sim(test::c5(), make_flat_grid(400.0, 8), test::at_rate(250));
  sim.reset_car(SpawnPose{{0.0, 0.0, 3.0}, 0.0, true, M_PI});
  EXPECT_LT((sim.snapshot().chassis.orientation * Vec3::UnitZ()).z(), -0.99);
  DriverInputs in;
  in.throttle = 1.0;  // the wheels spin in the air
  const Outcome o = run(sim, in, 5.0);
  EXPECT_TRUE(o.all_finite);
  EXPECT_EQ(o.status, kStepOk) << describe_status(o.status, sim.snapshot());
  EXPECT_LT((sim.snapshot().chassis.orientation * Vec3::UnitZ()).z(), -0.9);  // still on its roof
  EXPECT_LT(o.end_speed, 0.5);
  expect_reset_recovers(sim);
}

// ODE's assertion and error paths throw apex's error (the process does not abort); its messages do not stop it.
TEST(PhysicsFaults, OdeErrorsBecomeApexErrors) {
  physics::ensure_ode_initialised();
  try {
    dDebug(7, "a failed check %s", "here");
    FAIL() << "no throw";
  } catch (const PhysicsEngineError& e) {
    EXPECT_EQ(std::string(e.what()), "the physics engine (ODE) failed its internal check 7: a failed check here");
  }
  EXPECT_THROW(dError(3, "an error"), PhysicsEngineError);
  EXPECT_NO_THROW(dMessage(5, "a warning"));
}

}  // namespace
}  // namespace apex
