// Apex Park layout: the segment list, the exact closing solve, and elevation/bank profiles.
#include "layout.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace trackgen {
namespace {

Segment straight(double length, int solve = 0) {
  Segment s;
  s.length = length;
  s.solve = solve;
  return s;
}

Segment arc(const char* name, double radius, double angle_deg, bool gravel = false, double bank_deg = 0) {
  Segment s;
  s.name = name;
  s.radius = radius;
  s.angle = rad(angle_deg);
  s.length = radius * std::abs(s.angle);
  s.gravel_outside = gravel;
  s.bank_deg = bank_deg;
  return s;
}

// End point of the turtle walk from `start` (heading 0) with the current segment lengths.
V2 walk(std::vector<Segment>& segs, V2 start) {
  V2 p = start;
  double h = 0, s = 0;
  for (Segment& g : segs) {
    g.start = p;
    g.heading = h;
    g.s0 = s;
    if (g.radius == 0) {
      p = p + g.length * V2{std::cos(h), std::sin(h)};
    } else {
      const double sg = g.angle > 0 ? 1.0 : -1.0;
      const V2 c = p + sg * g.radius * V2{-std::sin(h), std::cos(h)};
      h += g.angle;
      p = c + sg * g.radius * V2{std::sin(h), -std::cos(h)};
    }
    s += g.length;
  }
  return p;
}

}  // namespace

Layout Layout::apex_park() {
  Layout L;
  // Counter-clockwise lap; the turns sum to exactly +360 degrees. Solved straights: 1 = main straight
  // (heading 0), 2 = back straight (heading 210 degrees): non-parallel, so the closure is a regular 2x2 solve.
  L.segs_ = {
      straight(0, 1),                                  // main / pit straight, eastwards
      arc("T1", 40, 90, true),                         // slow left at the end of the main straight
      straight(150),
      arc("T2", 45, -40),                              // chicane, right ...
      straight(25),
      arc("T3", 45, 40),                               // ... left
      straight(200),
      arc("T4", 110, 90, false, 9.0),                  // banked left on the crest of the hill
      straight(250),
      arc("T5", 250, 30),                              // fast sweeper
      straight(0, 2),                                  // back straight, downhill
      arc("T6", 80, -45),                              // medium right ...
      straight(60),
      arc("T7", 60, 45),                               // ... medium left
      straight(120),
      arc("T8", 18, 150, true),                        // hairpin onto the main straight
  };
  double turn = 0;
  for (const Segment& g : L.segs_) turn += g.angle;
  if (std::abs(turn - 2 * kPi) > 1e-12) throw std::runtime_error("layout: turns do not sum to 360 degrees");

  // The gate is 420 m into the main straight; put it at the world origin.
  const V2 start{-420.0, 0.0};
  auto set = [&](int which, double v) {
    for (Segment& g : L.segs_)
      if (g.solve == which) g.length = v;
  };
  // End point is affine in the two solved lengths: e = e0 + a * dA + b * dB.
  set(1, 0), set(2, 0);
  const V2 e0 = walk(L.segs_, start) - start;
  set(1, 1);
  const V2 da = walk(L.segs_, start) - start - e0;
  set(1, 0), set(2, 1);
  const V2 db = walk(L.segs_, start) - start - e0;
  const double det = cross(da, db);
  const double a = cross(db, e0) / det;   // solves a*da + b*db = -e0 (Cramer)
  const double b = cross(e0, da) / det;
  if (!(a > 1000 && b > 100)) throw std::runtime_error("layout: closing straights came out too short");
  set(1, a), set(2, b);
  const V2 end = walk(L.segs_, start);
  if (trackgen::length(end - start) > 1e-9) throw std::runtime_error("layout: loop does not close");
  L.length_ = L.segs_.back().s0 + L.segs_.back().length;
  L.gate_s_ = 420.0;

  auto seg_s = [&](const char* name) {
    for (const Segment& g : L.segs_)
      if (g.name == name) return g.s0;
    throw std::runtime_error("layout: no segment " + std::string(name));
  };
  auto seg_end = [&](const char* name) {
    for (const Segment& g : L.segs_)
      if (g.name == name) return g.s0 + g.length;
    throw std::runtime_error("layout: no segment " + std::string(name));
  };
  // Sector gates: mid-way along the straight T3 -> T4, and mid-way along the back straight.
  L.sector_s_ = {0.5 * (seg_end("T3") + seg_s("T4")), 0.5 * (seg_end("T5") + seg_s("T6"))};

  // Elevation keys (s, z): flat main straight at z = 0, a climb through T1-T3 to a 12 m crest carrying the banked
  // T4, a long descent down the back straight, a dip of 1.5 m at T7/T8. Between keys z follows a quintic
  // smootherstep (zero slope and zero vertical curvature at the keys), so grade and vertical curvature are
  // continuous (no step in vertical acceleration) and the grade is at most 1.875 * dz / ds.
  L.elevation_keys_ = {{100.0, 0.0},
                       {seg_s("T1") - 150.0, 0.0},
                       {seg_end("T1") + 10.0, 1.0},
                       {seg_s("T4") - 80.0, 12.0},
                       {seg_end("T4") + 250.0, 12.0},
                       {seg_s("T6"), 1.0},
                       {seg_end("T7") + 70.0, -1.5}};
  for (std::size_t i = 1; i < L.elevation_keys_.size(); ++i)
    if (!(L.elevation_keys_[i].first > L.elevation_keys_[i - 1].first))
      throw std::runtime_error("layout: elevation keys out of order");
  return L;
}

