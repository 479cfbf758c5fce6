// The terrain's level of detail (render/terrain_lod.h), on the CPU: the triangles drawn stay bounded as the view
// distance doubles, neighbouring chunks meet without cracks, and full detail is the collision's triangulation.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "render/terrain_lod.h"

namespace apex {
namespace {

// A rolling 8 km square, 2049 samples 4 m apart (hills of +-40 m): big enough that the view distances below all
// stay inside it.
Terrain rolling() {
  Terrain t;
  t.columns = t.rows = 2049;
  t.cell = 4.0;
  t.x_min = -4096.0, t.y_max = 4096.0;
  t.heights.resize(static_cast<size_t>(t.columns) * t.rows);
  for (int r = 0; r < t.rows; ++r)
    for (int c = 0; c < t.columns; ++c)
      t.heights[static_cast<size_t>(r) * t.columns + c] = 40.0 * std::sin(c * 0.01) * std::cos(r * 0.013);
  t.update_bounds();
  return t;
}

size_t triangles(const std::vector<TerrainDraw>& draws, int stride) {
  static std::map<std::pair<int, int>, size_t> per;  // (level, mask) -> triangles
  size_t n = 0;
  for (const TerrainDraw& d : draws) {
    auto [it, fresh] = per.try_emplace({d.level, d.mask}, 0);
    if (fresh) it->second = TerrainLod::chunk_indices(d.level, d.mask, stride).size() / 3;
    n += it->second;
  }
  return n;
}

TEST(TerrainLod, TrianglesStayBoundedAsTheViewDistanceDoubles) {
  // Geomipmapping's promise: each doubling of the distance halves the sample spacing drawn, so each ring of
  // doubled radius (four times the area) adds about the same number of triangles as the one inside it. Doubling
  // the view distance must therefore add at most about one ring: the count may grow by at most a quarter each time,
  // where drawing every sample would grow it four times.
  const Terrain t = rolling();
  const TerrainLod lod(t);
  const Eigen::Vector3f eye(10.0f, -20.0f, static_cast<float>(t.heights[t.heights.size() / 2]) + 2.0f);
  TerrainLodSettings s;
  size_t prev = 0, prev_full = 0;
  for (const float d : {500.0f, 1000.0f, 2000.0f, 4000.0f}) {
    s.view_distance = d;
    const std::vector<TerrainDraw> draws = lod.select(eye, s);
    const size_t n = triangles(draws, lod.stride());
    const size_t full = draws.size() * 2 * kTerrainChunk * kTerrainChunk;  // the same chunks at level 0
    std::printf("view %4.0f m: %3zu chunks, %7zu triangles (every sample: %8zu)\n", d, draws.size(), n, full);
    if (prev > 0) {
      EXPECT_LE(static_cast<double>(n), 1.25 * static_cast<double>(prev)) << "view distance " << d;  // measured 1.07-1.14
      EXPECT_GE(static_cast<double>(full), 3.0 * static_cast<double>(prev_full)) << "the test discriminates";
    }
    prev = n, prev_full = full;
  }
}

// The grid vertices (global column, row) a drawn chunk's triangles use on one of its sides.
std::set<std::pair<int, int>> edge_vertices(const TerrainLod& lod, const TerrainDraw& d, int side) {
  std::set<std::pair<int, int>> out;
  const int n = kTerrainChunk, base = lod.base_vertex(d.chunk);
  for (uint32_t v : TerrainLod::chunk_indices(d.level, d.mask, lod.stride())) {
    const int i = static_cast<int>(v) % lod.stride(), j = static_cast<int>(v) / lod.stride();
    const bool on = (side == kSideWest && i == 0) || (side == kSideEast && i == n) || (side == kSideNorth && j == 0) ||
                    (side == kSideSouth && j == n);
    if (on) out.insert({base % lod.stride() + i, base / lod.stride() + j});
  }
  return out;
}

TEST(TerrainLod, NeighbouringChunksShareTheirEdgesExactly) {
  // Crack-free seams: wherever two drawn chunks touch, their levels differ by at most one and both use exactly
  // the same vertices along the shared edge (the finer one folds its extra edge vertices away), so the two edges
  // are the same segments and no gap can open between them, whatever the heights.
  const Terrain t = rolling();
  const TerrainLod lod(t);
  TerrainLodSettings s;
  s.view_distance = 3000.0f;
  const std::vector<TerrainDraw> draws = lod.select(Eigen::Vector3f(300.0f, 200.0f, 30.0f), s);
  std::map<int, TerrainDraw> at;
  for (const TerrainDraw& d : draws) at[d.chunk] = d;
  int pairs = 0, mixed = 0;
  for (const TerrainDraw& d : draws) {
    const int cx = d.chunk % lod.chunks_x(), cy = d.chunk / lod.chunks_x();
    for (const auto& [dx, dy, mine, theirs] : {std::tuple{1, 0, kSideEast, kSideWest}, {0, 1, kSideSouth, kSideNorth}}) {
      if (cx + dx >= lod.chunks_x() || cy + dy >= lod.chunks_y()) continue;
      const auto it = at.find((cy + dy) * lod.chunks_x() + cx + dx);
      if (it == at.end()) continue;
      ASSERT_LE(std::abs(it->second.level - d.level), 1);
      EXPECT_EQ(edge_vertices(lod, d, mine), edge_vertices(lod, it->second, theirs))
          << "chunk " << d.chunk << " level " << d.level << " vs " << it->first << " level " << it->second.level;
      ++pairs;
      mixed += it->second.level != d.level;
    }
  }
  EXPECT_GT(pairs, 100);
  EXPECT_GT(mixed, 10);  // seams between levels were checked, not only equal ones
}

TEST(TerrainLod, FullDetailIsTheCollisionTriangulation) {
  // At level 0 every cell is drawn as the physics engine collides with it (track/terrain.h, ODE's split along the
  // diagonal from (c + 1, r) to (c, r + 1)), so what is seen is what the wheels touch; all triangles face up
  // (counter-clockwise seen from above: x east, rows running south).
  const int stride = kTerrainChunk + 1;
  const std::vector<uint32_t> idx = TerrainLod::chunk_indices(0, 0, stride);
  ASSERT_EQ(idx.size(), 6u * kTerrainChunk * kTerrainChunk);
  const auto xy = [&](uint32_t v) { return Eigen::Vector2d(v % stride, -static_cast<double>(v / stride)); };
  for (size_t k = 0; k < idx.size(); k += 3) {
    const Eigen::Vector2d a = xy(idx[k]), b = xy(idx[k + 1]), c = xy(idx[k + 2]);
    const Eigen::Vector2d u = b - a, w = c - a;
    EXPECT_GT(u.x() * w.y() - u.y() * w.x(), 0.0);
  }
  // The first cell: triangles (0,0) (0,1) (1,0) and (1,0) (0,1) (1,1) in (column, row).
  EXPECT_EQ(idx[0], 0u);
  EXPECT_EQ(idx[1], static_cast<uint32_t>(stride));
  EXPECT_EQ(idx[2], 1u);
  EXPECT_EQ(idx[5], static_cast<uint32_t>(stride + 1));
}

}  // namespace
}  // namespace apex
