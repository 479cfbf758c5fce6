#include "sim/racing_line.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace apex {

LoopPath::LoopPath(std::vector<Vec2> points) : p_(std::move(points)) {
  if (p_.size() >= 2 && (p_.front() - p_.back()).norm() < 1e-9) p_.pop_back();
  if (p_.size() < 3) throw InputError(Error{"", 0, "centreline", "a closed line needs at least 3 points"});
  s_.resize(p_.size() + 1, 0.0);
  for (size_t i = 0; i < p_.size(); ++i) s_[i + 1] = s_[i] + (p_[(i + 1) % p_.size()] - p_[i]).norm();
  length_ = s_.back();
  if (!(length_ > 1.0)) throw InputError(Error{"", 0, "centreline", "a closed line shorter than 1 m"});
}

double LoopPath::wrap(double s) const {
  s = std::fmod(s, length_);
  return s < 0.0 ? s + length_ : s;
}

double LoopPath::delta(double a, double b) const {
  double d = wrap(b - a);
  return d > 0.5 * length_ ? d - length_ : d;
}

size_t LoopPath::segment_of(double s) const {
  s = wrap(s);
  const size_t i = static_cast<size_t>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin());
  return std::min(i == 0 ? 0 : i - 1, p_.size() - 1);
}

Vec2 LoopPath::point(double s) const {
  s = wrap(s);
  const size_t i = segment_of(s);
  const double len = s_[i + 1] - s_[i];
  const double t = len > 0.0 ? (s - s_[i]) / len : 0.0;
  return p_[i] + t * (p_[(i + 1) % p_.size()] - p_[i]);
}

Vec2 LoopPath::tangent(double s) const {
  const size_t i = segment_of(s);
  const Vec2 d = p_[(i + 1) % p_.size()] - p_[i];
  return d.norm() > 0.0 ? Vec2(d.normalized()) : Vec2(1, 0);
}

double LoopPath::curvature(double s) const {
  const double h = std::min(10.0, 0.2 * length_);
  const Vec2 a = point(s - h), b = point(s), c = point(s + h);
  // Circle through three points: kappa = 2 cross(b - a, c - b) / (|b - a| |c - b| |c - a|).
  const Vec2 u = b - a, v = c - b, w = c - a;
  const double den = u.norm() * v.norm() * w.norm();
  return den > 0.0 ? 2.0 * (u.x() * v.y() - u.y() * v.x()) / den : 0.0;
}

Vec2 LoopPath::offset(const Vec2& p, size_t i, Vec2& ab, double& len2, double& t) const {
  const Vec2 a = p_[i];
  ab = p_[(i + 1) % p_.size()] - a;
  len2 = ab.squaredNorm();
  t = len2 > 0.0 ? clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return p - (a + t * ab);
}

PathPosition LoopPath::project(const Vec2& p, size_t i) const {
  Vec2 ab;
  double len2 = 0.0, t = 0.0;
  const Vec2 d = offset(p, i, ab, len2, t);
  PathPosition r;
  r.segment = i;
  r.s = wrap(s_[i] + t * std::sqrt(len2));
  const double cross = ab.x() * d.y() - ab.y() * d.x();
  r.lateral = (cross >= 0.0 ? 1.0 : -1.0) * d.norm();
  return r;
}

PathPosition LoopPath::locate(const Vec2& p, const size_t* hint) const {
  const size_t n = p_.size();
  // The nearest segment by distance alone (project()'s |lateral|), then its full position: s costs a square root
  // and a wrap per segment, and the AI drivers locate every car every step.
  auto best_in = [&](size_t first, size_t count) {
    size_t best = 0;
    bool found = false;
    double d = std::numeric_limits<double>::max();
    for (size_t k = 0; k < count; ++k) {
      const size_t i = (first + k) % n;
      Vec2 ab;
      double len2 = 0.0, t = 0.0;
      const double dist = offset(p, i, ab, len2, t).norm();
      if (dist < d) { d = dist; best = i; found = true; }
    }
    return found ? project(p, best) : PathPosition{};
  };
  if (hint && *hint < n) {
    // The segments within about 50 m of the hint, either side.
    const double mean = length_ / static_cast<double>(n);
    const size_t half = std::min(n / 2, static_cast<size_t>(std::ceil(50.0 / std::max(mean, 1e-3))) + 1);
    const size_t first = (*hint + n - half) % n;
    const PathPosition r = best_in(first, 2 * half + 1);
    const size_t off = (r.segment + n - first) % n;
    if (off > 0 && off < 2 * half && std::fabs(r.lateral) < 25.0) return r;
  }
  return best_in(0, n);
}

