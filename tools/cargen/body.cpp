// The body: a loft of rounded (superellipse) sections along x with a sloped nose, wheel arches cut into the
// sides and a fastback greenhouse lofted on top, closed by caps that carry the head- and taillights.
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include "car.h"

namespace cargen {
namespace {

using trackgen::Mesh;
using trackgen::V2;
using trackgen::V3;

// Piecewise-linear profile through (x, value) knots (x ascending), smoothed with a cosine ease between knots.
double profile(std::initializer_list<V2> knots, double x) {
  const V2* k = knots.begin();
  const std::size_t n = knots.size();
  if (x <= k[0].x) return k[0].y;
  for (std::size_t i = 1; i < n; ++i)
    if (x <= k[i].x) {
      const double t = (x - k[i - 1].x) / (k[i].x - k[i - 1].x);
      const double e = 0.5 - 0.5 * std::cos(trackgen::kPi * t);
      return k[i - 1].y + e * (k[i].y - k[i - 1].y);
    }
  return k[n - 1].y;
}

double spow(double v, double e) { return (v < 0 ? -1.0 : 1.0) * std::pow(std::abs(v), e); }

// Adds the quad a b c d with the winding whose normal points along `out` (a rough outward direction).
void quad_out(Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d, V3 out, const char* what) {
  // Winding from the quad's mean normal (cross of the diagonals); each triangle is then checked against its own
  // normal, since a warped quad's halves may differ by more than the facing check's 60 degrees.
  if (dot(cross(m.pos[c] - m.pos[a], m.pos[d] - m.pos[b]), out) < 0) std::swap(b, d);
  for (auto [p, q, r] : {std::array<std::uint32_t, 3>{a, b, c}, std::array<std::uint32_t, 3>{a, c, d}}) {
    const V3 n = cross(m.pos[q] - m.pos[p], m.pos[r] - m.pos[p]);
    if (length(n) > 0) m.tri(p, q, r, n, what);
  }
}

struct Section {
  double x, half_width, z_bottom, z_top, exponent;
};

// Lofts rings of `ring` points per section; `shape` may move a ring point (wheel arches). Caps both ends.
void loft(Mesh& m, const std::vector<Section>& sections, int ring,
          const std::function<V3(const Section&, V3)>& shape, const char* what) {
  std::vector<std::vector<std::uint32_t>> idx;
  for (const Section& s : sections) {
    std::vector<std::uint32_t> r;
    const double zc = 0.5 * (s.z_top + s.z_bottom), hh = 0.5 * (s.z_top - s.z_bottom);
    for (int j = 0; j < ring; ++j) {
      const double th = 2 * trackgen::kPi * j / ring;
      V3 p{s.x, s.half_width * spow(std::cos(th), 2.0 / s.exponent), zc + hh * spow(std::sin(th), 2.0 / s.exponent)};
      p = shape(s, p);
      r.push_back(m.vertex(p, {p.x * 0.5, (th / (2 * trackgen::kPi)) * 2.0}));
    }
    idx.push_back(r);
  }
  for (std::size_t i = 0; i + 1 < sections.size(); ++i)
    for (int j = 0; j < ring; ++j) {
      const int k = (j + 1) % ring;
      const V3 mid = 0.25 * (m.pos[idx[i][j]] + m.pos[idx[i][k]] + m.pos[idx[i + 1][j]] + m.pos[idx[i + 1][k]]);
      const double zc = 0.5 * (sections[i].z_top + sections[i].z_bottom);
      quad_out(m, idx[i][j], idx[i][k], idx[i + 1][k], idx[i + 1][j], V3{0, mid.y, mid.z - zc}, what);
    }
  for (int end = 0; end < 2; ++end) {
    const std::size_t i = end ? sections.size() - 1 : 0;
    const Section& s = sections[i];
    const V3 c{s.x, 0, 0.5 * (s.z_top + s.z_bottom)};
    const V3 out{end ? 1.0 : -1.0, 0, 0};
    std::vector<std::uint32_t> cap;  // own vertices: a sharp edge between the cap and the skin
    for (int j = 0; j < ring; ++j) cap.push_back(m.vertex(m.pos[idx[i][j]], {m.pos[idx[i][j]].y, m.pos[idx[i][j]].z}));
    const std::uint32_t ci = m.vertex(c, {0, c.z});
    for (int j = 0; j < ring; ++j) {
      const std::uint32_t a = cap[j], b = cap[(j + 1) % ring];
      V3 n = cross(m.pos[a] - m.pos[ci], m.pos[b] - m.pos[ci]);
      if (dot(n, out) >= 0) m.tri(ci, a, b, out, what);
      else m.tri(ci, b, a, out, what);
    }
  }
}

// A flat rectangle facing +x or -x at x, centred (y, z), for the lights on the caps.
void lamp(Mesh& m, double x, double y, double z, double hw, double hh, double dir) {
  const std::uint32_t a = m.vertex({x, y - hw, z - hh}, {0, 0}), b = m.vertex({x, y + hw, z - hh}, {1, 0});
  const std::uint32_t c = m.vertex({x, y + hw, z + hh}, {1, 1}), d = m.vertex({x, y - hw, z + hh}, {0, 1});
  quad_out(m, a, b, c, d, {dir, 0, 0}, "lamp");
}

}  // namespace

trackgen::Scene make_body() {
  trackgen::Scene scene;
  scene.meshes = {Mesh("paint"), Mesh("glass"), Mesh("trim"), Mesh("headlight"), Mesh("taillight")};
  const double tail = -2.30, nose = 2.27, xf = 0.5 * kWheelbase, xr = -0.5 * kWheelbase;

  std::vector<Section> body;
  const int ns = 72;
  for (int i = 0; i <= ns; ++i) {
    const double x = tail + (nose - tail) * i / ns;
    // Fender bulges over both axles on the Coke-bottle waist.
    const double bulge = 0.035 * (std::exp(-std::pow((x - xf) / 0.45, 2)) + std::exp(-std::pow((x - xr) / 0.45, 2)));
    const double w = profile({{tail, 0.84}, {tail + 0.35, 0.9}, {-0.4, 0.9}, {1.6, 0.9}, {nose - 0.25, 0.84},
                              {nose, 0.70}}, x) + bulge;
    const double zb = profile({{tail, 0.34}, {tail + 0.5, 0.18}, {nose - 0.6, 0.17}, {nose, 0.24}}, x);
    const double zt = profile({{tail, 0.90}, {tail + 0.4, 0.96}, {-1.2, 0.92}, {-0.3, 0.87}, {0.8, 0.84},
                               {1.9, 0.66}, {nose, 0.50}}, x);
    body.push_back({x, w, zb, zt, 5.0});
  }
  const double arch_r = kWheelRadius + 0.05;
  auto arches = [&](const Section& s, V3 p) {
    for (double xa : {xf, xr}) {
      const double dx = p.x - xa;
      if (std::abs(dx) >= arch_r || std::abs(p.y) < 0.6 * s.half_width) continue;
      const double top = kWheelRadius + std::sqrt(arch_r * arch_r - dx * dx);
      const double zmid = 0.5 * (s.z_top + s.z_bottom);
      if (p.z < top && p.z < zmid + 0.15) p.z = std::min(top, zmid + 0.15);
    }
    return p;
  };
  loft(scene["paint"], body, 56, arches, "body");

  std::vector<Section> cabin;
  const double c0 = -1.45, c1 = 0.78;
  for (int i = 0; i <= 40; ++i) {
    const double x = c0 + (c1 - c0) * i / 40;
    const double zt = profile({{c0, 0.90}, {-0.95, 1.08}, {-0.45, 1.20}, {0.0, 1.21}, {c1, 0.86}}, x);
    const double w = profile({{c0, 0.55}, {-0.8, 0.72}, {0.3, 0.74}, {c1, 0.70}}, x);
    cabin.push_back({x, w, 0.62, zt, 3.2});
  }
  loft(scene["glass"], cabin, 40, [](const Section&, V3 p) { return p; }, "cabin");

  for (double side : {-1.0, 1.0}) {
    lamp(scene["headlight"], nose + 0.004, side * 0.5, 0.40, 0.13, 0.04, 1.0);
    lamp(scene["taillight"], tail - 0.004, side * 0.33, 0.72, 0.09, 0.06, -1.0);
    lamp(scene["taillight"], tail - 0.004, side * 0.60, 0.72, 0.09, 0.06, -1.0);
    lamp(scene["trim"], tail - 0.003, side * 0.45, 0.42, 0.3, 0.06, -1.0);  // diffuser / exhaust panel
  }
  return scene;
}

}  // namespace cargen
