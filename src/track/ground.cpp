#include "track/ground.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/units.h"

namespace apex {

double ground_lowest_z(const GroundMesh& g) {
  double z = g.terrain ? g.terrain->min_z : 1e300;
  for (size_t i = 2; i < g.vertices.size(); i += 3) z = std::min(z, g.vertices[i]);
  return z;
}

void tile_ground(GroundMesh& g, size_t per_tile) {
  g.tiles.clear();
  const size_t n = g.triangle_count();
  if (n == 0) return;
  const auto vertex = [&](uint32_t v) { return Vec3(g.vertices[3 * v], g.vertices[3 * v + 1], g.vertices[3 * v + 2]); };
  std::vector<Vec2> centroid(n);
  Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
  for (size_t t = 0; t < n; ++t) {
    const Vec3 c = (vertex(g.indices[3 * t]) + vertex(g.indices[3 * t + 1]) + vertex(g.indices[3 * t + 2])) / 3.0;
    centroid[t] = c.head<2>();
    lo = lo.cwiseMin(centroid[t]), hi = hi.cwiseMax(centroid[t]);
  }
  int nx = 1, ny = 1;
  if (n > 2 * per_tile) {
    // Square cells, as many as there are tiles to make (empty cells make none).
    const double w = std::max(hi.x() - lo.x(), 1e-3), h = std::max(hi.y() - lo.y(), 1e-3);
    const double side = std::sqrt(w * h * static_cast<double>(per_tile) / static_cast<double>(n));
    nx = std::clamp(static_cast<int>(std::ceil(w / side)), 1, 1024);
    ny = std::clamp(static_cast<int>(std::ceil(h / side)), 1, 1024);
  }
  const double cw = std::max(hi.x() - lo.x(), 1e-3) / nx, ch = std::max(hi.y() - lo.y(), 1e-3) / ny;
  std::vector<uint32_t> cell(n), start(static_cast<size_t>(nx) * ny + 1, 0);
  for (size_t t = 0; t < n; ++t) {
    const int ix = std::clamp(static_cast<int>((centroid[t].x() - lo.x()) / cw), 0, nx - 1);
    const int iy = std::clamp(static_cast<int>((centroid[t].y() - lo.y()) / ch), 0, ny - 1);
    cell[t] = static_cast<uint32_t>(iy * nx + ix);
    ++start[cell[t] + 1];
  }
  for (size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  // Counting sort: stable, so the triangles keep their order within a tile.
  std::vector<uint32_t> indices(g.indices.size());
  std::vector<uint16_t> surface(g.triangle_surface.size());
  std::vector<uint32_t> next(start.begin(), start.end() - 1);
  for (size_t t = 0; t < n; ++t) {
    const uint32_t to = next[cell[t]]++;
    std::copy_n(g.indices.begin() + 3 * t, 3, indices.begin() + 3 * to);
    if (!surface.empty()) surface[to] = g.triangle_surface[t];
  }
  g.indices = std::move(indices);
  g.triangle_surface = std::move(surface);
  for (size_t c = 0; c + 1 < start.size(); ++c) {
    if (start[c + 1] == start[c]) continue;
    GroundTile tile;
    tile.first = start[c];
    tile.count = start[c + 1] - start[c];
    tile.min = Vec3::Constant(1e300), tile.max = Vec3::Constant(-1e300);
    for (uint32_t t = tile.first; t < tile.first + tile.count; ++t)
      for (int k = 0; k < 3; ++k) {
        const Vec3 v = vertex(g.indices[3 * t + k]);
        tile.min = tile.min.cwiseMin(v), tile.max = tile.max.cwiseMax(v);
      }
    g.tiles.push_back(tile);
  }
}

std::vector<std::string> ground_names() { return {"flat", "slope5", "slope15", "skidpad", "dragstrip"}; }

GroundMesh make_flat_grid(double size, int cells, double grade) {
  return make_flat_rect(-0.5 * size, 0.5 * size, 0.5 * size, cells, cells, grade);
}

GroundMesh make_flat_rect(double x_min, double x_max, double half_width, int cells_x, int cells_y, double grade) {
  GroundMesh g;
  g.grade = grade;
  g.surfaces = {Surface{"asphalt", 1.0, 1.0}};
  const double dx = (x_max - x_min) / cells_x, dy = 2.0 * half_width / cells_y;
  for (int j = 0; j <= cells_y; ++j)
    for (int i = 0; i <= cells_x; ++i) {
      const double x = x_min + i * dx, y = -half_width + j * dy;
      g.vertices.insert(g.vertices.end(), {x, y, grade * x});
    }
  const int cells = cells_y;
  const auto id = [&](int i, int j) { return static_cast<uint32_t>(j * (cells_x + 1) + i); };
  // Diagonals mirror about y = 0 (the spawn line), so a car driving along +x meets the same triangle edges with its
  // left and right wheels at the same time: the ground itself adds no left/right asymmetry.
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells_x; ++i) {
      if (2 * j >= cells) {
        g.indices.insert(g.indices.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        g.indices.insert(g.indices.end(), {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {
        g.indices.insert(g.indices.end(), {id(i, j), id(i + 1, j), id(i, j + 1)});
        g.indices.insert(g.indices.end(), {id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  g.triangle_surface.assign(g.triangle_count(), 0);
  return g;
}

GroundMesh make_ground(const std::string& name) {
  GroundMesh g;
  if (name == "flat") {
    g = make_flat_grid(1000.0, 40);
  } else if (name == "slope5") {
    g = make_flat_grid(400.0, 20, 0.05);
  } else if (name == "slope15") {
    g = make_flat_grid(400.0, 20, 0.15);
  } else if (name == "skidpad") {
    g = make_flat_grid(400.0, 40);
    const double R = 50.0;
    for (int i = 0; i < 360; ++i) {
      const double a = 2.0 * units::kPi * i / 360.0;  // counter-clockwise from the origin
      g.path.push_back({R * std::sin(a), R - R * std::cos(a)});
    }
    g.path_closed = true;
  } else if (name == "dragstrip") {
    g = make_flat_rect(-200.0, 5000.0, 50.0, 208, 4);  // 5 km of 25 m x 25 m cells, 100 m wide
    for (int i = 0; i <= 250; ++i) g.path.push_back({i * 20.0, 0.0});
  } else {
    std::string names;
    for (const auto& n : ground_names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError(Error{"", 0, "ground", "unknown ground \"" + name + "\" (one of " + names + ")"});
  }
  g.name = name;
  return g;
}

}  // namespace apex
