// Test area geometry (world frame, z = 0 at the flat level, the same as the pit straight).
#include "test_area.h"

#include <algorithm>
#include <cmath>

namespace trackgen {
namespace {

constexpr double kStep = 10.0;  // [m] pad grid (ramps: 2 m along the grade)

double pad_z(const Pad& p, double x) { return p.z0 + p.grade * (x - p.x0); }

}  // namespace

std::vector<Pad> test_pads() {
  return {
      // Drag strip: 850 m x 20 m along +x, centre line y = -100.
      {-250, 600, -110, -90, 0, 0, {true, true, true, true}, -1},
      // Skidpad: 140 m x 140 m, centre (100, -220).
      {30, 170, -290, -150, 0, 0, {true, true, true, true}, -2},
      // 5 % hill, centre line y = -200: 40 m run-up, 60 m up at 5 % (3 m rise), 30 m flat top, 60 m down at 5 %,
      // 40 m run-out (so a car that drives over the top does not fall off it).
      {250, 290, -205, -195, 0, 0, {true, false, true, true}, -3},
      {290, 350, -205, -195, 0, 0.05, {false, false, true, true}, -3},
      {350, 380, -205, -195, 3.0, 0, {false, false, true, true}, -3},
      {380, 440, -205, -195, 3.0, -0.05, {false, false, true, true}, -3},
      {440, 480, -205, -195, 0, 0, {false, true, true, true}, -3},
      // 15 % hill, centre line y = -240: 40 m run-up, 50 m up at 15 % (7.5 m rise), 30 m flat top, 50 m down,
      // 40 m run-out.
      {250, 290, -245, -235, 0, 0, {true, false, true, true}, -4},
      {290, 340, -245, -235, 0, 0.15, {false, false, true, true}, -4},
      {340, 370, -245, -235, 7.5, 0, {false, false, true, true}, -4},
      {370, 420, -245, -235, 7.5, -0.15, {false, false, true, true}, -4},
      {420, 460, -245, -235, 0, 0, {false, true, true, true}, -4},
  };
}

std::vector<TestArea> test_areas() {
  return {
      // Southmost point of the R = 50 m circle round the pad centre: tangent +x for a counter-clockwise circle.
      {"skidpad", {100, -270, 0}, 0.0, 0.0, 50.0, 0.0},
      {"dragstrip", {-240, -100, 0}, 0.0, 840.0, 0.0, 0.0},
      {"slope5", {290, -200, 0}, 0.0, 60.0, 0.0, 0.05},
      {"slope15", {290, -240, 0}, 0.0, 50.0, 0.0, 0.15},
  };
}

void add_test_area_surfaces(const std::vector<Pad>& pads, Scene& scene) {
  Mesh& m = scene["asphalt"];
  for (const Pad& p : pads) {
    m.tag = p.id;
    const double sx = p.grade != 0 ? 2.0 : kStep;
    const int nx = static_cast<int>(std::ceil((p.x1 - p.x0) / sx - 1e-9));
    const int ny = static_cast<int>(std::ceil((p.y1 - p.y0) / kStep - 1e-9));
    std::vector<std::uint32_t> ids;
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const double x = p.x0 + (p.x1 - p.x0) * i / nx, y = p.y0 + (p.y1 - p.y0) * j / ny;
        ids.push_back(m.vertex({x, y, pad_z(p, x)}, {x / 12.0, -y / 12.0}));
      }
    auto at = [&](int i, int j) { return ids[static_cast<std::size_t>(j * (nx + 1) + i)]; };
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) m.quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1), kUp, "test pad");
  }
}

void add_test_area_walls(const std::vector<Pad>& pads, Scene& scene,
                         const std::function<double(double, double)>& ground) {
  Mesh& m = scene["concrete_barrier"];
  for (const Pad& p : pads) {
    m.tag = p.id;
    const V2 corners[4][2] = {{{p.x0, p.y1}, {p.x0, p.y0}},
                              {{p.x1, p.y0}, {p.x1, p.y1}},
                              {{p.x0, p.y0}, {p.x1, p.y0}},
                              {{p.x1, p.y1}, {p.x0, p.y1}}};
    const V3 out[4] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}};
    for (int e = 0; e < 4; ++e) {
      if (!p.skirt[e]) continue;
      const V2 a = corners[e][0], b = corners[e][1];
      const double len = length(b - a);
      const int n = std::max(1, static_cast<int>(std::ceil(len / 2.0 - 1e-9)));
      std::uint32_t pt = 0, pb = 0;
      for (int k = 0; k <= n; ++k) {
        const V2 q = a + (static_cast<double>(k) / n) * (b - a);
        const double zt = pad_z(p, q.x);
        const double zb = std::min(ground(q.x, q.y), zt) - 0.3;
        const double u = len * k / n / 4.0;
        const std::uint32_t t = m.vertex({q.x, q.y, zt}, {u, 0}), bo = m.vertex({q.x, q.y, zb}, {u, (zt - zb) / 4.0});
        if (k > 0) m.quad_toward(pb, bo, t, pt, out[e], "test area skirt");
        pt = t;
        pb = bo;
      }
    }
  }
}

}  // namespace trackgen
