// The surrounding ground (terrain_grass): a regular grid 100 m beyond everything else, whose height follows the
// nearby track elevation and is pushed at least 0.5 m below every driving surface above it.
#pragma once

#include <vector>

#include "mesh.h"

namespace trackgen {

struct Terrain {
  double x0 = 0, y0 = 0, step = 10;
  int nx = 0, ny = 0;      // cells
  std::vector<double> h;   // (nx + 1) * (ny + 1) vertex heights, row-major in y
  double at(int i, int j) const { return h[static_cast<std::size_t>(j * (nx + 1) + i)]; }
  double height(double x, double y) const;  // on the same two-triangle split the mesh uses
};

// `control`: points (x, y, z) whose heights the ground follows far from the surfaces (inverse-distance weighted).
Terrain build_terrain(const Scene& scene, const std::vector<V3>& control);
void add_terrain_mesh(const Terrain& t, Scene& scene);

}  // namespace trackgen
