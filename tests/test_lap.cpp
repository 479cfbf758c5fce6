// The shipped default circuit (tracks/apex_park): what it contains, and a driver-model lap that stays on the road
// at 60 Hz and at 1 kHz.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "assets/track_loader.h"
#include "sim/lap.h"
#include "support.h"

namespace apex {
namespace {

using test::source_path;

const LoadedTrack& default_track() {
  static const LoadedTrack t = [] {
    TrackLoadOptions o;
    o.surfaces_file = source_path("params/surfaces.toml");
    return load_track(source_path("tracks/apex_park/apex_park.gltf"), o);
  }();
  return t;
}

TEST(DefaultTrack, HasTheAdvertisedLayoutSurfacesAndAreas) {
  const Track& t = default_track().track;
  const GroundMesh& g = t.ground;
  EXPECT_EQ(t.name, "Apex Park");
  EXPECT_EQ(t.clean.non_finite_triangles + t.clean.degenerate_triangles, 0u);  // the generator writes clean data
  EXPECT_EQ(t.clean.flipped_triangles, 0u);                                    // and winds every face correctly
  EXPECT_TRUE(t.unmatched().empty());
  // Every surface kind the issue asks for is present.
  std::vector<size_t> count(g.surfaces.size(), 0);
  for (uint16_t s : g.triangle_surface) ++count[s];
  for (const char* name : {"asphalt", "curb", "grass", "gravel", "barrier"}) {
    size_t n = 0;
    for (size_t i = 0; i < g.surfaces.size(); ++i) n += g.surfaces[i].name == name ? count[i] : 0;
    EXPECT_GT(n, 0u) << name;
  }
  // 2-4 km closed centreline with at least 10 m of elevation change.
  ASSERT_TRUE(g.path_closed);
  double length = 0.0, zmin = 1e9, zmax = -1e9;
  for (size_t i = 0; i < t.centerline.size(); ++i) {
    length += (t.centerline[(i + 1) % t.centerline.size()] - t.centerline[i]).norm();
    zmin = std::min(zmin, t.centerline[i].z()), zmax = std::max(zmax, t.centerline[i].z());
  }
  EXPECT_GT(length, 2000.0);
  EXPECT_LT(length, 4000.0);
  EXPECT_GE(zmax - zmin, 10.0);
  EXPECT_TRUE(t.spawn_from_sidecar);
  EXPECT_TRUE(t.has_start_finish);
  EXPECT_EQ(t.sectors.size(), 2u);  // S1 and S2 gates; the start/finish gate ends S3
  // The test area: each start point is on road, level for the skidpad and drag strip.
  const GroundIndex index(g);
  for (const char* name : {"skidpad", "dragstrip", "slope5", "slope15"}) {
    const auto a = std::find_if(t.areas.begin(), t.areas.end(), [&](const TestArea& x) { return x.name == name; });
    ASSERT_NE(a, t.areas.end()) << name;
    const auto hit = index.below(a->position.x(), a->position.y(), a->position.z() + 1.0);
    ASSERT_TRUE(hit.has_value()) << name;
    EXPECT_EQ(g.surfaces[hit->surface].kind, SurfaceKind::kRoad) << name;
    EXPECT_NEAR(hit->z, a->position.z(), 0.05) << name;
  }
}

TEST(DefaultTrack, CarDroppedAtSpawnSettlesOnTheRoad) {
  // Every tire on asphalt after 3 s, CG at static height above the road (within 3 cm on the track's crowned,
  // graded surface), at rest.
  const GroundMesh& g = default_track().track.ground;
  const CarParams car = test::c5();
  Simulation sim(car, g, test::at_rate(250));
  for (int i = 0; i < 750; ++i) sim.step(DriverInputs{});
  const SimSnapshot& s = sim.snapshot();
  const auto hit = sim.ground_index().below(s.chassis.position.x(), s.chassis.position.y());
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(s.chassis.position.z() - hit->z, car.chassis.cg_height, 0.03);
  EXPECT_LT(s.speed, 0.01);
  for (const WheelSnapshot& w : s.wheels) {
    EXPECT_TRUE(w.contact);
    EXPECT_EQ(g.surfaces[w.surface].name, "asphalt");
  }
}

// A full lap by the driver model from the spawn: completed, no tire ever on grass, gravel or a barrier, 5th gear
// reached on the main straight.
LapResult lap_at(double hz) {
  Simulation sim(test::c5(), default_track().track.ground, test::at_rate(hz));
  const LapResult r = run_lap(sim);
  std::printf("lap at %.0f Hz: %s %.2f s, %.0f m, top %.1f km/h gear %d, deviation max %.2f rms %.2f m, off-road "
              "steps %ld (%s at %.0f m)\n", hz, r.completed ? "completed" : r.message.c_str(), r.lap_time, r.distance,
              r.max_speed * 3.6, r.max_gear, r.max_deviation, r.rms_deviation, r.off_road_steps,
              r.off_road_surface.c_str(), r.off_road_at);
  return r;
}

void expect_clean_lap(const LapResult& r) {
  EXPECT_TRUE(r.completed) << r.message;
  EXPECT_EQ(r.off_road_steps, 0) << "first on " << r.off_road_surface << " at " << r.off_road_at << " m";
  EXPECT_GE(r.max_gear, 5);
  EXPECT_LT(r.max_deviation, 4.0);  // half the 12 m road less the car's half width and a margin
}

TEST(DefaultTrack, DriverModelLapAt60Hz) { expect_clean_lap(lap_at(60.0)); }
TEST(DefaultTrack, DriverModelLapAt1kHz) { expect_clean_lap(lap_at(1000.0)); }

}  // namespace
}  // namespace apex
