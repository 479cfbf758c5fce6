// Tracks from the wild (issue 14): a TORCS-style AC3D track with SGI textures, written by the test
// (ac3d_track_fixture.h), loads with every texture found, its surfaces from the texture names, and a spawn on
// the longest straight of the road.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "ac3d_track_fixture.h"
#include "assets/image_file.h"
#include "assets/texture_lookup.h"
#include "assets/track_loader.h"
#include "core/error.h"
#include "io/track_sidecar.h"
#include "support.h"
#include "sim/lap.h"
#include "track/centerline.h"
#include "track/ground_query.h"
#include "track_fixtures.h"

namespace apex {
namespace {

using test::Ac3dTrack;

const test::Ac3dTrack& fixture() {
  static const Ac3dTrack t = test::write_ac3d_track(test::temp_dir("ac3d_library"));
  return t;
}

const LoadedTrack& loaded() {
  static const LoadedTrack t = [] {
    TrackLoadOptions o;
    o.surfaces_file = test::source_path("params/surfaces.toml");
    o.render_data = true;
    return load_track(fixture().mesh, o);
  }();
  return t;
}

// The material of the first part whose node name starts with `node`.
const MeshMaterial& material_of(const MeshData& m, const std::string& node) {
  for (const MeshPart& p : m.parts)
    if (p.node_name.rfind(node, 0) == 0) return m.materials.at(p.material);
  throw std::runtime_error("no part " + node);
}

int surface_index(const GroundMesh& g, const std::string& name) {
  for (size_t i = 0; i < g.surfaces.size(); ++i)
    if (g.surfaces[i].name == name) return static_cast<int>(i);
  return -1;
}

TEST(TrackLibrary, SgiTexturesReadAsRgbaWithTheirAlpha) {
  fixture();
  // The asphalt texture: SGI, 3 channels -> opaque RGBA whose mean is what the fixture wrote (exact: 8-bit).
  const Image a = read_image(fixture().dir + "/tr-asphalt-bw3_n.rgb");
  EXPECT_EQ(a.format, "sgi");
  ASSERT_EQ(a.width, 32);
  double r = 0;
  int opaque = 0;
  for (size_t i = 0; i < a.rgba.size(); i += 4) r += a.rgba[i], opaque += a.rgba[i + 3] == 255;
  EXPECT_EQ(opaque, 32 * 32);
  EXPECT_NEAR(r / (32 * 32), fixture().asphalt_mean.x(), 1e-9);
  EXPECT_FALSE(a.cutout);
  // The tree card: 4 channels with transparent texels -> drawn cut out.
  const Image tree = read_image(fixture().dir + "/textures/tree-2.rgb");
  EXPECT_TRUE(tree.has_alpha);
  EXPECT_TRUE(tree.cutout);
  // One channel (grey) -> r = g = b.
  const Image bw = read_image(fixture().dir + "/concrete-bridge.rgb");
  EXPECT_EQ(bw.rgba[0], bw.rgba[1]);
  EXPECT_EQ(bw.rgba[1], bw.rgba[2]);
  // Not an image: an InputError naming the file, never a crash.
  test::write_file(fixture().dir + "/garbage.rgb", "not an image at all");
  try {
    read_image(fixture().dir + "/garbage.rgb");
    FAIL() << "garbage read as an image";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("garbage.rgb: cannot read image"), std::string::npos) << e.what();
  }
  // A PNG texture whose chunk lengths lie (fuzz_heightmap's 419-byte file claiming 1.6 GB, for which stb reserved
  // 2 GiB): refused from its chunk list before stb decodes it.
  try {
    read_image(test::source_path("tests/corpus/heightmap/regression_png_chunk_length_lie.png"));
    FAIL() << "a PNG with a lying chunk length read as an image";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read image: corrupt: its chunk at byte 218 claims 1593835693 bytes, "
                                         "the file has 189 after it"), std::string::npos) << e.what();
  }
  // A zlib bomb: a 64 x 64 grey PNG of 8 kB whose honest chunks inflate to 8 MiB. No allocation while decoding
  // may exceed 16 bytes a declared pixel and 1 MiB (stb_decode.h), so it is refused at ~1 MiB with that said,
  // instead of stb growing its buffer as far as the stream goes.
  try {
    read_image(test::source_path("tests/corpus/heightmap/regression_png_zlib_bomb.png"));
    FAIL() << "a zlib bomb read as an image";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read image: corrupt: decoding it asks for more than the 1114112 "
                                         "bytes a 64 x 64 image can need"), std::string::npos) << e.what();
  }
  // The largest allocation a real PNG asks for stays inside that bound: an Adam7-interlaced 1024 x 1024 RGBA of 16
  // bits a channel inflates to more than the plain image (a filter byte a row a pass), so stb's inflate doubles its
  // buffer to 16 MiB + 2 kB once (tests/data/interlaced_rgba16.py made it). It reads, texel for texel.
  const Image il = read_image(test::source_path("tests/data/interlaced_rgba16.png"));
  ASSERT_EQ(il.width, 1024);
  ASSERT_EQ(il.height, 1024);
  for (int y : {0, 127, 128, 700, 1023})
    for (int x : {0, 255, 256, 900, 1023}) {
      const uint8_t* t = &il.rgba[(static_cast<size_t>(1023 - y) * 1024 + x) * 4];  // rows bottom to top
      EXPECT_EQ(t[0], (x / 128) * 0x20) << x << "," << y;
      EXPECT_EQ(t[1], (y / 128) * 0x20) << x << "," << y;
      EXPECT_EQ(t[2], 0x80);
      EXPECT_EQ(t[3], 0xFF);
    }
}

