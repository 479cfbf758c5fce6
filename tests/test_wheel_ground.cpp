// The wheels' contacts with the ground's triangles (physics/wheel_ground.h): the closed forms of a sphere on a
// plane, at an edge, against a wall and behind a triangle; a triangle over many grid cells gives one contact; and
// on real meshes the contacts are those ODE's own sphere-trimesh collider makes, which the wheels used before.
#include <ode/ode.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "assets/track_loader.h"
#include "physics/ode_ground.h"
#include "physics/ode_library.h"
#include "physics/wheel_ground.h"
#include "support.h"
#include "track/ground.h"
#include "track/ground_query.h"

namespace apex {
namespace {

using physics::SphereContact;
using physics::WheelGround;
using test::source_path;

std::vector<SphereContact> contacts(const WheelGround& w, const Vec3& c, double r) {
  std::vector<SphereContact> out;
  w.sphere(c, r, out);
  return out;
}

const SphereContact& deepest(const std::vector<SphereContact>& v) {
  return *std::max_element(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.depth < b.depth; });
}

// One triangle, counter-clockwise seen from its drivable side.
GroundMesh one_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  GroundMesh g;
  for (const Vec3& v : {a, b, c}) g.vertices.insert(g.vertices.end(), {v.x(), v.y(), v.z()});
  g.indices = {0, 1, 2};
  g.triangle_surface = {0};
  g.surfaces.resize(1);
  return g;
}

