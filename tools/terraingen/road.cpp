#include "road.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace terraingen {

using trackgen::V2;
using trackgen::V3;

V2 Road::direction(std::size_t i) const {
  const std::size_t a = i == 0 ? 0 : i - 1, b = std::min(i + 1, c.size() - 1);
  const V2 d = c[b] - c[a];
  return (1.0 / trackgen::length(d)) * d;
}

namespace {

V2 spiral(double t) {
  // 0.8 turns counter-clockwise from due south of the summit, the radius closing from 600 m to 170 m with a
  // 55 m wave on it (four and a half bends each way): about 2.1 km climbing ~140 m.
  const double theta = -0.5 * trackgen::kPi + 1.6 * trackgen::kPi * t;
  const double r = 600.0 - 430.0 * t + 55.0 * std::sin(9.0 * trackgen::kPi * t);
  return {r * std::cos(theta), r * std::sin(theta)};
}

std::vector<double> moving_average(const std::vector<double>& v, int half) {
  std::vector<double> out(v.size());
  const int n = static_cast<int>(v.size());
  for (int i = 0; i < n; ++i) {
    double sum = 0;
    int k = 0;
    for (int j = std::max(0, i - half); j <= std::min(n - 1, i + half); ++j) sum += v[j], ++k;
    out[i] = sum / k;
  }
  return out;
}

}  // namespace

Road plan_road() {
  Road r;
  // Resampled every metre of arc length from a fine parameter sweep.
  constexpr int kFine = 200000;
  V2 prev = spiral(0.0);
  r.c.push_back(prev);
  double since = 0.0;
  for (int k = 1; k <= kFine; ++k) {
    const V2 p = spiral(static_cast<double>(k) / kFine);
    double seg = trackgen::length(p - prev);
    while (since + seg >= 1.0) {
      const double f = (1.0 - since) / seg;
      prev = prev + f * (p - prev);
      r.c.push_back(prev);
      seg = trackgen::length(p - prev);
      since = 0.0;
    }
    since += seg;
    prev = p;
  }
  // Elevation: the natural ground along the line, averaged over +-60 m twice; then three rounds of holding the
  // grades within 12 % and averaging over +-30 m, which rounds the kinks the grade limit leaves (a kink of
  // 7 % grade over a few metres threw the car off its wheels over a crest at 125 km/h). Crests and dips keep a
  // radius of 400 m or more (vertical_radius).
  std::vector<double> z(r.c.size());
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = natural_height(r.c[i].x, r.c[i].y);
  z = moving_average(moving_average(z, 60), 60);
  constexpr double kGrade = 0.12;
  for (int round = 0; round < 3; ++round) {
    for (std::size_t i = 1; i < z.size(); ++i) z[i] = std::clamp(z[i], z[i - 1] - kGrade, z[i - 1] + kGrade);
    for (std::size_t i = z.size() - 1; i-- > 0;) z[i] = std::clamp(z[i], z[i + 1] - kGrade, z[i + 1] + kGrade);
    z = moving_average(z, 30);
  }
  r.z = z;
  return r;
}

double min_radius(const Road& r) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 10; i + 10 < r.c.size(); ++i) {
    const V2 a = r.c[i - 10], b = r.c[i], c = r.c[i + 10];
    const double area2 = std::abs(trackgen::cross(b - a, c - a));
    if (area2 < 1e-12) continue;
    best = std::min(best, trackgen::length(b - a) * trackgen::length(c - b) * trackgen::length(c - a) / (2 * area2));
  }
  return best;
}

double vertical_radius(const Road& r) {
  double k = 0;  // largest |d(grade)/ds| over 10 m either side [1/m]
  for (std::size_t i = 10; i + 10 < r.z.size(); ++i)
    k = std::max(k, std::abs((r.z[i + 10] - r.z[i]) / 10.0 - (r.z[i] - r.z[i - 10]) / 10.0) / 10.0);
  return k > 0 ? 1.0 / k : std::numeric_limits<double>::infinity();
}

double max_grade(const Road& r) {
  double g = 0;
  for (std::size_t i = 1; i < r.z.size(); ++i) g = std::max(g, std::abs(r.z[i] - r.z[i - 1]));
  return g;  // per metre
}

void carve(const Road& r, Grid& g) {
  const double flat = r.half_width + r.shoulder + 2.0, blend = 16.0;
  const double reach = flat + blend;
  std::vector<double> dist(g.z.size(), std::numeric_limits<double>::infinity()), zr(g.z.size(), 0.0);
  const int span = static_cast<int>(std::ceil(reach / g.cell)) + 1;
  for (std::size_t i = 0; i < r.c.size(); ++i) {
    const int c0 = static_cast<int>(std::lround(r.c[i].x / g.cell + 0.5 * (g.samples - 1)));
    const int r0 = static_cast<int>(std::lround(0.5 * (g.samples - 1) - r.c[i].y / g.cell));
    for (int row = std::max(0, r0 - span); row <= std::min(g.samples - 1, r0 + span); ++row)
      for (int col = std::max(0, c0 - span); col <= std::min(g.samples - 1, c0 + span); ++col) {
        const double d = trackgen::length(V2{g.x(col), g.y(row)} - r.c[i]);
        const std::size_t k = static_cast<std::size_t>(row) * g.samples + col;
        if (d < dist[k]) dist[k] = d, zr[k] = r.z[i];
      }
  }
  for (std::size_t k = 0; k < g.z.size(); ++k) {
    if (dist[k] >= reach) continue;
    const double under = zr[k] - r.below;
    g.z[k] = under + trackgen::smootherstep(flat, reach, dist[k]) * (g.z[k] - under);
  }
}

void add_road_mesh(const Road& r, trackgen::Scene& scene) {
  trackgen::Mesh& asphalt = scene["asphalt"];
  trackgen::Mesh& gravel = scene["gravel"];
  const double hw = r.half_width, out = hw + r.shoulder;
  // Cross-sections every 2 m: shoulder edge, road edge, quarter, centre, quarter, road edge, shoulder edge
  // (left to right); the road is level across.
  const double offsets[7] = {out, hw, 0.5 * hw, 0.0, -0.5 * hw, -hw, -out};
  std::vector<std::uint32_t> prev_a, prev_g;
  for (std::size_t i = 0; i < r.c.size(); i += 2) {
    const V2 d = r.direction(i), left{-d.y, d.x};
    const double s = static_cast<double>(i);
    std::vector<std::uint32_t> va, vg;
    for (int k = 0; k < 7; ++k) {
      const double o = offsets[k];
      const bool shoulder = k == 0 || k == 6;
      const V3 p = trackgen::lift(r.c[i] + o * left, r.z[i] - (shoulder ? r.shoulder_drop : 0.0));
      const V2 uv{o / 4.0, s / 4.0};
      if (k >= 1 && k <= 5) va.push_back(asphalt.vertex(p, uv));
      if (k <= 1 || k >= 5) vg.push_back(gravel.vertex(p, uv));
    }
    if (!prev_a.empty()) {
      // Counter-clockwise seen from above: previous left, previous right, this right, this left.
      for (int k = 0; k + 1 < 5; ++k)
        asphalt.quad(prev_a[k], prev_a[k + 1], va[k + 1], va[k], trackgen::kUp, "road");
      gravel.quad(prev_g[0], prev_g[1], vg[1], vg[0], trackgen::kUp, "left shoulder");
      gravel.quad(prev_g[2], prev_g[3], vg[3], vg[2], trackgen::kUp, "right shoulder");
    }
    prev_a = va, prev_g = vg;
  }
}

}  // namespace terraingen
