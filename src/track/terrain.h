// A height-map terrain as plain data: a regular grid of heights (from a 16- or 8-bit PNG and its sidecar's
// scales, assets/terrain_loader) that the physics engine collides with as an ODE heightfield and the renderer
// draws with level of detail. Heights between the samples lie on the same two triangles per cell that ODE's
// heightfield collides with, so a height asked here is the height the wheels touch.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/math.h"

namespace apex {

struct TerrainHit {
  double z = 0.0;        ///< [m] world
  Vec3 normal{0, 0, 1};  ///< world, unit, up
};

struct Terrain {
  std::string source;             ///< the height map's path (for messages)
  int columns = 0, rows = 0;      ///< samples along x (west to east) and along -y (north to south)
  double cell = 1.0;              ///< [m] horizontal distance between neighbouring samples
  double x_min = 0.0;             ///< [m] world x of column 0 (the image's left edge: west)
  double y_max = 0.0;             ///< [m] world y of row 0 (the image's top row: north)
  /// [m] world z per sample, row-major in the image's order (row 0 is the top row, the northern edge), so that
  /// the array is ODE's heightfield data as it is: ODE's depth axis is the image's downward axis.
  std::vector<double> heights;
  double vertical_resolution = 0; ///< [m] the height of one step of the map's sample values
  int surface = 0;                ///< index into GroundMesh::surfaces (grass, dirt, ...)
  double min_z = 0.0, max_z = 0.0;///< [m] lowest and highest sample

  double x_max() const { return x_min + (columns - 1) * cell; }
  double y_min() const { return y_max - (rows - 1) * cell; }
  double sample(int column, int row) const { return heights[static_cast<size_t>(row) * columns + column]; }
  Vec3 sample_position(int column, int row) const {
    return {x_min + column * cell, y_max - row * cell, sample(column, row)};
  }
  bool contains(double x, double y) const {
    return columns >= 2 && rows >= 2 && x >= x_min && x <= x_max() && y >= y_min() && y <= y_max;
  }
  /// The surface at (x, y) on the collision triangulation, or nothing outside the map.
  std::optional<TerrainHit> at(double x, double y) const;
  /// Fills min_z and max_z from the heights.
  void update_bounds();
};

}  // namespace apex
