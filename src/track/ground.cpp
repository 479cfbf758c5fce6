#include "track/ground.h"

#include <cmath>

#include "core/error.h"
#include "core/units.h"

namespace apex {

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