// A sphere resting into a flat grid: the deepest contact is straight below the centre, its depth the radius less
// the height, the normal up; every contact lies on the plane with the plane's normal.
TEST(WheelGround, SphereOnAPlaneIsTheClosedForm) {
  const GroundMesh g = make_flat_grid(20.0, 8);
  const WheelGround w(g);
  const Vec3 c(0.3, -0.7, 0.28);
  const auto hits = contacts(w, c, 0.33);
  ASSERT_FALSE(hits.empty());
  const SphereContact& d = deepest(hits);
  EXPECT_NEAR(d.depth, 0.05, 1e-12);
  EXPECT_NEAR((d.point - Vec3(0.3, -0.7, 0.0)).norm(), 0.0, 1e-12);
  for (const SphereContact& h : hits) {
    EXPECT_NEAR((h.normal - Vec3::UnitZ()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(h.point.z(), 0.0, 1e-12);
    EXPECT_GT(h.depth, 0.0);
    EXPECT_LE(h.depth, 0.05 + 1e-12);
  }
  EXPECT_TRUE(contacts(w, Vec3(0.3, -0.7, 0.34), 0.33).empty()) << "above the plane by more than the radius";
  EXPECT_TRUE(contacts(w, Vec3(0.3, -0.7, -0.1), 0.33).empty()) << "the centre below: the triangles' back side";
  EXPECT_TRUE(contacts(w, Vec3(30.0, 0.0, 0.1), 0.33).empty()) << "off the grid";
  EXPECT_TRUE(contacts(w, Vec3(std::nan(""), 0.0, 0.1), 0.33).empty()) << "a NaN centre finds nothing";
}

// Beyond a triangle's edge the nearest point is on the edge, the normal stays the triangle's and the depth is the
// radius less the distance, projected on that normal (as ODE's collider): here distance 0.2 at 45 degrees.
TEST(WheelGround, EdgeContactKeepsTheFaceNormalAndProjectsTheDepth) {
  const GroundMesh g = one_triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  const WheelGround w(g);
  const double s = 0.2 / std::sqrt(2.0);
  const auto hits = contacts(w, Vec3(0.5, -s, s), 0.3);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_NEAR((hits[0].point - Vec3(0.5, 0.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((hits[0].normal - Vec3::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(hits[0].depth, (0.3 - 0.2) * std::cos(0.25 * M_PI), 1e-12);
}

// A wall facing -x (its front towards the road): a wheel pressed into it gets the wall's normal.
TEST(WheelGround, WallFacesTheRoad) {
  const GroundMesh g = one_triangle({1, -5, 0}, {1, 0, 3}, {1, 5, 0});  // counter-clockwise seen from -x
  const WheelGround w(g);
  const auto hits = contacts(w, Vec3(0.8, 0.0, 0.5), 0.3);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_NEAR((hits[0].normal - Vec3(-1, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(hits[0].depth, 0.1, 1e-12);
  EXPECT_TRUE(contacts(w, Vec3(1.2, 0.0, 0.5), 0.3).empty()) << "from behind the wall";
}

// A big triangle beside many small ones spans many of the grid's cells; a sphere over several of them still gets
// its one contact once.
TEST(WheelGround, ATriangleInManyCellsGivesOneContact) {
  GroundMesh g = make_flat_grid(4.0, 40);  // 0.1 m triangles: the finest cells (0.25 m)
  const size_t v0 = g.vertices.size() / 3;
  for (double v : {10.0, -20.0, -1.0, 60.0, -20.0, -1.0, 10.0, 20.0, -1.0}) g.vertices.push_back(v);
  g.indices.insert(g.indices.end(), {uint32_t(v0), uint32_t(v0 + 1), uint32_t(v0 + 2)});
  g.triangle_surface.push_back(0);
  const WheelGround w(g);
  ASSERT_LT(w.cell(), 1.0);
  const auto hits = contacts(w, Vec3(30.0, 0.0, -0.9), 0.33);  // spans several cells over the big triangle only
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_EQ(hits[0].triangle, g.triangle_count() - 1);
  EXPECT_NEAR(hits[0].depth, 0.23, 1e-12);
}

// A vertex near the end of the double range (a broken file) makes the grids' extent infinite: they fall back to one
// cell and still answer, with no NaN turned into an index (UBSan checks that in the sanitizer suite).
TEST(WheelGround, CoordinatesNearTheDoubleRangeEndStillAnswer) {
  GroundMesh g = make_flat_grid(4.0, 2);
  const size_t v0 = g.vertices.size() / 3;
  for (double v : {1e300, 0.0, 0.0, 1e300, 10.0, 0.0, -1e300, 10.0, 0.0}) g.vertices.push_back(v);
  g.indices.insert(g.indices.end(), {uint32_t(v0), uint32_t(v0 + 1), uint32_t(v0 + 2)});
  g.triangle_surface.push_back(0);
  const WheelGround w(g);
  const auto hits = contacts(w, Vec3(0.5, 0.5, 0.3), 0.33);
  ASSERT_FALSE(hits.empty());
  EXPECT_NEAR(deepest(hits).depth, 0.03, 1e-12);
  const GroundIndex index(g);
  const auto below = index.below(0.5, 0.5);
  ASSERT_TRUE(below.has_value());
  EXPECT_NEAR(below->z, 0.0, 1e-12);
}

// The contract the wheels rely on: on the shipped tracks (a circuit of 110k triangles; the hill climb's road on a
// terrain) the deepest contact of every sphere near the road is ODE's sphere-trimesh collider's, to 1e-8 m in
// depth and 1e-12 in the normal, and wherever one finds a contact deeper than 1e-7 m the other does.
TEST(WheelGround, SameContactsAsOdesTrimeshCollider) {
  physics::ensure_ode_initialised();
  for (const char* track : {"tracks/apex_park/apex_park.gltf", "tracks/hill_climb/hill_climb_road.gltf"}) {
    TrackLoadOptions o;
    o.surfaces_file = source_path("params/surfaces.toml");
    const LoadedTrack t = load_track(source_path(track), o);
    const GroundMesh& g = t.track.ground;
    physics::OdeGround ode(g, g.spawn_position, 1e9, false);
    const WheelGround w(g);
    dGeomID sphere = dCreateSphere(nullptr, 0.33);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uniform_int_distribution<size_t> vertex(0, g.vertices.size() / 3 - 1);
    std::vector<dContactGeom> theirs;
    int compared = 0;
    for (int k = 0; k < 20000; ++k) {
      const size_t v = vertex(rng);
      const Vec3 c(g.vertices[3 * v] + 2.0 * u(rng), g.vertices[3 * v + 1] + 2.0 * u(rng),
                   g.vertices[3 * v + 2] + 0.33 + 0.1 * u(rng));
      dGeomSetPosition(sphere, c.x(), c.y(), c.z());
      theirs.clear();
      ode.collide(sphere, 16, theirs);
      std::erase_if(theirs, [](const dContactGeom& h) { return h.side2 == physics::kTerrainContact; });
      const auto ours = contacts(w, c, 0.33);
      const dContactGeom* a = nullptr;
      for (const dContactGeom& h : theirs)
        if (!a || h.depth > a->depth) a = &h;
      if (!a || ours.empty()) {
        EXPECT_LT(a ? a->depth : (ours.empty() ? 0.0 : deepest(ours).depth), 1e-7) << track << " at " << c.transpose();
        continue;
      }
      const SphereContact& b = deepest(ours);
      EXPECT_NEAR(a->depth, b.depth, 1e-8) << track << " at " << c.transpose();
      EXPECT_NEAR((Vec3(a->normal[0], a->normal[1], a->normal[2]) - b.normal).norm(), 0.0, 1e-12) << track;
      ++compared;
    }
    dGeomDestroy(sphere);
    EXPECT_GT(compared, 5000) << track << ": most spheres touch the road";
  }
}

}  // namespace
}  // namespace apex