double RacingLine::room(double s, int side) const {
  const std::vector<double>& r = side > 0 ? room_left : room_right;
  const size_t i = path.segment_of(s), n = r.size();
  const double s0 = path.s_at(i), s1 = i + 1 < n ? path.s_at(i + 1) : path.length();
  return lerp(r[i], r[(i + 1) % n], s1 > s0 ? clamp((path.wrap(s) - s0) / (s1 - s0), 0.0, 1.0) : 0.0);
}

RacingLine minimum_curvature_line(const Corridor& corridor, double margin, double spacing) {
  if (corridor.width.size() != corridor.centre.size())
    throw InputError(Error{"", 0, "centreline", "one width per centreline point is needed"});
  const LoopPath centre(corridor.centre);
  const int n = std::max(8, static_cast<int>(std::lround(centre.length() / spacing)));
  const double ds = centre.length() / n;
  // Resampled centre points, normals, and the offsets allowed at each.
  std::vector<Vec2> c(n), nrm(n);
  std::vector<double> lo(n), hi(n);
  // Width at arc length s: the centre vertex's width, interpolated along its segment.
  std::vector<double> vs(corridor.centre.size());
  for (size_t i = 0; i < vs.size(); ++i) vs[i] = centre.s_at(i);
  for (int i = 0; i < n; ++i) {
    const double s = i * ds;
    c[i] = centre.point(s);
    const Vec2 t = (centre.point(s + 0.5 * ds) - centre.point(s - 0.5 * ds)).normalized();
    nrm[i] = Vec2(-t.y(), t.x());
    const size_t k = static_cast<size_t>(std::upper_bound(vs.begin(), vs.end(), s) - vs.begin()) - 1;
    const size_t k1 = (k + 1) % vs.size();
    const double seg = (k1 == 0 ? centre.length() : vs[k1]) - vs[k];
    const double w = lerp(corridor.width[k], corridor.width[k1], seg > 0.0 ? (s - vs[k]) / seg : 0.0);
    const double half = std::max(0.5 * w - margin, 0.0);
    lo[i] = -half;
    hi[i] = half;
  }
  // Projected Gauss-Seidel on E = sum |p[i-1] - 2 p[i] + p[i+1]|^2, p = c + a n: E is quadratic in each a_i with
  // the others fixed; its minimiser puts p_i's normal component at that of (4 (p[i-1] + p[i+1]) - p[i-2] - p[i+2]) / 6.
  std::vector<double> a(n, 0.0);
  auto P = [&](int i) { const int j = ((i % n) + n) % n; return Vec2(c[j] + a[j] * nrm[j]); };
  for (int sweep = 0; sweep < 50000; ++sweep) {
    double change = 0.0;
    for (int i = 0; i < n; ++i) {
      const Vec2 target = (4.0 * (P(i - 1) + P(i + 1)) - P(i - 2) - P(i + 2)) / 6.0;
      const double ai = clamp(nrm[i].dot(target - c[i]), lo[i], hi[i]);
      // Over-relaxation (1.8) speeds up the long wavelengths, which plain Gauss-Seidel damps slowly.
      const double next = clamp(a[i] + 1.8 * (ai - a[i]), lo[i], hi[i]);
      change = std::max(change, std::fabs(next - a[i]));
      a[i] = next;
    }
    if (change < 1e-4) break;
  }
  RacingLine line;
  std::vector<Vec2> pts(n);
  for (int i = 0; i < n; ++i) pts[i] = P(i);
  line.path = LoopPath(std::move(pts));
  line.offset = a;
  line.room_left.resize(n);
  line.room_right.resize(n);
  for (int i = 0; i < n; ++i) {
    line.room_left[i] = hi[i] - a[i];
    line.room_right[i] = a[i] - lo[i];
  }
  return line;
}

}  // namespace apex