TEST(TrackLibrary, EveryTextureIsFoundByNameCaseStemOrTexturePath) {
  const MeshData& m = loaded().mesh;
  const std::string d = fixture().dir;
  // Next to the mesh, as named.
  EXPECT_EQ(material_of(m, "TKMN").base_color_texture, d + "/tr-asphalt-bw3_n.rgb");
  // Named "TR-Curb-L.rgb", shipped as tr-curb-l.rgb: ignoring case.
  EXPECT_EQ(material_of(m, "TKRS").base_color_texture, d + "/tr-curb-l.rgb");
  // Named .rgb, shipped .png: by its stem.
  EXPECT_EQ(material_of(m, "TERR").base_color_texture, d + "/tr-grass-bw2.png");
  // In the sidecar's texture_paths.
  EXPECT_EQ(material_of(m, "B0RT").base_color_texture, d + "/textures/tr-barrier-bw.rgb");
  EXPECT_EQ(material_of(m, "trees").base_color_texture, d + "/textures/tree-2.rgb");
  // The multi-layer road material draws its first (base) layer; the layer names survive as the texture name.
  EXPECT_EQ(material_of(m, "TKMN").texture_name, "tr-asphalt-bw3_n.rgb");
  // Exactly one texture is missing, listed once with its reason; its white material draws in the stand-in colour
  // of its surface (the default, asphalt: sRGB 0.22 -> linear 0.040), never white.
  ASSERT_EQ(m.missing_textures.size(), 1u);
  EXPECT_EQ(m.missing_textures[0], "sponsor-board.rgb (not found)");
  const MeshMaterial& board = material_of(m, "hoarding");
  EXPECT_TRUE(board.base_color_texture.empty());
  EXPECT_NEAR(board.base_color[0], 0.040, 0.002);
}

TEST(TrackLibrary, LookupRulesInOrder) {
  const std::string d = test::temp_dir("texture_lookup");
  std::filesystem::create_directories(d + "/a");
  std::filesystem::create_directories(d + "/b");
  test::write_file(d + "/a/Grass.PNG", "x");
  test::write_file(d + "/b/grass.rgb", "x");
  test::write_file(d + "/b/road.jpg", "x");
  const TextureFinder f({d + "/a", d + "/b"});
  EXPECT_EQ(f.find("grass.png"), d + "/a/Grass.PNG");    // case ignored, first folder first
  EXPECT_EQ(f.find("grass.rgb"), d + "/b/grass.rgb");    // an exact name wins over another extension
  EXPECT_EQ(f.find("C:\\tracks\\road.rgb"), d + "/b/road.jpg");  // a Windows path: its file name, then its stem
  EXPECT_EQ(f.find("missing.rgb"), "");
}

