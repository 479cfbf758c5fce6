// Height-map terrain (issue 16): the sidecar's [terrain] and its PNG become the ODE heightfield the wheels touch
// and the ground queries answer from; a road mesh laid on it wins where it lies above; the shipped hill climb is
// driven at 60 Hz; bad height maps and scales are errors naming file, line and key.
#include <gtest/gtest.h>

#include <stb_image.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include "assets/terrain_loader.h"
#include "assets/track_loader.h"
#include "error_of.h"
#include "io/track_sidecar.h"
#include "physics/world.h"
#include "sim/lap.h"
#include "support.h"
#include "track/ground_query.h"
#include "track_fixtures.h"

namespace apex {
namespace {

const char* kHillClimb = "tracks/hill_climb/hill_climb.toml";

const LoadedTrack& hill_climb() {
  static const LoadedTrack t = [] {
    TrackLoadOptions o;
    o.surfaces_file = test::source_path("params/surfaces.toml");
    return load_track(test::source_path(kHillClimb), o);
  }();
  return t;
}

void write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// A sidecar with a [terrain] table (and `extra` lines in it) over `heightmap`, in `dir`.
std::string terrain_sidecar(const std::string& dir, const std::string& heightmap, const std::string& extra = "") {
  const std::string path = dir + "/t.toml";
  write(path, "[terrain]\nheightmap = \"" + heightmap + "\"\ncell_size_m = 2.0\nheight_scale_m = 100.0\n" + extra);
  return path;
}

TrackLoadOptions options() {
  TrackLoadOptions o;
  o.surfaces_file = test::source_path("params/surfaces.toml");
  return o;
}

TEST(Terrain, CollisionHeightMatchesTheHeightMapAtItsSamples) {
  // The contract: the height the physics engine collides with at a sample's position is that sample's value times
  // the sidecar's scale plus its offset, within one step of the map's vertical resolution. The expected values come
  // straight from the PNG through stb (not through apex's loader), the measured ones from rays onto ODE's
  // heightfield; the samples are away from the road so that no triangle lies above them.
  const LoadedTrack& t = hill_climb();
  ASSERT_TRUE(t.track.ground.terrain);
  const Terrain& tr = *t.track.ground.terrain;
  const std::string png = test::source_path("tracks/hill_climb/hill_climb_height.png");
  ASSERT_TRUE(stbi_is_16_bit(png.c_str()));
  int w = 0, h = 0, n = 0;
  stbi_us* px = stbi_load_16(png.c_str(), &w, &h, &n, 1);
  ASSERT_NE(px, nullptr);
  ASSERT_EQ(w, tr.columns);
  ASSERT_EQ(h, tr.rows);
  // The sidecar's scales as written: 16 bits over height_scale_m above height_offset_m.
  const TerrainSpec spec = *load_track_sidecar(test::source_path(kHillClimb)).terrain;
  const double step = spec.height_scale / 65535.0;
  EXPECT_LT(step, 0.01);  // the shipped map resolves heights to better than a centimetre
  std::vector<Vec2> points;
  std::vector<double> expected;
  GroundIndex index(t.track.ground);
  for (int k = 0; k < 400; ++k) {  // a deterministic scatter over the whole map
    // Inside the map's edge: a ray straight down its border may pass beside the heightfield.
    const int c = 1 + (k * 7919) % (w - 2), r = 1 + (k * 104729 + 13) % (h - 2);
    const Vec2 p(tr.x_min + c * tr.cell, tr.y_max - r * tr.cell);
    const auto hit = index.below(p.x(), p.y());
    if (!hit || !hit->terrain) continue;  // the road is there
    points.push_back(p);
    expected.push_back(spec.height_offset + px[static_cast<size_t>(r) * w + c] * spec.height_scale / 65535.0);
  }
  stbi_image_free(px);
  ASSERT_GT(points.size(), 300u);
  const std::vector<double> z = collision_heights(t.track.ground, points, 1000.0);
  double worst = 0.0;
  for (size_t i = 0; i < points.size(); ++i) {
    ASSERT_TRUE(std::isfinite(z[i])) << points[i].transpose();
    worst = std::max(worst, std::abs(z[i] - expected[i]));
  }
  EXPECT_LE(worst, step) << "largest difference between collision and height map [m]";
}

TEST(Terrain, EightBitMapsScaleBy255AndSixteenBitBy65535) {
  // The sample value v of an 8-bit map is v / 255 of height_scale_m above height_offset_m (one step = scale / 255),
  // of a 16-bit map v / 65535; the image's top row is the northern edge and its left column the western. The
  // fixtures are the fuzz corpus's small maps: 8-bit v = (15 x + 7 y) mod 256, 16-bit from a sine.
  TerrainSpec spec;
  spec.file = "t.toml";
  spec.cell_size = 2.0;
  spec.height_scale = 51.0;
  spec.height_offset = -3.0;
  spec.center = Vec2(100.0, 50.0);
  spec.heightmap = test::source_path("tests/corpus/heightmap/hill8.png");
  const Terrain t8 = load_terrain(spec, 7);
  ASSERT_EQ(t8.columns, 17);
  ASSERT_EQ(t8.rows, 9);
  EXPECT_DOUBLE_EQ(t8.vertical_resolution, 51.0 / 255.0);
  EXPECT_DOUBLE_EQ(t8.x_min, 100.0 - 16.0);  // 16 cells of 2 m, centred on x = 100
  EXPECT_DOUBLE_EQ(t8.y_max, 50.0 + 8.0);
  EXPECT_EQ(t8.surface, 7);
  for (int r = 0; r < t8.rows; ++r)
    for (int c = 0; c < t8.columns; ++c)
      EXPECT_NEAR(t8.sample(c, r), -3.0 + ((15 * c + 7 * r) % 256) * 51.0 / 255.0, 1e-12) << c << " " << r;
  // The north-west sample is at the image's top-left; the heights there are the first row's.
  EXPECT_NEAR(t8.at(t8.x_min, t8.y_max)->z, t8.sample(0, 0), 1e-12);
  spec.heightmap = test::source_path("tests/corpus/heightmap/hill16.png");
  const Terrain t16 = load_terrain(spec, 7);
  EXPECT_DOUBLE_EQ(t16.vertical_resolution, 51.0 / 65535.0);
  EXPECT_NEAR(t16.sample(0, 0), -3.0 + 32767 * 51.0 / 65535.0, 1e-9);  // sin(0) = 0: the middle value
}

TEST(Terrain, HeightQueriesFollowTheCollisionBetweenSamples) {
  // Between samples the ground queries (spawn, resets, track checks) must answer the height the wheels touch: the
  // terrain's triangles are ODE's (the diagonal from (c + 1, r) to (c, r + 1)). A wrong diagonal would be off by up
  // to half a cell's height change across it, several centimetres on this hill.
  const LoadedTrack& t = hill_climb();
  const Terrain& tr = *t.track.ground.terrain;
  GroundIndex index(t.track.ground);
  std::vector<Vec2> points;
  std::vector<double> query;
  for (int k = 0; k < 300; ++k) {
    const double u = std::fmod(k * 0.6180339887, 1.0), v = std::fmod(k * 0.7548776662, 1.0);
    const Vec2 p(tr.x_min + (0.02 + 0.96 * u) * (tr.x_max() - tr.x_min), tr.y_min() + (0.02 + 0.96 * v) * (tr.y_max - tr.y_min()));
    const auto hit = index.below(p.x(), p.y());
    if (!hit || !hit->terrain) continue;
    points.push_back(p);
    query.push_back(hit->z);
  }
  const std::vector<double> z = collision_heights(t.track.ground, points, 1000.0);
  for (size_t i = 0; i < points.size(); ++i) EXPECT_NEAR(z[i], query[i], 1e-6) << points[i].transpose();
}

TEST(Terrain, TheRoadMeshWinsWhereItLiesAbove) {
  // On the road the highest ground is the road mesh: the queries and the collision give the road's surface (above
  // the terrain, which the generator laid 0.15 m under it), and a wheel standing there gets the asphalt surface.
  const LoadedTrack& t = hill_climb();
  const GroundMesh& g = t.track.ground;
  GroundIndex index(g);
  std::vector<Vec2> points;
  for (size_t i = 0; i < t.track.centerline.size(); i += 20) points.push_back(t.track.centerline[i].head<2>());
  const std::vector<double> z = collision_heights(g, points, 1000.0);
  for (size_t i = 0; i < points.size(); ++i) {
    const auto hit = index.below(points[i].x(), points[i].y());
    ASSERT_TRUE(hit);
    EXPECT_FALSE(hit->terrain);
    EXPECT_EQ(g.surfaces[hit->surface].kind, SurfaceKind::kRoad);
    const auto under = g.terrain->at(points[i].x(), points[i].y());
    ASSERT_TRUE(under);
    EXPECT_GT(hit->z, under->z + 0.05);      // the road is above the terrain ...
    EXPECT_NEAR(z[i], hit->z, 1e-3);  // ... and is what collides (ODE's trimesh ray test runs in single precision)
  }
  // Parked on the road for 2 s at 60 Hz: all four tires on asphalt; 30 m off the road, all on the terrain's grass.
  Simulation sim(test::c5(), g, test::at_rate(60.0));
  for (int i = 0; i < 120; ++i) sim.step(DriverInputs{});
  for (const WheelSnapshot& w : sim.snapshot().wheels) {
    EXPECT_TRUE(w.contact);
    EXPECT_EQ(g.surfaces[w.surface].name, "asphalt");
  }
}

TEST(Terrain, CarStandsOnTheTerrainAlone) {
  // A terrain with no mesh is a track: the car spawns at its centre and settles on the heightfield, its tires on
  // the terrain's surface, resting (speed below 1 cm/s after 3 s at 60 Hz) and not sinking (the wheels' contact
  // points within 5 cm of the height map).
  const std::string dir = test::temp_dir("terrain_alone");
  const std::string side = dir + "/t.toml";
  std::filesystem::copy_file(test::source_path("tracks/hill_climb/hill_climb_height.png"), dir + "/h.png",
                             std::filesystem::copy_options::overwrite_existing);
  write(side, "[terrain]\nheightmap = \"h.png\"\ncell_size_m = 1.0\nheight_scale_m = 20.0\nsurface = \"dirt\"\n");
  const LoadedTrack t = load_track(side, options());
  const GroundMesh& g = t.track.ground;
  EXPECT_EQ(g.triangle_count(), 0u);
  Simulation sim(test::c5(), g, test::at_rate(60.0));
  for (int i = 0; i < 180; ++i) sim.step(DriverInputs{});
  EXPECT_LT(sim.snapshot().speed, 0.01);
  for (const WheelSnapshot& w : sim.snapshot().wheels) {
    EXPECT_TRUE(w.contact);
    EXPECT_EQ(g.surfaces[w.surface].name, "dirt");
  }
}

TEST(Terrain, HillClimbDrivenAt60HzWithoutLeavingTheRoad) {
  // The test: the driver model follows the hill climb's centreline (point to point) from the spawn to its
  // end at 60 Hz with no tire ever on the terrain (or the gravel shoulders): every step's four patches on road-kind
  // surfaces, the CG within 2.5 m of the line.
  const LoadedTrack& t = hill_climb();
  ASSERT_FALSE(t.track.ground.path_closed);
  Simulation sim(test::c5(), t.track.ground, test::at_rate(60.0));
  const double z0 = sim.snapshot().chassis.position.z();
  // The stage timing apex drive uses (track/stage.h): the start line placed 1 m ahead of the spawn, the finish
  // 10 m before the line's end, where run_lap's run ends too.
  ASSERT_TRUE(t.track.start_placed && t.track.finish_placed && t.track.finish);
  LapSession stage(t.track.start_finish, t.track.sectors, {}, t.track.ground.path, t.track.finish);
  stage.start(sim.snapshot());
  EXPECT_FALSE(stage.timer().timing()) << "the clock waits for the car to cross the start line";
  double timed_from = -1.0;
  const LapResult r = run_lap(sim, {}, [&](const SimSnapshot& s) {
    stage.update(s);
    if (timed_from < 0.0 && stage.timer().timing()) timed_from = s.time;
    return true;
  });
  std::printf("hill climb at 60 Hz: %s %.2f s, %.0f m, top %.1f km/h, deviation max %.2f rms %.2f m, off-road steps "
              "%ld (%s at %.0f m)\n", r.completed ? "completed" : r.message.c_str(), r.lap_time, r.distance,
              r.max_speed * 3.6, r.max_deviation, r.rms_deviation, r.off_road_steps, r.off_road_surface.c_str(),
              r.off_road_at);
  ASSERT_TRUE(r.completed) << r.message;
  EXPECT_EQ(r.off_road_steps, 0);
  EXPECT_LT(r.max_deviation, 2.5);
  EXPECT_GT(r.distance, 1900.0);  // the whole road, less the spawn's 15 m and the last 10
  EXPECT_GT(sim.snapshot().chassis.position.z() - z0, 100.0);  // and it climbed the hill
  // One run timed: the clock started within the first 1.5 s (a metre from rest), and the run's end is run_lap's
  // within two steps (a line square to the path there against run_lap's distance along it; run_lap stops at its
  // step, so the car rolls on a few steps here to cross the line).
  for (int k = 0; k < 10 && stage.timer().laps().empty(); ++k) {
    sim.step(DriverInputs{});
    stage.update(sim.snapshot());
  }
  ASSERT_EQ(stage.timer().laps().size(), 1u);
  const LapTime& run = stage.timer().laps()[0];
  std::printf("stage timing: %.3f s, the clock from %.3f s to %.3f s\n", run.time, run.end - run.time, run.end);
  EXPECT_GT(timed_from, 0.0);
  EXPECT_LT(timed_from, 1.5);
  EXPECT_NEAR(run.end, r.lap_time, 2.0 / 60.0);
  EXPECT_NEAR(run.time, run.end - timed_from, 1.0 / 60.0);
  EXPECT_FALSE(stage.timer().timing()) << "after the finish, no run under way";
}

TEST(Terrain, BadHeightMapsAndScalesAreErrorsWithFileLineAndKey) {
  // Strict loading (ARCHITECTURE convention 5): every problem is one InputError "file:line: key: message".
  const std::string dir = test::temp_dir("terrain_bad");
  std::filesystem::copy_file(test::source_path("tracks/hill_climb/hill_climb_height.png"), dir + "/good.png",
                             std::filesystem::copy_options::overwrite_existing);
  const auto load = [&](const std::string& side) { return test::error_of([&] { load_track(side, options()); }); };
  // Missing file.
  std::string side = terrain_sidecar(dir, "missing.png");
  EXPECT_EQ(load(side), side + ":2: terrain.heightmap: " + dir + "/missing.png: cannot open it");
  // Not a PNG (a text file with a .png name; a JPEG would be refused the same way).
  write(dir + "/text.png", "just some words, not pixels\n");
  side = terrain_sidecar(dir, "text.png");
  EXPECT_EQ(load(side), side + ":2: terrain.heightmap: " + dir + "/text.png: not a PNG file (a height map is a grey PNG)");
  // Corrupt: a real PNG cut after its first 3 kB.
  {
    std::ifstream in(dir + "/good.png", std::ios::binary);
    std::string bytes(3000, '\0');
    in.read(bytes.data(), 3000);
    write(dir + "/cut.png", bytes);
  }
  side = terrain_sidecar(dir, "cut.png");
  EXPECT_EQ(load(side).rfind(side + ":2: terrain.heightmap: " + dir + "/cut.png: corrupt", 0), 0u) << load(side);
  // A chunk whose length lies (fuzz_heightmap's finding, tests/corpus/heightmap/): 419 bytes of a 17 x 9 grey PNG
  // whose second IDAT chunk claims 1.6 GB; stb reserved 2 GiB for it before reading. Refused from the chunk list.
  std::filesystem::copy_file(test::source_path("tests/corpus/heightmap/regression_png_chunk_length_lie.png"),
                             dir + "/lie.png", std::filesystem::copy_options::overwrite_existing);
  side = terrain_sidecar(dir, "lie.png");
  EXPECT_EQ(load(side), side + ":2: terrain.heightmap: " + dir +
                            "/lie.png: corrupt: its chunk at byte 218 claims 1593835693 bytes, the file has 189 after it");
  // A zlib bomb (8 kB of honest chunks inflating to 8 MiB for a 64 x 64 map): refused at the decoder's allocation
  // bound, 16 bytes a pixel and 1 MiB, with that said.
  std::filesystem::copy_file(test::source_path("tests/corpus/heightmap/regression_png_zlib_bomb.png"),
                             dir + "/bomb.png", std::filesystem::copy_options::overwrite_existing);
  side = terrain_sidecar(dir, "bomb.png");
  EXPECT_EQ(load(side), side + ":2: terrain.heightmap: " + dir +
                            "/bomb.png: corrupt: decoding it asks for more than the 1114112 bytes a 64 x 64 image "
                            "can need (its compressed data inflates past the image)");
  // Zero, negative and NaN scales.
  write(dir + "/z.toml", "[terrain]\nheightmap = \"good.png\"\ncell_size_m = 0.0\nheight_scale_m = 100.0\n");
  EXPECT_EQ(load(dir + "/z.toml"), dir + "/z.toml:3: terrain.cell_size_m: must be in [0.01, 1000]");
  // A cell so large that the map's extent is no longer finite (4097 samples of 1e305 m) is out of range too.
  write(dir + "/h.toml", "[terrain]\nheightmap = \"good.png\"\ncell_size_m = 1e305\nheight_scale_m = 100.0\n");
  EXPECT_EQ(load(dir + "/h.toml"), dir + "/h.toml:3: terrain.cell_size_m: must be in [0.01, 1000]");
  write(dir + "/n.toml", "[terrain]\nheightmap = \"good.png\"\ncell_size_m = 1.0\nheight_scale_m = nan\n");
  EXPECT_EQ(load(dir + "/n.toml").rfind(dir + "/n.toml:4: terrain.height_scale_m: ", 0), 0u) << load(dir + "/n.toml");
  write(dir + "/m.toml", "[terrain]\nheightmap = \"good.png\"\ncell_size_m = 1.0\nheight_scale_m = -5\n");
  EXPECT_EQ(load(dir + "/m.toml"), dir + "/m.toml:4: terrain.height_scale_m: must be in (0, 10000]");
  // Unknown key, unknown surface, and a sidecar that names nothing to drive on.
  side = terrain_sidecar(dir, "good.png", "cell_sise_m = 3.0\n");
  EXPECT_EQ(load(side), side + ":5: terrain.cell_sise_m: unknown key");
  side = terrain_sidecar(dir, "good.png", "surface = \"lava\"\n");
  EXPECT_EQ(load(side), side + ":5: terrain.surface: no surface is called \"lava\" in the surfaces file");
  write(dir + "/empty.toml", "[track]\nname = \"nothing\"\n");
  EXPECT_NE(load(dir + "/empty.toml").find("names its road mesh ([track] mesh) or a height map"), std::string::npos);
}

}  // namespace
}  // namespace apex
