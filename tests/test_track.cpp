// Mesh tracks: import of each format into the world frame, collision clean-up, surfaces from names, spawn, clear
// errors for bad files, and a car dropped at the spawn settling on the road.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "assets/mesh_import.h"
#include "assets/track_loader.h"
#include "support.h"
#include "track/ground_query.h"
#include "track/track_build.h"
#include "track_fixtures.h"

namespace apex {
namespace {

using test::source_path;

TrackLoadOptions options() {
  TrackLoadOptions o;
  o.surfaces_file = source_path("params/surfaces.toml");
  return o;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

int surface_index(const GroundMesh& g, const std::string& name) {
  for (size_t i = 0; i < g.surfaces.size(); ++i)
    if (g.surfaces[i].name == name) return static_cast<int>(i);
  return -1;
}

// The car settles on the road at the spawn: after 3 s at rest every tire touches, the CG is at its static height
// above the ground (the car is built at static ride height, so within 2 cm), and nothing moves.
void expect_settles_on_road(const GroundMesh& ground) {
  const CarParams car = test::c5();
  Simulation sim(car, ground, test::at_rate(250));
  for (int i = 0; i < 750; ++i) sim.step(DriverInputs{});
  const SimSnapshot& s = sim.snapshot();
  const auto hit = sim.ground_index().below(s.chassis.position.x(), s.chassis.position.y());
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(ground.surfaces[hit->surface].kind, SurfaceKind::kRoad);
  EXPECT_NEAR(s.chassis.position.z() - hit->z, car.chassis.cg_height, 0.02);
  EXPECT_LT(s.speed, 0.01);
  for (int i = 0; i < kNumWheels; ++i) EXPECT_TRUE(s.wheels[i].contact) << "wheel " << i;
  EXPECT_EQ(s.status, kStepOk);
}

TEST(TrackBuild, RemovesNonFiniteAndDegenerateWeldsAndOrients) {
  RawTriangles r;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.positions = {0, 0, 0, 10, 0, 0, 10, 10, 0,   // 0-2: good, counter-clockwise from above
                 0, 0, 0, 10, 10, 0, 0, 10, 0,   // 3-5: good, shares two positions with 0-2 (welded)
                 0, 0, 0, 0, 10, 0, 10, 10, 0,   // 6-8: the same face wound clockwise (faces down: flipped)
                 0, 0, 0, 5, 0, 0, 10, 0, 0,     // 9-11: collinear (degenerate)
                 nan, 0, 0, 1, 1, 1, 2, 2, 2,    // 12-14: NaN vertex
                 0, 0, 0, 10, 0, 0, 10, 0, 3};   // 15-17: vertical wall (two-sided)
  for (uint32_t i = 0; i < 18; ++i) r.indices.push_back(i);
  GroundCleanReport rep;
  const GroundMesh g = build_ground(r, "test", &rep);
  EXPECT_EQ(rep.input_triangles, 6u);
  EXPECT_EQ(rep.non_finite_triangles, 1u);
  EXPECT_EQ(rep.degenerate_triangles, 1u);
  EXPECT_EQ(rep.flipped_triangles, 1u);
  EXPECT_EQ(rep.two_sided_triangles, 1u);
  EXPECT_EQ(rep.output_triangles, 5u);  // 3 ground + wall + its reversed copy
  // Distinct finite positions used: (0,0,0) (10,0,0) (10,10,0) (0,10,0) (10,0,3) = 5; the collinear triangle's
  // (5,0,0) and the NaN triangle's vertices are dropped with their triangles.
  EXPECT_EQ(rep.output_vertices, 5u);
  for (size_t t = 0; t < 3; ++t) {  // every ground triangle now faces up
    const auto v = [&](int k) {
      const uint32_t i = g.indices[3 * t + k];
      return Vec3(g.vertices[3 * i], g.vertices[3 * i + 1], g.vertices[3 * i + 2]);
    };
    EXPECT_GT((v(1) - v(0)).cross(v(2) - v(0)).z(), 0.0) << "triangle " << t;
  }
}

TEST(TrackBuild, NothingLeftIsAClearError) {
  RawTriangles r;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.positions = {nan, 0, 0, 1, 0, 0, 0, 1, 0};
  r.indices = {0, 1, 2};
  EXPECT_EQ(error_of([&] { build_ground(r, "bad.obj"); }),
            "bad.obj: every triangle has a NaN or infinite vertex (nothing to drive on)");
}

TEST(GroundQuery, HeightAndNormalOnASlope) {
  // z = 0.15 x: the query returns the plane's height and unit normal (-0.15, 0, 1)/|.|.
  const GroundMesh g = make_ground("slope15");
  const GroundIndex idx(g);
  const auto hit = idx.below(12.3, -4.5);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->z, 0.15 * 12.3, 1e-9);
  EXPECT_NEAR(hit->normal.x(), -0.15 / std::sqrt(1 + 0.0225), 1e-12);
  EXPECT_FALSE(idx.below(1000.0, 0.0).has_value());  // off the 400 m square
}

TEST(TrackLoad, ObjFixtureYUpSurfacesFromMaterialAndNodeNames) {
  const LoadedTrack t = load_track(test::write_obj_track(test::temp_dir("obj")), options());
  const GroundMesh& g = t.track.ground;
  EXPECT_EQ(t.track.up_axis, "y");
  EXPECT_EQ(t.track.clean.input_triangles, 4u);
  EXPECT_EQ(g.triangle_count(), 4u);
  // One vertex per face corner comes out of the importer (12); welding leaves the 6 distinct positions (the two
  // quads share their edge at x = 50).
  EXPECT_EQ(t.track.clean.welded_vertices, 6u);
  EXPECT_EQ(t.track.clean.flipped_triangles, 0u);
  // OBJ (x, y, z) with y up is world (x, -z, y): the 100 m road spans y in [-50, 50] at z = 0.
  double zmax = -1e9, xmax = -1e9;
  for (size_t i = 0; i < g.vertices.size(); i += 3) zmax = std::max(zmax, g.vertices[i + 2]), xmax = std::max(xmax, g.vertices[i]);
  EXPECT_NEAR(zmax, 0.0, 1e-9);
  EXPECT_NEAR(xmax, 80.0, 1e-9);
  const int asphalt = surface_index(g, "asphalt"), grass = surface_index(g, "grass");
  int n_asphalt = 0, n_grass = 0;
  for (uint16_t s : g.triangle_surface) n_asphalt += s == asphalt, n_grass += s == grass;
  EXPECT_EQ(n_asphalt, 2);  // material "asphalt"
  EXPECT_EQ(n_grass, 2);    // material "Material.001" matches nothing; node "verge" matches grass
  EXPECT_TRUE(t.track.unmatched().empty());
  // Spawn: on the road (x < 50), with road ahead.
  EXPECT_LT(g.spawn_position.x(), 50.0);
  EXPECT_FALSE(t.track.spawn_from_sidecar);
  expect_settles_on_road(g);
}

TEST(TrackLoad, GltfFixtureIsYUpWithNodeTransformsAndRenderData) {
  const std::string dir = test::temp_dir("gltf");
  TrackLoadOptions o = options();
  o.render_data = true;
  const LoadedTrack t = load_track(test::write_gltf_track(dir), o);
  const GroundMesh& g = t.track.ground;
  EXPECT_EQ(t.track.up_axis, "y");
  EXPECT_EQ(g.triangle_count(), 4u);
  EXPECT_EQ(t.track.clean.welded_vertices, 2u);  // the asphalt and grass quads share the two corners of their edge
  Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  for (size_t i = 0; i < g.vertices.size(); i += 3) {
    const Vec3 v(g.vertices[i], g.vertices[i + 1], g.vertices[i + 2]);
    lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  }
  // glTF Y = 2 is world z = 2; node translation +10 in X; glTF Z in [-100, 100] is world y in [-100, 100].
  EXPECT_NEAR(lo.z(), 2.0, 1e-6);
  EXPECT_NEAR(hi.z(), 2.0, 1e-6);
  EXPECT_NEAR(lo.x(), -90.0, 1e-4);
  EXPECT_NEAR(hi.x(), 150.0, 1e-4);
  // Render data: per-vertex unit normals pointing up, tangents orthogonal to them, uvs.
  const MeshData& m = t.mesh;
  ASSERT_EQ(m.normals.size(), m.positions.size());
  ASSERT_EQ(m.tangents.size() / 4, m.vertex_count());
  ASSERT_EQ(m.uvs.size() / 2, m.vertex_count());
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    EXPECT_NEAR(m.normals[3 * v + 2], 1.0, 1e-6);
    const double dot = m.normals[3 * v] * m.tangents[4 * v] + m.normals[3 * v + 1] * m.tangents[4 * v + 1] +
                       m.normals[3 * v + 2] * m.tangents[4 * v + 2];
    EXPECT_NEAR(dot, 0.0, 1e-6);
  }
  const auto mat = std::find_if(m.materials.begin(), m.materials.end(), [](auto& x) { return x.name == "asphalt"; });
  ASSERT_NE(mat, m.materials.end());
  EXPECT_NEAR(mat->roughness, 0.9, 1e-6);
  EXPECT_NEAR(mat->base_color[0], 0.2, 1e-6);
  // The up-axis override reads the same file as z up: the quad then stands in the world's y = -2 plane... as a
  // wall, which the clean-up makes two-sided; nothing faces up, so there is no road to spawn on.
  TrackLoadOptions z = options();
  z.up_axis = "z";
  EXPECT_NE(error_of([&] { load_track(dir + "/pad.gltf", z); }).find("no drivable road surface"), std::string::npos);
  expect_settles_on_road(g);
}

TEST(TrackLoad, InvertedNormalsAreFlippedAndTheCarStillSettles) {
  const LoadedTrack t = load_track(test::write_gltf_track(test::temp_dir("inv"), true), options());
  EXPECT_EQ(t.track.clean.flipped_triangles, 4u);  // every triangle faced down
  expect_settles_on_road(t.track.ground);
}

TEST(TrackLoad, Ac3dFixtureWithLocAndObjectNames) {
  const LoadedTrack t = load_track(test::write_ac_track(test::temp_dir("ac")), options());
  const GroundMesh& g = t.track.ground;
  EXPECT_EQ(g.triangle_count(), 4u);
  double zmin = 1e9;
  for (size_t i = 2; i < g.vertices.size(); i += 3) zmin = std::min(zmin, g.vertices[i]);
  EXPECT_NEAR(zmin, 1.0, 1e-6);  // loc 0 1 0 with y up lifts the pad to z = 1
  const int grass = surface_index(g, "grass");
  int n_grass = 0;
  for (uint16_t s : g.triangle_surface) n_grass += s == grass;
  EXPECT_EQ(n_grass, 2);
  expect_settles_on_road(g);
}

TEST(TrackLoad, SidecarSpawnOverridesAndUnknownKeysAreErrors) {
  const std::string dir = test::temp_dir("sidecar");
  const std::string mesh = test::write_gltf_track(dir, false, "side");
  test::write_file(dir + "/side.toml",
                   "[track]\nname = \"Side\"\n[spawn]\nposition_m = [20.0, -30.0, 2.0]\nheading_deg = 90.0\n"
                   "[surfaces]\n\"grass\" = \"gravel\"\n");
  const LoadedTrack t = load_track(mesh, options());
  EXPECT_EQ(t.track.name, "Side");
  EXPECT_TRUE(t.track.spawn_from_sidecar);
  EXPECT_NEAR(t.track.ground.spawn_position.y(), -30.0, 1e-12);
  EXPECT_NEAR(t.track.ground.spawn_heading, units::kPi / 2, 1e-12);
  const int gravel = surface_index(t.track.ground, "gravel");
  int n = 0;
  for (uint16_t s : t.track.ground.triangle_surface) n += s == gravel;
  EXPECT_EQ(n, 2);  // the sidecar maps material "grass" to gravel
  test::write_file(dir + "/side.toml", "[track]\nname = \"Side\"\n[spawn]\nposition_m = [0, 0, 2]\nheadin_deg = 9\n");
  EXPECT_EQ(error_of([&] { load_track(mesh, options()); }), dir + "/side.toml:5: spawn.headin_deg: unknown key");
  test::write_file(dir + "/side.toml", "[surfaces]\n\"grass\" = \"lava\"\n");
  EXPECT_EQ(error_of([&] { load_track(mesh, options()); }),
            dir + "/side.toml:2: surfaces.grass: no surface is called \"lava\" in the surfaces file");
}

// A point-to-point track (an open centreline) is timed from a start line to a finish line (track/stage.h): where
// the sidecar gives neither, the start lies square across the line 1 m past the spawn's foot on it (the car stands
// just behind it), the finish 10 m before the line's end, each the road's width wide with its left end on the left
// of travel; a sidecar's [finish] is kept; a [finish] on a closed track is an error naming the file, line and key.
TEST(TrackLoad, PointToPointStartAndFinishLinesPlacedOrRead) {
  const std::string dir = test::temp_dir("stage");
  const std::string mesh = test::write_gltf_track(dir, false, "stage");
  const std::string line = "[centerline]\nclosed = false\nwidth_m = 10.0\n"
                           "points_m = [[-80.0, 0.0, 2.0], [0.0, 0.0, 2.0], [80.0, 0.0, 2.0]]\n";
  const std::string spawn = "[spawn]\nposition_m = [-60.0, 3.0, 2.0]\nheading_deg = 0.0\n";
  test::write_file(dir + "/stage.toml", spawn + line);
  {
    const Track t = load_track(mesh, options()).track;
    ASSERT_TRUE(t.has_start_finish && t.start_placed && t.finish && t.finish_placed);
    EXPECT_NEAR((t.start_finish.left - Vec3(-59.0, 5.0, 2.0)).norm(), 0.0, 1e-9);
    EXPECT_NEAR((t.start_finish.right - Vec3(-59.0, -5.0, 2.0)).norm(), 0.0, 1e-9);
    EXPECT_NEAR((t.finish->left - Vec3(70.0, 5.0, 2.0)).norm(), 0.0, 1e-9);
    EXPECT_NEAR((t.finish->right - Vec3(70.0, -5.0, 2.0)).norm(), 0.0, 1e-9);
  }
  const std::string finish = "[finish]\nleft_m = [30.0, 6.0, 2.0]\nright_m = [30.0, -6.0, 2.0]\n";
  test::write_file(dir + "/stage.toml", spawn + line + finish);
  {
    const Track t = load_track(mesh, options()).track;
    ASSERT_TRUE(t.finish);
    EXPECT_FALSE(t.finish_placed);
    EXPECT_TRUE(t.start_placed);
    EXPECT_NEAR((t.finish->left - Vec3(30.0, 6.0, 2.0)).norm(), 0.0, 1e-12);
  }
  std::string closed = line;
  closed.replace(closed.find("false"), 5, "true");
  test::write_file(dir + "/stage.toml", closed + finish);
  EXPECT_EQ(error_of([&] { load_track(mesh, options()); }),
            dir + "/stage.toml:5: finish: a finish line apart from the start is for a point-to-point track: it needs a "
                  "[centerline] with closed = false (a closed track starts and finishes at [start_finish])");
  // A closed track gets no finish line of its own: its laps end at the start/finish gate.
  test::write_file(dir + "/stage.toml", closed);
  EXPECT_FALSE(load_track(mesh, options()).track.finish);
}

TEST(TrackLoad, BadFilesGiveClearMessages) {
  const std::string dir = test::temp_dir("bad");
  EXPECT_EQ(error_of([&] { load_track(dir + "/missing.obj", options()); }), dir + "/missing.obj: cannot open file");
  test::write_file(dir + "/notes.xyz", "this is not a mesh\n");
  EXPECT_NE(error_of([&] { load_track(dir + "/notes.xyz", options()); }).find(dir + "/notes.xyz: cannot import mesh"),
            std::string::npos);
  test::write_file(dir + "/lines.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nl 1 2\nl 2 3\n");
  const std::string lines = error_of([&] { load_track(dir + "/lines.obj", options()); });
  EXPECT_TRUE(lines.find("no triangles") != std::string::npos || lines.find("cannot import") != std::string::npos)
      << lines;
  // Only grass: nothing to spawn on.
  test::write_file(dir + "/field.obj", "o lawn\nv -50 0 -50\nv 50 0 -50\nv 50 0 50\nv -50 0 50\nf 1 4 3\nf 1 3 2\n");
  EXPECT_EQ(error_of([&] { load_track(dir + "/field.obj", options()); }).rfind(dir + "/field.obj: no drivable road", 0),
            0u);
}

TEST(TrackLoad, NanVerticesInAFileAreRemovedAndCounted) {
  // An OBJ whose third vertex is "nan": the two triangles that use it are dropped and counted; the rest of the
  // road still loads and the car settles on it.
  const std::string dir = test::temp_dir("nan");
  test::write_file(dir + "/nan.obj", "o road\nv -50 0 -50\nv 50 0 -50\nv nan 0 50\nv -50 0 50\n"
                                     "v -50 0 60\nv 50 0 60\nv 50 0 -60\nf 1 4 3\nf 1 3 2\nf 1 5 6\nf 1 6 7\n");
  const LoadedTrack t = load_track(dir + "/nan.obj", options());
  EXPECT_EQ(t.track.clean.input_triangles, 4u);
  EXPECT_EQ(t.track.clean.non_finite_triangles, 2u);
  EXPECT_EQ(t.track.ground.triangle_count(), 2u);
  for (double v : t.track.ground.vertices) EXPECT_TRUE(std::isfinite(v));
  expect_settles_on_road(t.track.ground);
}

TEST(TrackLoad, UnmatchedNamesFallBackToTheDefaultAndAreListedOnce) {
  const std::string dir = test::temp_dir("unmatched");
  test::write_file(dir + "/m.obj", "o Plane\nv -50 0 -50\nv 50 0 -50\nv 50 0 50\nv -50 0 50\nf 1 4 3\nf 1 3 2\n"
                                   "o Plane.001\nv 50 0 -50\nv 80 0 -50\nv 80 0 50\nv 50 0 50\nf 5 8 7\nf 5 7 6\n");
  const LoadedTrack t = load_track(dir + "/m.obj", options());
  // assimp names the material "DefaultMaterial" for both objects; listed once.
  ASSERT_EQ(t.track.unmatched().size(), 1u);
  EXPECT_EQ(t.track.unmatched()[0].name, "DefaultMaterial");
  EXPECT_EQ(t.track.unmatched()[0].triangles, 4u);  // both objects, counted together
  for (uint16_t s : t.track.ground.triangle_surface) EXPECT_EQ(t.track.ground.surfaces[s].name, "asphalt");
}

// A big ground is stored in spatial tiles (tile_ground) and collided a tile at a time, the tiles away from the spawn
// built on a worker thread while the car drives (physics/ode_ground.h). Contract: the tiles are a partition of
// the triangles with bounds that hold them; a car driven across tile borders runs bit-identically whether the far
// tiles were built in the background or all before the first step (no dependence on the worker's timing), and
// within a millimetre of the same car on the untiled ground (one trimesh).
TEST(GroundTiles, PartitionTheTrianglesAndCollideTheSameAsOneMesh) {
  GroundMesh g = make_flat_grid(600.0, 300, 0.0);  // 180,000 triangles
  g.spawn_position = Vec3(-200.0, 0.0, 0.0);
  GroundMesh untiled = g;
  tile_ground(g);
  ASSERT_GE(g.tiles.size(), 9u);
  std::vector<int> seen(g.triangle_count(), 0);
  for (const GroundTile& t : g.tiles)
    for (uint32_t k = t.first; k < t.first + t.count; ++k) {
      ++seen[k];
      for (int c = 0; c < 3; ++c)
        for (int a = 0; a < 3; ++a) {
          const double v = g.vertices[3 * g.indices[3 * k + c] + a];
          EXPECT_GE(v, t.min[a] - 1e-9);
          EXPECT_LE(v, t.max[a] + 1e-9);
        }
    }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }));
  const auto drive = [](const GroundMesh& ground, bool background) {
    SimSettings s = test::at_rate(250);
    s.ground_in_background = background;
    Simulation sim(test::c5(), ground, s);
    DriverInputs in;
    in.gear = 1;
    for (int i = 0; i < 250 * 14; ++i) {  // full throttle with a little steer: ~250 m, over tile borders
      in.throttle = 1.0;
      in.steer_angle = 0.02;
      sim.step(in);
      in.gear = kGearKeep;
    }
    return std::make_pair(sim.state_hash(), sim.snapshot().chassis.position);
  };
  const auto [hash_bg, pos_bg] = drive(g, true);
  const auto [hash_fg, pos_fg] = drive(g, false);
  const auto [hash_one, pos_one] = drive(untiled, true);
  EXPECT_GT((pos_bg - g.spawn_position).head<2>().norm(), 150.0);  // it crossed at least one tile border
  EXPECT_EQ(hash_bg, hash_fg);
  EXPECT_LT((pos_bg - pos_one).norm(), 1e-3);
}

}  // namespace
}  // namespace apex
