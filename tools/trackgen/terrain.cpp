// Terrain grid: inverse-distance-weighted height, then clamped under the driving surfaces cell by cell.
#include "terrain.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trackgen {
namespace {

constexpr double kStep = 10.0;    // [m]
constexpr double kMargin = 100.0; // [m] beyond the bounding box of everything else
constexpr double kBelow = 0.5;    // [m] under the lowest surface point in any cell touching the vertex

bool is_surface(const Mesh& m) { return m.material != "terrain_grass" && m.material != "concrete_barrier"; }

}  // namespace

double Terrain::height(double x, double y) const {
  const double fx0 = (x - x0) / step, fy0 = (y - y0) / step;
  const int i = std::clamp(static_cast<int>(std::floor(fx0)), 0, nx - 1);
  const int j = std::clamp(static_cast<int>(std::floor(fy0)), 0, ny - 1);
  const double fx = std::clamp(fx0 - i, 0.0, 1.0), fy = std::clamp(fy0 - j, 0.0, 1.0);
  const double h00 = at(i, j), h10 = at(i + 1, j), h11 = at(i + 1, j + 1), h01 = at(i, j + 1);
  if (fx >= fy) return h00 + fx * (h10 - h00) + fy * (h11 - h10);  // triangle (00, 10, 11)
  return h00 + fy * (h01 - h00) + fx * (h11 - h01);                 // triangle (00, 11, 01)
}

Terrain build_terrain(const Scene& scene, const std::vector<V3>& control) {
  double lo_x = 1e18, lo_y = 1e18, hi_x = -1e18, hi_y = -1e18;
  for (const Mesh& m : scene.meshes)
    for (const V3& p : m.pos) {
      lo_x = std::min(lo_x, p.x), lo_y = std::min(lo_y, p.y);
      hi_x = std::max(hi_x, p.x), hi_y = std::max(hi_y, p.y);
    }
  Terrain t;
  t.step = kStep;
  t.x0 = std::floor((lo_x - kMargin) / kStep) * kStep;
  t.y0 = std::floor((lo_y - kMargin) / kStep) * kStep;
  t.nx = static_cast<int>(std::ceil((hi_x + kMargin - t.x0) / kStep));
  t.ny = static_cast<int>(std::ceil((hi_y + kMargin - t.y0) / kStep));

  // Lowest surface point over each cell (conservatively: every cell a triangle's bounding box touches).
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cover(static_cast<std::size_t>(t.nx * t.ny), inf);
  for (const Mesh& m : scene.meshes) {
    if (!is_surface(m)) continue;
    for (std::size_t k = 0; k < m.idx.size(); k += 3) {
      const V3 &a = m.pos[m.idx[k]], &b = m.pos[m.idx[k + 1]], &c = m.pos[m.idx[k + 2]];
      const double zmin = std::min({a.z, b.z, c.z});
      const int i0 = static_cast<int>(std::floor((std::min({a.x, b.x, c.x}) - t.x0) / kStep));
      const int i1 = static_cast<int>(std::floor((std::max({a.x, b.x, c.x}) - t.x0) / kStep));
      const int j0 = static_cast<int>(std::floor((std::min({a.y, b.y, c.y}) - t.y0) / kStep));
      const int j1 = static_cast<int>(std::floor((std::max({a.y, b.y, c.y}) - t.y0) / kStep));
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          double& cv = cover[static_cast<std::size_t>(j * t.nx + i)];
          cv = std::min(cv, zmin);
        }
    }
  }

  t.h.resize(static_cast<std::size_t>((t.nx + 1) * (t.ny + 1)));
  for (int j = 0; j <= t.ny; ++j)
    for (int i = 0; i <= t.nx; ++i) {
      const double x = t.x0 + i * kStep, y = t.y0 + j * kStep;
      double sw = 0, sz = 0;
      for (const V3& c : control) {
        const double d2 = (c.x - x) * (c.x - x) + (c.y - y) * (c.y - y) + 100.0;
        const double w = 1.0 / (d2 * d2);
        sw += w;
        sz += w * c.z;
      }
      double h = sz / sw;
      for (int dj = -1; dj <= 0; ++dj)
        for (int di = -1; di <= 0; ++di) {
          const int ci = i + di, cj = j + dj;
          if (ci < 0 || cj < 0 || ci >= t.nx || cj >= t.ny) continue;
          h = std::min(h, cover[static_cast<std::size_t>(cj * t.nx + ci)]);
        }
      t.h[static_cast<std::size_t>(j * (t.nx + 1) + i)] = h - kBelow;
    }
  return t;
}

void add_terrain_mesh(const Terrain& t, Scene& scene) {
  Mesh& m = scene["terrain_grass"];
  m.tag = -100;
  std::vector<std::uint32_t> ids;
  for (int j = 0; j <= t.ny; ++j)
    for (int i = 0; i <= t.nx; ++i) {
      const double x = t.x0 + i * t.step, y = t.y0 + j * t.step;
      ids.push_back(m.vertex({x, y, t.at(i, j)}, {x / 16.0, -y / 16.0}));
    }
  auto id = [&](int i, int j) { return ids[static_cast<std::size_t>(j * (t.nx + 1) + i)]; };
  for (int j = 0; j < t.ny; ++j)
    for (int i = 0; i < t.nx; ++i) {
      m.tri(id(i, j), id(i + 1, j), id(i + 1, j + 1), kUp, "terrain");
      m.tri(id(i, j), id(i + 1, j + 1), id(i, j + 1), kUp, "terrain");
    }
}

}  // namespace trackgen
