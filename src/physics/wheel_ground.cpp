#include "physics/wheel_ground.h"

#include <algorithm>
#include <cmath>

namespace apex::physics {
namespace {

Vec3 vertex(const GroundMesh& g, uint32_t i) {
  return {g.vertices[3 * i], g.vertices[3 * i + 1], g.vertices[3 * i + 2]};
}

// The point of triangle abc nearest p (by the Voronoi regions of its vertices, edges and face).
Vec3 nearest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + (vb * denom) * ab + (vc * denom) * ac;
}

}  // namespace

WheelGround::WheelGround(const GroundMesh& ground) : g_(ground) {
  const size_t n = ground.triangle_count();
  if (n == 0) return;
  std::vector<uint32_t> all(n);
  std::vector<double> extent(n);
  for (size_t t = 0; t < n; ++t) {
    all[t] = static_cast<uint32_t>(t);
    const PlanBounds b = plan_bounds(ground, t);
    extent[t] = std::max(b.x_max - b.x_min, b.y_max - b.y_min);
  }
  // Cells half a typical triangle's plan extent (the median's: a road's fine triangles set it, not the few big ones
  // of the scenery), so a wheel's query looks at a few triangles; at most 16 entries a triangle on average.
  std::nth_element(extent.begin(), extent.begin() + n / 2, extent.end());
  grid_ = TriangleGrid(ground, all, 0.5 * extent[n / 2], 16 * n + 1000000);
}

void WheelGround::sphere(const Vec3& c, double r, std::vector<SphereContact>& out) const {
  if (grid_.empty() || !(r > 0.0)) return;
  // The cells under the sphere's plan-view bounds (none when they miss the grid, or for a NaN centre).
  if (!grid_.overlaps(c.x() - r, c.x() + r, c.y() - r, c.y() + r)) return;
  const int i0 = grid_.column(c.x() - r), i1 = grid_.column(c.x() + r);
  const int j0 = grid_.row(c.y() - r), j1 = grid_.row(c.y() + r);
  const double r2 = r * r;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      for (const uint32_t t : grid_.at(i, j)) {
        const uint32_t* idx = &g_.indices[3 * static_cast<size_t>(t)];
        const Vec3 a = vertex(g_, idx[0]), b = vertex(g_, idx[1]), v2 = vertex(g_, idx[2]);
        const Vec3 lo = a.cwiseMin(b).cwiseMin(v2), hi = a.cwiseMax(b).cwiseMax(v2);
        // One whose bounds miss the sphere's is no contact; one in several of these cells is taken in the first.
        if ((lo.array() > c.array() + r).any() || (hi.array() < c.array() - r).any()) continue;
        if (std::max(grid_.column(lo.x()), i0) != i || std::max(grid_.row(lo.y()), j0) != j) continue;
        const Vec3 q = nearest_on_triangle(c, a, b, v2);
        const Vec3 d = c - q;
        const double dist2 = d.squaredNorm();
        if (dist2 > r2) continue;
        Vec3 n = (b - a).cross(v2 - a);
        const double len = n.norm();
        if (!(len > 0.0)) continue;  // degenerate
        n /= len;
        if ((c - a).dot(n) < 0.0) continue;  // the centre behind the triangle: its back side
        const double dist = std::sqrt(dist2);
        const double along = dist > 0.0 ? d.dot(n) / dist : 1.0;  // the nearest point's direction on the normal
        if (along < 0.0) continue;
        out.push_back({q, n, (r - dist) * along, t});
      }
}

}  // namespace apex::physics