TEST(TrackLibrary, SurfacesComeFromTheTextureNames) {
  const Track& t = loaded().track;
  const GroundMesh& g = t.ground;
  std::map<std::string, size_t> n;
  for (uint16_t s : g.triangle_surface) ++n[g.surfaces[s].name];
  const int stations = static_cast<int>(std::round(Ac3dTrack::kLength / 2.0));
  // Every road quad (2 triangles per 2 m station) is asphalt; the curbs (both edges of both turns) are curbs;
  // the terrain's 10 m grid is grass; walls, trees and bridge piers collide on both sides (doubled).
  EXPECT_EQ(n["asphalt"], 2u * stations + 4u);  // + the hoarding nothing matches (the default), two-sided
  EXPECT_GT(n["curb"], 0u);
  EXPECT_EQ(n["grass"], 2u * 60 * 36);
  EXPECT_EQ(n["concrete"], 2u + 2u * 2 * 2);     // the deck, and its two piers made two-sided
  EXPECT_EQ(n["barrier"], 2u * (2 * stations + 2 * 8));
  // Where each came from: the material ("ac3dmat1") says nothing, so the texture decides.
  for (const SurfaceNameUse& u : t.surface_names) {
    if (u.name == "tr-asphalt-bw3_n" || u.name == "tr-grass-bw2" || u.name == "tr-barrier-bw") {
      EXPECT_EQ(u.source, "texture") << u.name;
    }
  }
  const auto un = t.unmatched();
  ASSERT_EQ(un.size(), 1u);
  EXPECT_EQ(un[0].name, "sponsor-board");  // listed by its texture's name
  EXPECT_EQ(un[0].triangles, 2u);
}

TEST(TrackLibrary, SpawnIsOnTheLongestStraightOfTheRoadFacingAlongIt) {
  const GroundMesh& g = loaded().track.ground;
  const Vec3& p = g.spawn_position;
  // On a straight (|y| = R within a metre: centred across the 12 m road), not on the bridge deck (z = 6 m) nor the
  // 48 m of the bridge's span, and far enough along for the car to be on the straight, not in a turn.
  EXPECT_NEAR(std::abs(p.y()), Ac3dTrack::kRadius, 1.0);
  EXPECT_NEAR(p.z(), 0.0, 0.01);
  EXPECT_LT(std::abs(p.x()), Ac3dTrack::kStraight / 2 - 10.0);
  // Facing along the straight within 1 degree.
  EXPECT_LT(std::abs(std::sin(g.spawn_heading)), std::sin(1.0 * 3.14159265 / 180));
  // All four wheels on the road: the car settles with every patch on asphalt (telemetry's on_road_*).
  const CarParams car = test::c5();
  Simulation sim(car, g, test::at_rate(250));
  for (int i = 0; i < 500; ++i) sim.step(DriverInputs{});
  const SimSnapshot& s = sim.snapshot();
  for (int i = 0; i < kNumWheels; ++i) {
    EXPECT_TRUE(s.wheels[i].on_road) << "wheel " << i;
    EXPECT_EQ(s.wheels[i].surface, surface_index(g, "asphalt")) << "wheel " << i;
  }
  EXPECT_EQ(s.status, kStepOk);
}

// The fixture's centreline is a capsule around y = 0: the distance of a point from it is exact.
double off_fixture_line(const Vec3& p) {
  const double cx = std::clamp(p.x(), -Ac3dTrack::kStraight / 2, Ac3dTrack::kStraight / 2);
  return std::abs(std::hypot(p.x() - cx, p.y()) - Ac3dTrack::kRadius);
}

