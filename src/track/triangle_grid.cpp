#include "track/triangle_grid.h"

#include <algorithm>
#include <cmath>

namespace apex {

PlanBounds plan_bounds(const GroundMesh& g, size_t t) {
  PlanBounds b{1e300, -1e300, 1e300, -1e300};
  for (int k = 0; k < 3; ++k) {
    const double* v = &g.vertices[3 * static_cast<size_t>(g.indices[3 * t + k])];
    b.x_min = std::min(b.x_min, v[0]), b.x_max = std::max(b.x_max, v[0]);
    b.y_min = std::min(b.y_min, v[1]), b.y_max = std::max(b.y_max, v[1]);
  }
  return b;
}

TriangleGrid::TriangleGrid(const GroundMesh& g, const std::vector<uint32_t>& tris, double cell, size_t max_entries) {
  if (tris.empty()) return;
  double x_min = 1e300, x_max = -1e300, y_min = 1e300, y_max = -1e300;
  for (uint32_t t : tris) {
    const PlanBounds b = plan_bounds(g, t);
    x_min = std::min(x_min, b.x_min), x_max = std::max(x_max, b.x_max);
    y_min = std::min(y_min, b.y_min), y_max = std::max(y_max, b.y_max);
  }
  x0_ = x_min, y0_ = y_min;
  width_ = std::max(x_max - x_min, 1e-3), height_ = std::max(y_max - y_min, 1e-3);
  if (cell <= 0.0) cell = std::sqrt(width_ * height_ / (0.5 * static_cast<double>(tris.size())));
  cell_ = std::max({cell, 0.25, std::sqrt(width_ * height_ / 4e6)});
  const auto range = [&](uint32_t t, int& i0, int& i1, int& j0, int& j1) {
    const PlanBounds b = plan_bounds(g, t);
    i0 = column(b.x_min), i1 = column(b.x_max), j0 = row(b.y_min), j1 = row(b.y_max);
  };
  int i0, i1, j0, j1;
  for (;;) {  // counting pass (compressed rows: start_[cell] .. start_[cell + 1]); too many entries: coarser cells
    // (A coordinate near the double range's end makes the extent infinite: one cell then, never a NaN cast.)
    const auto count = [&](double extent) {
      const double n = std::ceil(extent / cell_);
      return n >= 1.0 ? static_cast<int>(std::min(n, 4e6)) : 1;
    };
    nx_ = count(width_);
    ny_ = count(height_);
    start_.assign(static_cast<size_t>(nx_) * ny_ + 1, 0);
    size_t entries = 0;
    for (uint32_t t : tris) {
      range(t, i0, i1, j0, j1);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) ++start_[static_cast<size_t>(j) * nx_ + i + 1];
      entries += static_cast<size_t>(i1 - i0 + 1) * static_cast<size_t>(j1 - j0 + 1);
    }
    if (entries <= max_entries) break;
    cell_ *= 2.0;
  }
  for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  items_.resize(start_.back());
  std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
  for (uint32_t t : tris) {
    range(t, i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) items_[fill[static_cast<size_t>(j) * nx_ + i]++] = t;
  }
}

}  // namespace apex
