#include "track/centerline.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/units.h"

namespace apex {
namespace {

bool road_at(const GroundIndex& index, const Vec3& p, Vec3* on) {
  const auto hit = index.below(p.x(), p.y(), p.z() + 1.0);
  const auto& surfaces = index.ground().surfaces;
  if (!hit || hit->z < p.z() - 1.0 || surfaces[std::min<size_t>(hit->surface, surfaces.size() - 1)].kind != SurfaceKind::kRoad)
    return false;
  if (on) *on = Vec3(p.x(), p.y(), hit->z);
  return true;
}

struct Section {
  Vec3 centre;
  double width = 0.0, banking = 0.0;
  double left = 0.0, right = 0.0;  ///< [m] from the centre to each edge
};

// The road's edges through p perpendicular to the unit direction d, to 0.1 m: [m] from p to the left and right.
struct Edges {
  double left = 0.0, right = 0.0;
};

Edges measure(const GroundIndex& index, const Vec3& p, const Vec2& d, double max_half) {
  const double h = std::atan2(d.y(), d.x());
  return {road_run_length(index, p, h + 0.5 * units::kPi, 0.1, max_half) + 0.05,
          road_run_length(index, p, h - 0.5 * units::kPi, 0.1, max_half) + 0.05};
}

// The section whose centre lies `offset` [m] to the left of p (along n, d turned left), `width` wide, with its
// centre on the ground and its banking from the heights a little inside each edge.
Section make_section(const GroundIndex& index, const Vec3& p, const Vec2& d, const Edges& e, double offset,
                     double width) {
  const Vec2 n(-d.y(), d.x());
  Section s;
  s.width = width;
  s.left = std::min(e.left - offset, width);
  s.right = std::min(e.right + offset, width);
  const Vec2 c = p.head<2>() + offset * n;
  s.centre = Vec3(c.x(), c.y(), p.z());
  road_at(index, s.centre, &s.centre);
  const double half = std::max(0.0, 0.5 * width - 0.5);
  Vec3 l = s.centre, r = s.centre;
  l.head<2>() += half * n, r.head<2>() -= half * n;
  if (half > 0.5 && road_at(index, l, &l) && road_at(index, r, &r)) s.banking = std::atan2(l.z() - r.z(), 2.0 * half);
  return s;
}

// The second pass's junction rule. A section more than a tenth wider than the road's usual width `expected` is a
// junction (a pit lane alongside, a fork, a crossing, a paddock) when one edge moved away and the other stayed:
// the centre then keeps its distance from the edge that stayed. Which edge stayed is judged over the last few
// steps, not one (a pit-lane taper moves its edge ~0.3 m a step, no more than three times the edges' 0.1 m
// resolution), and the choice holds until the road is its usual width again. Both edges moving out alike (curbs on
// both sides, a wider grid) is a wider road: centred.
class JunctionRule {
 public:
  /// [m] wider than the usual width by more than this is a junction or a widening. Small, so that the centre has
  /// not yet drifted when the rule starts judging (a centre that drifts with a taper turns the direction with it,
  /// and both edges then seem to move alike): four times the edges' 0.1 m resolution.
  static constexpr double kWidthTolerance = 0.4;
  explicit JunctionRule(double expected) : expected_(expected) {}
  /// The centre's offset from p [m, along n] and the section's width for edges e measured at p, given the last
  /// section; `lateral` [m] is p's distance left of the last centre (the direction turns as the line does).
  std::pair<double, double> place(const Edges& e, const Section& prev, double lateral) {
    const double width = e.left + e.right, centred = 0.5 * (e.left - e.right);
    // How far each edge moved outward since the last section, on the ground (not relative to the moving centre).
    const double dl = e.left + lateral - prev.left, dr = e.right - lateral - prev.right;
    moved_left_ = 0.6 * moved_left_ + std::abs(dl);  // about the last three steps' movement of each edge
    moved_right_ = 0.6 * moved_right_ + std::abs(dr);
    if (width <= expected_ + kWidthTolerance) {
      held_ = 0;
      return {centred, width};
    }
    if (held_ == 0) {
      const double lo = std::min(moved_left_, moved_right_), hi = std::max(moved_left_, moved_right_);
      if (lo >= 0.5 * hi) return {centred, width};  // both moved: a wider road
      held_ = moved_left_ < moved_right_ ? 1 : -1;
    }
    // The held edge keeps its distance from the centre.
    const double offset = held_ > 0 ? e.left - prev.left : prev.right - e.right;
    return {offset, prev.left + prev.right};
  }

