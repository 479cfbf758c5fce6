// apex_trackgen: generates the shipped default track, Apex Park, deterministically.
//   apex_trackgen --out tracks/apex_park
// writes apex_park.gltf + apex_park.bin, textures/*.png and the apex_park.toml sidecar, then prints a summary.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>

#include "circuit.h"
#include "gltf_writer.h"
#include "tool_main.h"
#include "layout.h"
#include "sidecar.h"
#include "terrain.h"
#include "test_area.h"
#include "textures.h"

namespace trackgen {
namespace {

// No two distant parts of the track (or the test area) may cover the same ground: rasterise every non-terrain
// triangle's footprint on a 1 m grid and compare the owners' arc lengths.
void check_overlaps(const Scene& scene, double lap) {
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  for (const Mesh& m : scene.meshes)
    for (const V3& p : m.pos) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  const int nx = static_cast<int>(x1 - x0) + 2, ny = static_cast<int>(y1 - y0) + 2;
  const double none = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> owner(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), none);
  for (const Mesh& m : scene.meshes) {
    if (m.material == "terrain_grass") continue;
    for (std::size_t t = 0; t < m.triangles(); ++t) {
      const V3 &a = m.pos[m.idx[3 * t]], &b = m.pos[m.idx[3 * t + 1]], &c = m.pos[m.idx[3 * t + 2]];
      const double area = cross(V2{b.x - a.x, b.y - a.y}, V2{c.x - a.x, c.y - a.y});
      if (std::abs(area) < 1e-9) continue;  // vertical wall face
      const double tag = m.tri_tag[t];
      const int i0 = static_cast<int>(std::floor(std::min({a.x, b.x, c.x}) - x0));
      const int i1 = static_cast<int>(std::ceil(std::max({a.x, b.x, c.x}) - x0));
      const int j0 = static_cast<int>(std::floor(std::min({a.y, b.y, c.y}) - y0));
      const int j1 = static_cast<int>(std::ceil(std::max({a.y, b.y, c.y}) - y0));
      for (int j = j0; j <= j1 && j < ny; ++j)
        for (int i = i0; i <= i1 && i < nx; ++i) {
          const V2 p{x0 + i + 0.5, y0 + j + 0.5};
          const double w0 = cross(V2{b.x - a.x, b.y - a.y}, V2{p.x - a.x, p.y - a.y});
          const double w1 = cross(V2{c.x - b.x, c.y - b.y}, V2{p.x - b.x, p.y - b.y});
          const double w2 = cross(V2{a.x - c.x, a.y - c.y}, V2{p.x - c.x, p.y - c.y});
          const bool in = area > 0 ? (w0 >= 0 && w1 >= 0 && w2 >= 0) : (w0 <= 0 && w1 <= 0 && w2 <= 0);
          if (!in) continue;
          double& o = owner[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i)];
          if (std::isnan(o)) {
            o = tag;
            continue;
          }
          bool clash;
          if (o >= 0 && tag >= 0) {
            double d = std::fmod(std::abs(o - tag), lap);
            clash = std::min(d, lap - d) > 60.0;
          } else {
            clash = o != tag;
          }
          if (clash) {
            char msg[200];
            std::snprintf(msg, sizeof msg, "overlap at (%.1f, %.1f): %s owned by %.1f and %.1f", p.x, p.y,
                          m.material.c_str(), o, tag);
            throw std::runtime_error(msg);
          }
        }
    }
  }
}

