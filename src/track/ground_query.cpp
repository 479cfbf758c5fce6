#include "track/ground_query.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/error.h"
#include "core/units.h"

namespace apex {
namespace {

constexpr double kMinUpNormal = 0.05;  // triangles steeper than ~87 degrees are walls, not ground

Vec3 vertex(const GroundMesh& g, uint32_t i) { return {g.vertices[3 * i], g.vertices[3 * i + 1], g.vertices[3 * i + 2]}; }

Vec3 triangle_normal(const GroundMesh& g, size_t t) {
  const Vec3 a = vertex(g, g.indices[3 * t]), b = vertex(g, g.indices[3 * t + 1]), c = vertex(g, g.indices[3 * t + 2]);
  const Vec3 n = (b - a).cross(c - a);
  const double len = n.norm();
  return len > 0.0 ? Vec3(n / len) : Vec3(0, 0, 0);
}

bool is_road(const GroundMesh& g, int surface) {
  return g.surfaces[std::min<size_t>(surface, g.surfaces.size() - 1)].kind == SurfaceKind::kRoad;
}

}  // namespace

void GroundIndex::rebind(const GroundMesh& moved) {
  if (moved.indices.data() != indexed_) throw std::logic_error("GroundIndex::rebind: not the indexed mesh's arrays");
  g_ = &moved;
}

GroundIndex::GroundIndex(const GroundMesh& ground) : g_(&ground), indexed_(ground.indices.data()) {
  const size_t n = ground.triangle_count();
  std::vector<uint32_t> up;
  up.reserve(n);
  for (size_t t = 0; t < n; ++t)
    if (triangle_normal(ground, t).z() > kMinUpNormal) up.push_back(static_cast<uint32_t>(t));
  grid_ = TriangleGrid(ground, up, 0.0);  // about two triangles a cell
}

std::optional<GroundHit> GroundIndex::below(double x, double y, double z_from) const {
  std::optional<GroundHit> best;
  if (g_->terrain) {  // the terrain competes with the triangles: the highest surface at or below z_from
    if (const auto t = g_->terrain->at(x, y); t && t->z <= z_from + 1e-9)
      best = GroundHit{t->z, t->normal, 0, g_->terrain->surface, true};
  }
  if (grid_.empty() || !grid_.contains(x, y)) return best;
  for (const uint32_t t : grid_.at(grid_.column(x), grid_.row(y))) {
    const Vec3 a = vertex(*g_, g_->indices[3 * t]), b = vertex(*g_, g_->indices[3 * t + 1]),
               d = vertex(*g_, g_->indices[3 * t + 2]);
    // Barycentric coordinates of (x, y) in the triangle's footprint (counter-clockwise seen from above).
    const double det = (b.x() - a.x()) * (d.y() - a.y()) - (d.x() - a.x()) * (b.y() - a.y());
    if (det <= 0.0) continue;
    const double u = ((x - a.x()) * (d.y() - a.y()) - (d.x() - a.x()) * (y - a.y())) / det;
    const double v = ((b.x() - a.x()) * (y - a.y()) - (x - a.x()) * (b.y() - a.y())) / det;
    constexpr double eps = -1e-9;
    if (u < eps || v < eps || u + v > 1.0 - eps) continue;
    const double z = a.z() + u * (b.z() - a.z()) + v * (d.z() - a.z());
    if (z > z_from + 1e-9 || (best && (best->terrain ? z < best->z : z <= best->z))) continue;  // a tie: the mesh
    best = GroundHit{z, triangle_normal(*g_, t), t, g_->triangle_surface.empty() ? 0 : g_->triangle_surface[t]};
  }
  return best;
}

double road_run_length(const GroundIndex& index, const Vec3& p, double heading, double step, double max_distance) {
  const Vec2 dir(std::cos(heading), std::sin(heading));
  double z = p.z();
  for (double s = step; s <= max_distance; s += step) {
    const Vec2 q = p.head<2>() + s * dir;
    const auto hit = index.below(q.x(), q.y(), z + 0.5 * step + 0.5);  // follows grades up to ~50 %
    if (!hit || !is_road(index.ground(), hit->surface) || hit->z < z - 0.5 * step - 0.5) return s - step;
    z = hit->z;
  }
  return max_distance;
}

namespace {

// Whether a car footprint (half length a, half width b [m]) centred at p facing `heading` has all four corners on
// road-kind ground within 0.5 m of p's height.
bool footprint_on_road(const GroundIndex& index, const Vec3& p, double heading, double a, double b) {
  const Vec2 f(std::cos(heading), std::sin(heading)), l(-f.y(), f.x());
  for (const double sf : {-a, a})
    for (const double sl : {-b, b}) {
      const Vec2 q = p.head<2>() + sf * f + sl * l;
      const auto hit = index.below(q.x(), q.y(), p.z() + 0.5);
      if (!hit || !is_road(index.ground(), hit->surface) || hit->z < p.z() - 0.5) return false;
    }
  return true;
}

// The point across the road from p (along `heading`'s normal) midway between the road's edges.
Vec3 centred_across(const GroundIndex& index, const Vec3& p, double heading) {
  const double left = road_run_length(index, p, heading + 0.5 * units::kPi, 0.25, 50.0);
  const double right = road_run_length(index, p, heading - 0.5 * units::kPi, 0.25, 50.0);
  const Vec2 side(-std::sin(heading), std::cos(heading));
  const Vec2 xy = p.head<2>() + 0.5 * (left - right) * side;
  const auto hit = index.below(xy.x(), xy.y(), p.z() + 1.0);
  return Vec3(xy.x(), xy.y(), hit ? hit->z : p.z());
}

}  // namespace

SpawnPose choose_spawn(const GroundIndex& index, const std::string& what, const SpawnSearch& search) {
  const GroundMesh& g = index.ground();
  // Level road triangles (normal within ~25 degrees of vertical), with their areas for sampling.
  std::vector<uint32_t> road;
  std::vector<double> cumulative;
  double area = 0.0;
  for (size_t t = 0; t < g.triangle_count(); ++t) {
    if (!is_road(g, g.triangle_surface[t]) || triangle_normal(g, t).z() < 0.9) continue;
    const Vec3 a = vertex(g, g.indices[3 * t]), b = vertex(g, g.indices[3 * t + 1]), c = vertex(g, g.indices[3 * t + 2]);
    area += 0.5 * (b - a).cross(c - a).norm();
    road.push_back(static_cast<uint32_t>(t));
    cumulative.push_back(area);
  }
  if (road.empty()) {
    throw InputError(Error{what, 0, "", "no drivable road surface to spawn on (no level triangle whose material, "
                                        "texture or object name maps to a road surface); map a name to asphalt "
                                        "in the track's sidecar [surfaces] table, or give a spawn point"});
  }
  // Candidates spread evenly over the road's area; through each, the straight line that stays on the road the
  // longest (both ways), every 5 degrees, then refined every 0.5 degrees around the best.
  const int n = std::min<int>(search.candidates, static_cast<int>(road.size()));
  double best_len = -1.0, best_h = 0.0;
  Vec3 best_p{0, 0, 0};
  const auto through = [&](const Vec3& p, double h, double step) {
    return road_run_length(index, p, h, step, search.max_length) +
           road_run_length(index, p, h + units::kPi, step, search.max_length);
  };
  // A line as long as the measure goes both ways cannot be beaten: stop there (a big paved area, an airfield).
  const double longest = 2.0 * search.max_length - 1e-6;
  for (int k = 0; k < n && best_len < longest; ++k) {
    const double at = (k + 0.5) / n * area;
    const size_t i = static_cast<size_t>(std::lower_bound(cumulative.begin(), cumulative.end(), at) - cumulative.begin());
    const uint32_t t = road[std::min(i, road.size() - 1)];
    const Vec3 c = (vertex(g, g.indices[3 * t]) + vertex(g, g.indices[3 * t + 1]) + vertex(g, g.indices[3 * t + 2])) / 3.0;
    for (int d = 0; d < 36 && best_len < longest; ++d) {
      const double h = d * units::kPi / 36.0, len = through(c, h, 2.0);
      if (len > best_len + 1e-9) best_len = len, best_h = h, best_p = c;
    }
  }
  for (int d = -10; d <= 10; ++d) {
    const double h = best_h + d * units::kPi / 360.0, len = through(best_p, h, 1.0);
    if (len > best_len + 1e-9) best_len = len, best_h = h;
  }
  // Facing along the straight: the hint's way if there is one, else towards +x / +y.
  Vec2 f(std::cos(best_h), std::sin(best_h));
  const Vec2 prefer = search.forward.squaredNorm() > 0.0 ? search.forward : Vec2(1.0, 1e-3);
  if (f.dot(prefer) < 0.0) best_h += units::kPi, f = -f;
  // Start a fifth of the way along the straight (room to accelerate ahead), centred across the road, moved on
  // in 2 m steps until all four wheels stand on road.
  const double back = road_run_length(index, best_p, best_h + units::kPi, 1.0, search.max_length);
  const double straight = back + road_run_length(index, best_p, best_h, 1.0, search.max_length);
  SpawnPose pose;
  pose.heading = best_h;
  pose.position = best_p;
  // The ground along the straight at signed distance u from best_p, followed in 1 m steps (so a bridge over
  // the road is not taken for it).
  const auto along = [&](double u) -> std::optional<Vec3> {
    Vec3 q = best_p;
    const double dir = u < 0.0 ? -1.0 : 1.0;
    for (double w = 1.0; w <= std::abs(u) + 1e-9; w += 1.0) {
      const Vec2 xy = best_p.head<2>() + dir * w * f;
      const auto hit = index.below(xy.x(), xy.y(), q.z() + 1.0);
      if (!hit || hit->z < q.z() - 1.0) return std::nullopt;
      q = Vec3(xy.x(), xy.y(), hit->z);
    }
    return q;
  };
  bool placed = false;
  for (double s = std::min(0.2 * straight, 100.0); s <= 0.8 * straight && !placed; s += 2.0) {
    const auto q = along(s - back);
    if (!q) continue;
    const Vec3 p = centred_across(index, *q, best_h);
    if (footprint_on_road(index, p, best_h, search.half_length, search.half_width)) pose.position = p, placed = true;
  }
  if (!placed) pose.position = centred_across(index, best_p, best_h);
  return pose;
}

}  // namespace apex