TEST(TrackLibrary, CenterlineIsFoundWithinHalfAMetreAsAClosedLoopWithWidthAndCurvature) {
  const Track& t = loaded().track;
  ASSERT_TRUE(t.centerline_extracted);  // the fixture's sidecar has no centreline
  EXPECT_TRUE(t.ground.path_closed);
  double worst = 0.0;
  for (const Vec3& p : t.centerline) worst = std::max(worst, off_fixture_line(p));
  EXPECT_LT(worst, 0.5) << "metres from the generated centreline";
  // The lap length within 1 % of the generated 857 m; under the bridge, not over it (z = 0 everywhere).
  double len = 0.0, zmax = 0.0;
  for (size_t i = 0; i < t.centerline.size(); ++i) {
    len += (t.centerline[(i + 1) % t.centerline.size()] - t.centerline[i]).norm();
    zmax = std::max(zmax, std::abs(t.centerline[i].z()));
  }
  EXPECT_NEAR(len, Ac3dTrack::kLength, 0.01 * Ac3dTrack::kLength);
  EXPECT_LT(zmax, 0.05);
  // Width: the 12 m asphalt on the straights, 15 m with the two 1.5 m curbs in the turns (edges found to 0.1 m).
  ASSERT_EQ(t.centerline_widths.size(), t.centerline.size());
  for (size_t i = 0; i < t.centerline.size(); ++i) {
    const Vec3& p = t.centerline[i];
    const bool straight = std::abs(p.x()) < Ac3dTrack::kStraight / 2 - 5.0;
    const bool turn = std::abs(p.x()) > Ac3dTrack::kStraight / 2 + 5.0;
    if (straight) {
      EXPECT_NEAR(t.centerline_widths[i], Ac3dTrack::kWidth, 0.3) << i;
    } else if (turn) {
      EXPECT_NEAR(t.centerline_widths[i], Ac3dTrack::kWidth + 2 * Ac3dTrack::kCurb, 0.3) << i;
    }
  }
  // Curvature 1/R in the turns (the line is driven counter-clockwise: positive) and 0 on the straights.
  const auto c = extract_centerline(GroundIndex(t.ground), t.ground.spawn_position, t.ground.spawn_heading);
  ASSERT_TRUE(c.has_value());
  for (size_t i = 0; i < c->points.size(); ++i) {
    const double x = std::abs(c->points[i].x());
    if (x < Ac3dTrack::kStraight / 2 - 12.0) {
      EXPECT_NEAR(c->curvature[i], 0.0, 0.002) << i;
    } else if (x > Ac3dTrack::kStraight / 2 + 12.0) {
      EXPECT_NEAR(c->curvature[i], 1.0 / Ac3dTrack::kRadius, 0.002) << i;  // 1/60 m
    }
    EXPECT_NEAR(c->banking[i], 0.0, 1e-3);  // a flat road
  }
  // A start/finish gate across the line's start (the spawn), the road's width wide.
  ASSERT_TRUE(t.has_start_finish);
  EXPECT_TRUE(t.start_finish_extracted);
  EXPECT_NEAR((t.start_finish.left - t.start_finish.right).norm(), t.centerline_widths[0], 1e-9);
}

// The driver model laps the fixture on its extracted centreline at 60 Hz: completed, no tire off the road (run-off
// or barrier) for more than 0.5 s in all (the bound), within 3 m of the line.
TEST(TrackLibrary, DriverModelLapsTheExtractedCenterlineAt60Hz) {
  Simulation sim(test::c5(), loaded().track.ground, test::at_rate(60));
  const LapResult r = run_lap(sim);
  EXPECT_TRUE(r.completed) << r.message;
  EXPECT_LT(r.off_road_steps / 60.0, 0.5) << "first on " << r.off_road_surface << " at " << r.off_road_at << " m";
  EXPECT_LT(r.max_deviation, 3.0);
  EXPECT_NEAR(r.distance, Ac3dTrack::kLength, 0.02 * Ac3dTrack::kLength);
}