void summary(const Layout& l, const Circuit& c, const Scene& scene) {
  std::printf("lap length %.3f m\n", l.length());
  for (const Segment& g : l.segments()) {
    if (g.radius == 0)
      std::printf("  straight %8.3f m  s %8.3f .. %8.3f\n", g.length, g.s0, g.s0 + g.length);
    else
      std::printf("  %-4s R %6.1f m  %6.1f deg %-5s arc %7.3f m  s %8.3f .. %8.3f%s%s\n", g.name.c_str(), g.radius,
                  std::abs(deg(g.angle)), g.angle > 0 ? "left" : "right", g.length, g.s0, g.s0 + g.length,
                  g.gravel_outside ? "  gravel outside" : "", g.bank_deg != 0 ? "  banked" : "");
  }
  double zlo = 1e9, zhi = -1e9, gmax = 0, bmax = 0;
  for (double s = 0; s < l.length(); s += 0.25) {
    zlo = std::min(zlo, l.elevation(s)), zhi = std::max(zhi, l.elevation(s));
    gmax = std::max(gmax, std::abs(l.grade(s))), bmax = std::max(bmax, std::abs(l.bank(s)));
  }
  std::printf("elevation %.3f .. %.3f m (range %.3f m), max grade %.2f %%, max bank %.2f deg\n", zlo, zhi, zhi - zlo,
              100 * gmax, deg(bmax));
  double wmin[2] = {1e9, 1e9};
  for (const Station& k : c.st)
    for (int s = 0; s < 2; ++s) wmin[s] = std::min(wmin[s], k.runoff[s]);
  std::printf("stations %zu, narrowest run-off: left %.2f m, right %.2f m\n", c.st.size(), wmin[0], wmin[1]);
  for (const Mesh& m : scene.meshes)
    std::printf("  %-17s %7zu triangles %7zu vertices\n", m.material.c_str(), m.triangles(), m.pos.size());
}

}  // namespace

int run(const std::string& out) {
  const Layout layout = Layout::apex_park();
  const Circuit circuit = build_circuit(layout);
  Scene scene;
  add_circuit_surfaces(circuit, scene);
  const std::vector<Pad> pads = test_pads();
  add_test_area_surfaces(pads, scene);

  // The ground follows the centreline and the flat test pads from a distance.
  std::vector<V3> control;
  for (std::size_t i = 0; i + 1 < circuit.st.size(); i += 5) control.push_back(lift(circuit.st[i].c, circuit.st[i].z));
  for (const Pad& p : pads) {
    if (p.grade != 0 || p.z0 != 0) continue;
    for (double x = p.x0; x <= p.x1 + 1e-9; x += 20)
      for (double y = p.y0; y <= p.y1 + 1e-9; y += 20) control.push_back({x, y, p.z0});
  }
  const Terrain terrain = build_terrain(scene, control);
  auto ground = [&](double x, double y) { return terrain.height(x, y); };
  add_circuit_walls(circuit, scene, ground);
  add_test_area_walls(pads, scene, ground);
  add_terrain_mesh(terrain, scene);
  check_overlaps(scene, layout.length());
  for (Mesh& m : scene.meshes) m.finalize();

  namespace fs = std::filesystem;
  fs::create_directories(fs::path(out) / "textures");
  write_textures((fs::path(out) / "textures").string());
  const std::vector<MaterialDef> materials = {
      {"asphalt", "asphalt.png", "asphalt_normal.png", {1, 1, 1, 1}, 0.9},
      {"pit_asphalt", "asphalt.png", "asphalt_normal.png", {0.8, 0.8, 0.85, 1}, 0.85},
      {"start_line", "start_line.png", "asphalt_normal.png", {1, 1, 1, 1}, 0.7},
      {"curb", "curb.png", "", {1, 1, 1, 1}, 0.6},
      {"grass", "grass.png", "", {1, 1, 1, 1}, 0.95},
      {"gravel", "gravel.png", "", {1, 1, 1, 1}, 1.0},
      {"concrete_barrier", "concrete.png", "concrete_normal.png", {1, 1, 1, 1}, 0.85},
      {"terrain_grass", "grass.png", "", {0.85, 0.9, 0.8, 1}, 1.0},
  };
  const std::string base = fs::path(out).filename().string();
  write_gltf(out, base, scene, materials);
  write_sidecar((fs::path(out) / (base + ".toml")).string(), layout, test_areas());
  summary(layout, circuit, scene);
  return 0;
}

}  // namespace trackgen

int main(int argc, char** argv) { return trackgen::tool_main(argc, argv, "apex_trackgen", trackgen::run); }
