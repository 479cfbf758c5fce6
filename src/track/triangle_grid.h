// A uniform grid over triangles' plan-view bounds: per square cell, the triangles whose (x, y) bounds overlap it.
// The spatial index of GroundIndex (heights under a point) and of the wheels' contacts (physics/wheel_ground).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "core/math.h"
#include "track/ground.h"

namespace apex {

/// [m] triangle t's plan-view bounds.
struct PlanBounds {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
};
PlanBounds plan_bounds(const GroundMesh& g, size_t t);

class TriangleGrid {
 public:
  TriangleGrid() = default;
  /// Grids `tris` (triangle indices of g) in cells of `cell` [m] (0: two triangles a cell on average over their
  /// extent), at least 0.25 m and coarse enough for at most ~4 million cells, doubled while the entries would
  /// exceed `max_entries`.
  TriangleGrid(const GroundMesh& g, const std::vector<uint32_t>& tris, double cell, size_t max_entries = SIZE_MAX);
  bool empty() const { return items_.empty(); }
  double cell() const { return cell_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  /// The column (row) of x (y) [m], clamped into the grid (0 for NaN); `floor` when the point is within it.
  int column(double x) const { return index(std::floor((x - x0_) / cell_), nx_); }
  int row(double y) const { return index(std::floor((y - y0_) / cell_), ny_); }
  /// The point lies on the grid (false for NaN).
  bool contains(double x, double y) const { return overlaps(x, x, y, y); }
  /// The box [x_min, x_max] x [y_min, y_max] [m] overlaps the grid (false for NaN).
  bool overlaps(double x_min, double x_max, double y_min, double y_max) const {
    return (x_max - x0_) / cell_ >= 0.0 && (y_max - y0_) / cell_ >= 0.0 && (x_min - x0_) / cell_ < nx_ &&
           (y_min - y0_) / cell_ < ny_;
  }
  /// The triangles of cell (i, j), in the order they were given.
  std::span<const uint32_t> at(int i, int j) const {
    const size_t c = static_cast<size_t>(j) * nx_ + i;
    return {items_.data() + start_[c], items_.data() + start_[c + 1]};
  }

 private:
  static int index(double f, int n) { return f >= 1.0 ? static_cast<int>(std::min(f, n - 1.0)) : 0; }

  double x0_ = 0, y0_ = 0, cell_ = 1;  // grid origin and cell size [m]
  double width_ = 0, height_ = 0;      // [m] the triangles' plan-view extent
  int nx_ = 1, ny_ = 1;
  std::vector<uint32_t> start_;        // per cell: first entry in items_ (compressed rows), nx*ny + 1 entries
  std::vector<uint32_t> items_;
};

}  // namespace apex