// `apex run --track FILE --driver lap` on the fixture, which has no sidecar gate: laps timed at the gate across
// the extracted centreline's start, where the car stands (a standing start: lap 1 from rest, then a flying lap),
// with the speed profile from the C5's own grip, at 60 Hz. The flying lap takes the profile's planned time
// (the integral of ds / v along the line) within 5 %: the driver model follows the plan, less its speed
// controller's lag and its lifts at rear slip; lap 1 is longer by the launch. No tire leaves the road for more
// than 0.5 s.
TEST(TrackLibrary, TimedLapsAtTheExtractedGateFollowTheCarsSpeedProfile) {
  const Track& t = loaded().track;
  const CarParams car = test::c5();
  Simulation sim(car, t.ground, test::at_rate(60));
  LapSession timer(t.start_finish, t.sectors);
  LapSettings set;
  set.limits = car_accel_limits(car);
  const TimedLaps r = run_timed_laps(sim, timer, 2, set);
  ASSERT_TRUE(r.completed) << r.message;
  const double planned = SpeedProfile(t.ground.path, true, set.limits).planned_time();
  std::printf("fixture laps %.3f s (standing), %.3f s (flying); planned %.3f s\n", r.laps[0].time, r.laps[1].time,
              planned);
  EXPECT_NEAR(r.laps[1].time, planned, 0.05 * planned);
  EXPECT_GT(r.laps[0].time, r.laps[1].time + 1.0);  // 0 to the straight's speed costs more than a second
  EXPECT_LT(r.off_road_steps / 60.0, 0.5);
}

// `apex track centreline FILE --write`: the extracted line goes into the sidecar (kept whole: its texture paths
// still apply) with a start/finish gate across its first point; loaded again, the track takes the sidecar's line
// (to the file's millimetres) with its per-point widths and the gate. Writing a second time is refused, naming
// the key, and leaves the file as it was.
TEST(TrackLibrary, ExtractedCenterlineWrittenToTheSidecarIsReadBack) {
  const std::filesystem::path dir = test::temp_dir("ac3d_centerline_write");
  const Ac3dTrack fx = test::write_ac3d_track(dir.string());
  TrackLoadOptions o;
  o.surfaces_file = test::source_path("params/surfaces.toml");
  o.render_data = true;
  const LoadedTrack first = load_track(fx.mesh, o);
  const Track& before = first.track;
  ASSERT_TRUE(before.centerline_extracted);
  const auto c = extract_centerline(GroundIndex(before.ground), before.ground.spawn_position,
                                    before.ground.spawn_heading);
  ASSERT_TRUE(c.has_value());
  const std::string side = sidecar_path(fx.mesh);
  EXPECT_TRUE(write_centerline_to_sidecar(side, *c, "test"));  // the fixture's sidecar has no gate
  const LoadedTrack after = load_track(fx.mesh, o);
  const Track& t = after.track;
  EXPECT_FALSE(t.centerline_extracted);
  EXPECT_FALSE(t.start_finish_extracted);
  EXPECT_TRUE(t.has_start_finish);
  EXPECT_TRUE(t.ground.path_closed);
  ASSERT_EQ(t.centerline.size(), c->points.size());
  ASSERT_EQ(t.centerline_widths.size(), c->points.size());
  for (size_t i = 0; i < c->points.size(); ++i) {
    EXPECT_NEAR((t.centerline[i] - c->points[i]).norm(), 0.0, 1e-3);
    EXPECT_NEAR(t.centerline_widths[i], c->width[i], 1e-3);
  }
  EXPECT_EQ(after.mesh.missing_textures, first.mesh.missing_textures);  // the sidecar's texture_paths still read
  const auto read_text = [](const std::string& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  const std::string text = read_text(side);
  try {
    write_centerline_to_sidecar(side, *c, "test");
    ADD_FAILURE() << "a second write was not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(e.error().key, "centerline");
  }
  EXPECT_EQ(read_text(side), text);
}

}  // namespace
}  // namespace apex
