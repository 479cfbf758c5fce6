#include "render/terrain_lod.h"

#include <algorithm>
#include <cmath>

namespace apex {

TerrainLod::TerrainLod(const Terrain& t) {
  nx_ = (t.columns - 1 + kTerrainChunk - 1) / kTerrainChunk;
  ny_ = (t.rows - 1 + kTerrainChunk - 1) / kTerrainChunk;
  stride_ = nx_ * kTerrainChunk + 1;
  rows_ = ny_ * kTerrainChunk + 1;
  for (int cy = 0; cy < ny_; ++cy)
    for (int cx = 0; cx < nx_; ++cx) {
      float zlo = 1e30f, zhi = -1e30f;
      const int c1 = std::min((cx + 1) * kTerrainChunk, t.columns - 1), r1 = std::min((cy + 1) * kTerrainChunk, t.rows - 1);
      for (int r = cy * kTerrainChunk; r <= r1; ++r)
        for (int c = cx * kTerrainChunk; c <= c1; ++c) {
          const float z = static_cast<float>(t.sample(c, r));
          zlo = std::min(zlo, z), zhi = std::max(zhi, z);
        }
      lo_.emplace_back(static_cast<float>(t.x_min + cx * kTerrainChunk * t.cell),
                       static_cast<float>(t.y_max - r1 * t.cell), zlo);
      hi_.emplace_back(static_cast<float>(t.x_min + c1 * t.cell),
                       static_cast<float>(t.y_max - cy * kTerrainChunk * t.cell), zhi);
    }
}

int TerrainLod::base_vertex(int c) const {
  return (c / nx_) * kTerrainChunk * stride_ + (c % nx_) * kTerrainChunk;
}

std::vector<TerrainDraw> TerrainLod::select(
    const Eigen::Vector3f& eye, const TerrainLodSettings& s,
    const std::function<bool(const Eigen::Vector3f&, const Eigen::Vector3f&)>& in_view) const {
  // Level by the distance from the eye to the chunk's bounds: level 0 within detail_distance, one coarser each
  // time the distance doubles (the samples' spacing then stays about the same on screen), -1 beyond the view.
  const int n = nx_ * ny_;
  std::vector<int> level(n, -1);
  for (int c = 0; c < n; ++c) {
    const Eigen::Vector3f d = (lo_[c] - eye).cwiseMax(eye - hi_[c]).cwiseMax(Eigen::Vector3f::Zero());
    const float dist = d.norm();
    if (dist > s.view_distance) continue;
    const int l = dist <= s.detail_distance ? 0 : 1 + static_cast<int>(std::floor(std::log2(dist / s.detail_distance)));
    level[c] = std::min(l, kTerrainLevels - 1);
  }
  // Neighbours at most one level apart (what the stitching can join): refine a chunk to one finer than its finest
  // neighbour, repeated until nothing changes (each pass settles one more level).
  for (bool changed = true; changed;) {
    changed = false;
    for (int c = 0; c < n; ++c) {
      if (level[c] < 0) continue;
      const int cx = c % nx_, cy = c / nx_;
      int finest = kTerrainLevels;
      for (const auto& [dx, dy] : {std::pair{-1, 0}, {1, 0}, {0, -1}, {0, 1}}) {
        const int x = cx + dx, y = cy + dy;
        if (x < 0 || y < 0 || x >= nx_ || y >= ny_ || level[y * nx_ + x] < 0) continue;
        finest = std::min(finest, level[y * nx_ + x]);
      }
      if (level[c] > finest + 1) level[c] = finest + 1, changed = true;
    }
  }
  std::vector<TerrainDraw> out;
  for (int c = 0; c < n; ++c) {
    if (level[c] < 0 || (in_view && !in_view(lo_[c], hi_[c]))) continue;
    const int cx = c % nx_, cy = c / nx_;
    const auto coarser = [&](int x, int y) {
      return x >= 0 && y >= 0 && x < nx_ && y < ny_ && level[y * nx_ + x] > level[c];
    };
    int mask = 0;
    if (coarser(cx - 1, cy)) mask |= kSideWest;
    if (coarser(cx + 1, cy)) mask |= kSideEast;
    if (coarser(cx, cy - 1)) mask |= kSideNorth;  // rows run north to south
    if (coarser(cx, cy + 1)) mask |= kSideSouth;
    out.push_back({c, level[c], mask});
  }
  return out;
}

std::vector<uint32_t> TerrainLod::chunk_indices(int level, int mask, int stride) {
  const int step = 1 << level, n = kTerrainChunk;
  // A vertex (i, j) in cells from the chunk's north-west corner (i east, j south), after stitching: an odd vertex
  // (at this level) on a stitched side moves to its even neighbour towards the chunk's start of that side.
  const auto at = [&](int i, int j) {
    const int s2 = 2 * step;
    if ((mask & kSideWest) && i == 0) j -= j % s2;
    if ((mask & kSideEast) && i == n) j -= j % s2;
    if ((mask & kSideNorth) && j == 0) i -= i % s2;
    if ((mask & kSideSouth) && j == n) i -= i % s2;
    return static_cast<uint32_t>(j * stride + i);
  };
  std::vector<uint32_t> idx;
  const auto tri = [&](uint32_t a, uint32_t b, uint32_t c) {
    if (a != b && b != c && a != c) idx.insert(idx.end(), {a, b, c});
  };
  for (int j = 0; j < n; j += step)
    for (int i = 0; i < n; i += step) {
      // The collision's split (track/terrain.h): the diagonal from (i + 1, j) to (i, j + 1). Counter-clockwise
      // seen from above (j runs south): A (i, j), C (i, j + 1), B (i + 1, j); then B, C, D (i + 1, j + 1).
      const uint32_t a = at(i, j), b = at(i + step, j), c = at(i, j + step), d = at(i + step, j + step);
      tri(a, c, b);
      tri(b, c, d);
    }
  return idx;
}

}  // namespace apex