 private:
  double expected_;
  double moved_left_ = 0.0, moved_right_ = 0.0;
  int held_ = 0;  ///< +1: the left edge is followed, -1: the right one, 0: none (centred)
};

// Follows the road from p along d. expected <= 0: the first pass, whose running width adapts and whose junction
// test is a jump to junction_ratio times it.
Centerline follow(const GroundIndex& index, const Vec3& p, Vec2 d, const CenterlineSearch& search, double expected) {
  Edges e = measure(index, p, d, search.max_half_width);
  Section s = make_section(index, p, d, e, 0.5 * (e.left - e.right), e.left + e.right);
  JunctionRule junction(expected);
  Centerline c;
  c.points.push_back(s.centre);
  c.width.push_back(s.width);
  c.banking.push_back(s.banking);
  double running = expected > 0.0 ? expected : s.width, travelled = 0.0;
  int open_steps = 0;
  const Vec2 d0 = d;
  while (travelled < search.max_length) {
    const Vec3 last = c.points.back();
    Vec3 q = last;
    q.head<2>() += search.step * d;
    Vec3 on;
    if (!road_at(index, q, &on)) {
      // The predicted point left the road (a tight turn for the step): the nearest road across the direction.
      bool found = false;
      const Vec2 n(-d.y(), d.x());
      for (double off = 0.25; off <= 0.5 * running + 1.0 && !found; off += 0.25)
        for (const double sgn : {1.0, -1.0}) {
          Vec3 t = q;
          t.head<2>() += sgn * off * n;
          if (!found && road_at(index, t, &on)) found = true;
        }
      if (!found) break;  // the road ends
    }
    const Section before = s;
    e = measure(index, on, d, search.max_half_width);
    // No edge either side for 50 m: an open paved area (a car park, an airfield, a test pad), not a road to
    // follow; the line ends here.
    open_steps = e.left >= search.max_half_width && e.right >= search.max_half_width ? open_steps + 1 : 0;
    if (open_steps * search.step > 50.0) break;
    const double lateral = (on - before.centre).head<2>().dot(Vec2(-d.y(), d.x()));
    const auto [offset, width] = expected > 0.0 ? junction.place(e, before, lateral)
                                                : std::pair{0.5 * (e.left - e.right), e.left + e.right};
    s = make_section(index, on, d, e, offset, width);
    if (expected <= 0.0) {
      if (s.width > search.junction_ratio * running) {
        s.centre = on, s.width = running, s.left = before.left, s.right = before.right;
      } else {
        running += 0.2 * (s.width - running);
      }
    }
    const Vec2 step = s.centre.head<2>() - last.head<2>();
    if (step.norm() < 0.25 * search.step) break;  // no progress
    travelled += step.norm();
    // The direction: along the chord over the last ~4 steps (smooths the edges' 0.1 m resolution).
    const Vec3& back = c.points[c.points.size() >= 4 ? c.points.size() - 4 : 0];
    const Vec2 chord = s.centre.head<2>() - back.head<2>();
    d = chord.norm() > 1e-6 ? Vec2(chord.normalized()) : Vec2(step.normalized());
    // Closed: back at the start, going the same way, after more than a few widths of travel.
    if (travelled > 10.0 * running &&
        (s.centre - c.points.front()).head<2>().norm() < std::max(1.5 * search.step, 0.5 * running) && d.dot(d0) > 0.5) {
      c.closed = true;
      break;
    }
    c.points.push_back(s.centre);
    c.width.push_back(s.width);
    c.banking.push_back(s.banking);
  }
  return c;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// Smoothing (two passes of a 1-2-1 average; an open line's ends stay) and curvature.
void finish(Centerline& c, double step) {
  const size_t n = c.points.size();
  for (int pass = 0; pass < 2 && n >= 5; ++pass) {
    std::vector<Vec3> sm = c.points;
    for (size_t i = 0; i < n; ++i) {
      if (!c.closed && (i == 0 || i + 1 == n)) continue;
      sm[i] = (c.points[(i + n - 1) % n] + 2.0 * c.points[i] + c.points[(i + 1) % n]) / 4.0;
    }
    c.points = std::move(sm);
  }
  // Curvature: the Menger curvature of each point and the points ~10 m either side (a short stencil would turn the
  // edges' 0.1 m resolution into curvature noise), signed by the turn.
  c.curvature.assign(n, 0.0);
  const size_t k = std::max<size_t>(1, static_cast<size_t>(std::lround(10.0 / step)));
  for (size_t i = 0; i < n && n > 2 * k; ++i) {
    if (!c.closed && (i < k || i + k >= n)) continue;
    const Vec2 a = c.points[(i + n - k) % n].head<2>(), b = c.points[i].head<2>(), e = c.points[(i + k) % n].head<2>();
    const Vec2 u = b - a, v = e - b;
    const double cross = u.x() * v.y() - u.y() * v.x(), den = u.norm() * v.norm() * (e - a).norm();
    c.curvature[i] = den > 1e-12 ? 2.0 * cross / den : 0.0;
  }
}

}  // namespace

double Centerline::length() const {
  double l = 0.0;
  for (size_t i = 1; i < points.size(); ++i) l += (points[i] - points[i - 1]).norm();
  if (closed && points.size() > 2) l += (points.front() - points.back()).norm();
  return l;
}

std::optional<Centerline> extract_centerline(const GroundIndex& index, const Vec3& start, double heading,
                                             const CenterlineSearch& search) {
  Vec3 p;
  if (!road_at(index, start, &p)) return std::nullopt;
  const Vec2 d(std::cos(heading), std::sin(heading));
  // First pass: the road's course and its usual (median) width. The start may itself lie in a junction (a spawn
  // on a main straight with the pit lane alongside), so the second pass starts where the road has that width
  // for 10 points either way and follows the edge that keeps it through junctions.
  Centerline first = follow(index, p, d, search, 0.0);
  const size_t n = first.points.size();
  if (n < 30) {
    finish(first, search.step);
    return first;
  }
  const double w = median(first.width);
  size_t from = 0;
  for (size_t i = 0; i < n; ++i) {
    bool steady = true;
    for (size_t j = 0; j <= 20 && steady; ++j) {
      const size_t k = first.closed ? (i + n - 10 + j) % n : std::clamp<size_t>(i + j, 10, n - 1) - 10;
      steady = std::abs(first.width[k] - w) < 0.05 * w;
    }
    if (steady) {
      from = i;
      break;
    }
  }
  const size_t next = std::min(from + 1, n - 1);
  const Vec2 dir = (first.points[next] - first.points[from]).head<2>().normalized();
  Centerline second = follow(index, first.points[from], dir, search, w);
  if (second.closed != first.closed || second.points.size() < n / 2) {
    finish(first, search.step);
    return first;
  }
  // A closed line starts at the point nearest the start asked for.
  if (second.closed) {
    size_t near = 0;
    for (size_t i = 1; i < second.points.size(); ++i)
      if ((second.points[i] - p).squaredNorm() < (second.points[near] - p).squaredNorm()) near = i;
    std::rotate(second.points.begin(), second.points.begin() + near, second.points.end());
    std::rotate(second.width.begin(), second.width.begin() + near, second.width.end());
    std::rotate(second.banking.begin(), second.banking.begin() + near, second.banking.end());
  }
  finish(second, search.step);
  return second;
}

}  // namespace apex
