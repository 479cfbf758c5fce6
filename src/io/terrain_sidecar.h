// The [terrain] table of a track sidecar: a height map and its scales (schema in docs/tracks.md, "Terrain").
#pragma once
#include <string>

#include "core/math.h"

namespace apex {

class TomlTable;

struct TerrainSpec {
  std::string file;              ///< the sidecar
  std::string heightmap;         ///< the PNG, as a path from the working directory (resolved from the sidecar's folder)
  int heightmap_line = 0;
  double cell_size = 0.0;        ///< [m] between neighbouring samples, both ways
  double height_scale = 0.0;     ///< [m] the height of the largest sample value (65535 in 16 bits, 255 in 8)
  double height_offset = 0.0;    ///< [m] the height of sample value 0
  Vec2 center{0, 0};             ///< [m] world (x, y) under the image's centre
  std::string surface = "grass"; ///< surface name (params/surfaces.toml) of the terrain
  int surface_line = 0;
};

/// Reads [terrain] strictly (units converted once here). Throws InputError (file:line: terrain.key: message).
TerrainSpec read_terrain_table(const TomlTable& t, const std::string& sidecar_path);

}  // namespace apex
