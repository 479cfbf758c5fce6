// Surfaces under the tires and leaving the mesh: grip scales with the surface's friction, and a car that falls off
// the ground is reported and can be put back where it last stood.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "io/surfaces_loader.h"
#include "support.h"

namespace apex {
namespace {

using test::source_path;

// A 1.2 km x 40 m flat strip whose every triangle is the named surface of params/surfaces.toml.
GroundMesh strip_of(const std::string& surface) {
  const SurfaceTable table = load_surfaces(source_path("params/surfaces.toml"));
  GroundMesh g = make_flat_rect(-200.0, 1000.0, 20.0, 48, 2);
  g.surfaces = table.surfaces();
  const int s = table.find(surface);
  EXPECT_GE(s, 0) << surface;
  g.triangle_surface.assign(g.triangle_count(), static_cast<uint16_t>(s));
  return g;
}

// Distance [m] to stop from v0 with the brake pedal fully down (wheels locked, the C5's ABS off: the tire slides at
// its sliding friction, which the surface's friction scale multiplies).
double locked_stop_distance(const GroundMesh& g, double v0) {
  CarParams car = test::c5();
  car.abs.enabled = false;
  Simulation sim(car, g, test::at_rate(250));
  DriverInputs settle;
  for (int i = 0; i < 250; ++i) sim.step(settle);
  sim.set_initial_speed(v0);
  const double x0 = sim.snapshot().chassis.position.x();
  DriverInputs in;
  in.brake = 1.0;
  for (int i = 0; i < 250 * 30 && sim.snapshot().speed > 0.05; ++i) sim.step(in);
  EXPECT_LT(sim.snapshot().speed, 0.05);
  return sim.snapshot().chassis.position.x() - x0;
}

TEST(Surfaces, BrakingOnGrassIsLongerByTheFrictionRatio) {
  // Locked-wheel stopping distance is v^2 / (2 mu g) when the tire friction dominates: the grass/asphalt ratio of
  // distances is the inverse ratio of friction scales (1.0 / 0.5 = 2), within 15 % (aerodynamic drag, the same on
  // both, shortens the grass stop a little more).
  const double asphalt = locked_stop_distance(strip_of("asphalt"), 100.0 / 3.6);
  const double grass = locked_stop_distance(strip_of("grass"), 100.0 / 3.6);
  const SurfaceTable t = load_surfaces(source_path("params/surfaces.toml"));
  const double expected = t.rules[t.find("asphalt")].surface.friction / t.rules[t.find("grass")].surface.friction;
  EXPECT_GT(grass, asphalt + 10.0);  // measurably longer
  std::printf("locked stop from 100 km/h: asphalt %.1f m, grass %.1f m\n", asphalt, grass);
  EXPECT_NEAR(grass / asphalt, expected, 0.15 * expected) << "asphalt " << asphalt << " m, grass " << grass << " m";
}

TEST(Surfaces, LeavingTheMeshIsReportedAndResetPutsTheCarBack) {
  // A 60 m pad: the car rolls off its end at 15 m/s, falls, and the watchdog reports it 5 m below the lowest
  // point. The last pose with all four tires down is on the pad; a reset there settles on the wheels.
  GroundMesh g = make_flat_rect(-20.0, 40.0, 10.0, 6, 2);
  Simulation sim(test::c5(), g, test::at_rate(250));
  sim.set_initial_speed(15.0);
  uint32_t status = kStepOk;
  for (int i = 0; i < 250 * 10 && status == kStepOk; ++i) status = sim.step(DriverInputs{});
  EXPECT_TRUE(status & kStepFellOff);
  const SpawnPose last = sim.last_valid_pose();
  EXPECT_GT(last.position.x(), 30.0);  // it was still rolling on the pad near its end
  EXPECT_LE(last.position.x(), 40.0);
  EXPECT_NEAR(last.position.z(), 0.0, 0.05);
  SpawnPose back = last;
  back.position.x() -= 20.0;  // an interactive reset puts the car a little back from the edge, as a game would
  sim.reset_car(back);
  for (int i = 0; i < 500; ++i) status = sim.step(DriverInputs{});
  EXPECT_EQ(status, kStepOk);
  EXPECT_LT(sim.snapshot().speed, 0.01);
  EXPECT_NEAR(sim.snapshot().chassis.position.z(), test::c5().chassis.cg_height, 0.02);
  for (const WheelSnapshot& w : sim.snapshot().wheels) EXPECT_TRUE(w.contact);
}

}  // namespace
}  // namespace apex
