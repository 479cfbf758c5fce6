// The wheel: a lathed tire with rounded shoulders, a five-spoke rim face on the outer (+y) side over a dark
// recessed disc, and a closed inner side. Spin axis +y, origin at the wheel centre.
#include <array>
#include <cmath>

#include "car.h"

namespace cargen {
namespace {

using trackgen::Mesh;
using trackgen::V2;
using trackgen::V3;

constexpr int kSeg = 40;

V3 at(double r, double y, double phi) { return {r * std::cos(phi), y, r * std::sin(phi)}; }

void quad_out(Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d, V3 out, const char* what) {
  // Winding from the quad's mean normal (cross of the diagonals); each triangle is then checked against its own
  // normal, since a warped quad's halves may differ by more than the facing check's 60 degrees.
  if (dot(cross(m.pos[c] - m.pos[a], m.pos[d] - m.pos[b]), out) < 0) std::swap(b, d);
  for (auto [p, q, r] : {std::array<std::uint32_t, 3>{a, b, c}, std::array<std::uint32_t, 3>{a, c, d}}) {
    const V3 n = cross(m.pos[q] - m.pos[p], m.pos[r] - m.pos[p]);
    if (length(n) > 0) m.tri(p, q, r, n, what);
  }
}

// Lathes a (r, y) profile around the y axis; the outward hint is radial or along y, whichever the segment faces.
void lathe(Mesh& m, const std::vector<V2>& prof, double hint_sign) {
  std::vector<std::vector<std::uint32_t>> ring(prof.size());
  for (std::size_t i = 0; i < prof.size(); ++i)
    for (int k = 0; k <= kSeg; ++k) {
      const double phi = 2 * trackgen::kPi * k / kSeg;
      ring[i].push_back(m.vertex(at(prof[i].x, prof[i].y, phi), {6.0 * k / kSeg, prof[i].y * 4 + prof[i].x}));
    }
  for (std::size_t i = 0; i + 1 < prof.size(); ++i)
    for (int k = 0; k < kSeg; ++k) {
      const double phi = 2 * trackgen::kPi * (k + 0.5) / kSeg;
      const double dr = prof[i + 1].x - prof[i].x, dy = prof[i + 1].y - prof[i].y;
      // Normal of the profile segment in (r, y), turned outward by hint_sign.
      const V3 out = hint_sign * (dy * V3{std::cos(phi), 0, std::sin(phi)} + (-dr) * V3{0, 1, 0});
      quad_out(m, ring[i][k], ring[i][k + 1], ring[i + 1][k + 1], ring[i + 1][k], out, "wheel");
    }
}

void disc(Mesh& m, double r0, double r1, double y, double dir) {
  lathe(m, {{r0, y}, {r1, y}}, 1.0);
  (void)dir;
}

}  // namespace

trackgen::Scene make_wheel() {
  trackgen::Scene scene;
  scene.meshes = {Mesh("rubber"), Mesh("rim"), Mesh("trim")};
  const double R = kWheelRadius, h = 0.5 * kWheelWidth, rim = 0.229;  // 18 in rim: 0.2286 m radius
  // Tire from the inner bead over the tread to the outer bead; the profile's left normal points outward.
  lathe(scene["rubber"], {{rim, -h + 0.01}, {R - 0.03, -h}, {R - 0.006, -h + 0.02}, {R, -h + 0.05}, {R, h - 0.05},
                          {R - 0.006, h - 0.02}, {R - 0.03, h}, {rim, h - 0.01}}, 1.0);
  // Rim lip (bright), recessed dark disc behind the spokes, inner closing disc.
  lathe(scene["rim"], {{rim, h - 0.01}, {rim - 0.018, h - 0.005}}, 1.0);
  lathe(scene["rim"], {{rim - 0.018, h - 0.005}, {rim - 0.02, h - 0.09}}, 1.0);
  disc(scene["trim"], rim - 0.02, 0.0, h - 0.09, 1.0);
  lathe(scene["trim"], {{0.0, -h + 0.01}, {rim, -h + 0.01}}, 1.0);
  // Five spokes from the hub to the lip: tapered boxes' front faces plus their sides.
  Mesh& m = scene["rim"];
  const double y0 = h - 0.012, y1 = h - 0.08;
  for (int s = 0; s < 5; ++s) {
    const double c = 2 * trackgen::kPi * s / 5;
    const double a_in = 0.16, a_out = 0.085;  // half-angle [rad] at the hub and at the lip
    const V3 p[4] = {at(0.06, y0, c - a_in * 1.6), at(rim - 0.02, y0, c - a_out), at(rim - 0.02, y0, c + a_out),
                     at(0.06, y0, c + a_in * 1.6)};
    std::uint32_t f[4], b[4];
    for (int i = 0; i < 4; ++i) {
      f[i] = m.vertex(p[i], {p[i].x * 4, p[i].z * 4});
      b[i] = m.vertex({p[i].x, y1, p[i].z}, {p[i].x * 4 + 0.3, p[i].z * 4});
    }
    quad_out(m, f[0], f[1], f[2], f[3], {0, 1, 0}, "spoke");
    for (int i = 0; i < 4; ++i) {
      const int j = (i + 1) % 4;
      const V3 mid = 0.5 * (p[i] + p[j]);
      const V3 centre = at(0.5 * (0.06 + rim - 0.02), y0, c);
      quad_out(m, f[i], f[j], b[j], b[i], mid - centre, "spoke side");
    }
  }
  lathe(m, {{0.0, h - 0.008}, {0.062, h - 0.008}}, 1.0);  // hub cap
  return scene;
}

}  // namespace cargen
