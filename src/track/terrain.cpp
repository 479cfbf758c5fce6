#include "track/terrain.h"

#include <algorithm>
#include <cmath>

namespace apex {

std::optional<TerrainHit> Terrain::at(double x, double y) const {
  if (!contains(x, y)) return std::nullopt;
  // ODE's heightfield (heightfield.cpp, dxHeightfieldData::GetHeight): cell (c, r) in its local (width, depth)
  // axes, split along the diagonal from (c + 1, r) to (c, r + 1); triangle A B C below it (dx + dz < 1), D C B
  // above. Our depth axis runs north to south (-y): dz grows as y falls.
  const double u = (x - x_min) / cell, v = (y_max - y) / cell;
  const int c = std::clamp(static_cast<int>(std::floor(u)), 0, columns - 2);
  const int r = std::clamp(static_cast<int>(std::floor(v)), 0, rows - 2);
  const double dx = u - c, dz = v - r;
  const double a = sample(c, r), b = sample(c + 1, r), cc = sample(c, r + 1), d = sample(c + 1, r + 1);
  TerrainHit hit;
  double gx, gz;  // dz/dx and dz/d(depth) [m per cell]
  if (dx + dz < 1.0) {
    hit.z = a + (b - a) * dx + (cc - a) * dz;
    gx = b - a, gz = cc - a;
  } else {
    hit.z = d + (b - d) * (1.0 - dz) + (cc - d) * (1.0 - dx);
    gx = d - cc, gz = d - b;
  }
  // Slope in world axes: d/dx = gx / cell, d/dy = -gz / cell (depth runs along -y).
  hit.normal = Vec3(-gx / cell, gz / cell, 1.0).normalized();
  return hit;
}

void Terrain::update_bounds() {
  if (heights.empty()) return;
  const auto [lo, hi] = std::minmax_element(heights.begin(), heights.end());
  min_z = *lo, max_z = *hi;
}

}  // namespace apex