double Layout::wrap(double s) const {
  s = std::fmod(s, length_);
  if (s < 0) s += length_;
  return s;
}

const Segment& Layout::segment_at(double s) const {
  s = wrap(s);
  auto it = std::upper_bound(segs_.begin(), segs_.end(), s, [](double v, const Segment& g) { return v < g.s0; });
  return *(it - 1);
}

V2 Layout::point(double s) const {
  const Segment& g = segment_at(s);
  const double u = wrap(s) - g.s0;
  const double h = g.heading;
  if (g.radius == 0) return g.start + u * V2{std::cos(h), std::sin(h)};
  const double sg = g.angle > 0 ? 1.0 : -1.0;
  const V2 c = g.start + sg * g.radius * V2{-std::sin(h), std::cos(h)};
  const double phi = h + sg * u / g.radius;
  return c + sg * g.radius * V2{std::sin(phi), -std::cos(phi)};
}

double Layout::heading(double s) const {
  const Segment& g = segment_at(s);
  if (g.radius == 0) return g.heading;
  const double sg = g.angle > 0 ? 1.0 : -1.0;
  return g.heading + sg * (wrap(s) - g.s0) / g.radius;
}

double Layout::curvature(double s) const {
  const Segment& g = segment_at(s);
  if (g.radius == 0) return 0.0;
  return (g.angle > 0 ? 1.0 : -1.0) / g.radius;
}

namespace {
// Cyclic key interval containing s: returns (s0, z0, s1, z1) with s0 <= s' < s1 for the shifted s'.
struct KeySpan {
  double s0, z0, s1, z1, s;
};
KeySpan key_span(const std::vector<std::pair<double, double>>& keys, double s, double length) {
  const std::size_t n = keys.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double a = keys[i].first;
    const double b = i + 1 < n ? keys[i + 1].first : keys[0].first + length;
    for (double shift : {0.0, length}) {
      const double x = s + shift;
      if (x >= a && x < b) return {a, keys[i].second, b, keys[(i + 1) % n].second, x};
    }
  }
  std::abort();
}
}  // namespace

double Layout::elevation(double s) const {
  const KeySpan k = key_span(elevation_keys_, wrap(s), length_);
  return k.z0 + (k.z1 - k.z0) * smootherstep(k.s0, k.s1, k.s);
}

double Layout::grade(double s) const {
  const KeySpan k = key_span(elevation_keys_, wrap(s), length_);
  return (k.z1 - k.z0) * smootherstep_slope(k.s0, k.s1, k.s);
}

double Layout::bank(double s) const {
  // Bank ramps in and out over 40 m centred on the arc ends (C2 smootherstep: roll rate continuous).
  double b = 0;
  for (const Segment& g : segs_) {
    if (g.bank_deg == 0) continue;
    const double a = g.s0, e = g.s0 + g.length;
    for (double shift : {-length_, 0.0, length_}) {
      const double x = wrap(s) + shift;
      const double f = smootherstep(a - 20, a + 20, x) * (1.0 - smootherstep(e - 20, e + 20, x));
      b += (g.angle > 0 ? 1.0 : -1.0) * rad(g.bank_deg) * f;
    }
  }
  return b;
}

std::vector<double> Layout::stations(std::vector<double> forced) const {
  std::vector<double> cuts;
  for (const Segment& g : segs_) cuts.push_back(g.s0);
  for (double f : forced) cuts.push_back(wrap(f));
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end(), [](double x, double y) { return std::abs(x - y) < 1e-6; }),
             cuts.end());
  std::vector<double> out;
  for (std::size_t i = 0; i < cuts.size(); ++i) {
    const double a = cuts[i];
    const double b = i + 1 < cuts.size() ? cuts[i + 1] : length_;
    const Segment& g = segment_at(0.5 * (a + b));
    // 2 m on straights and gentle arcs; at most 3 degrees of heading per step on tight arcs (hairpin: 0.94 m).
    const double step = g.radius == 0 ? 2.0 : std::min(2.0, g.radius * rad(3.0));
    const int n = std::max(1, static_cast<int>(std::ceil((b - a) / step - 1e-9)));
    for (int k = 0; k < n; ++k) out.push_back(a + (b - a) * k / n);
  }
  return out;
}

}  // namespace trackgen
