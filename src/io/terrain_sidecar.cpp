#include "io/terrain_sidecar.h"

#include <filesystem>

#include "io/toml_reader.h"

namespace apex {

TerrainSpec read_terrain_table(const TomlTable& t, const std::string& sidecar_path) {
  TerrainSpec s;
  s.file = sidecar_path;
  const std::filesystem::path map = t.string("heightmap");
  s.heightmap_line = t.line_of("heightmap");
  s.heightmap = (map.is_absolute() ? map : std::filesystem::path(sidecar_path).parent_path() / map)
                    .lexically_normal()
                    .string();
  // number() refuses NaN and infinities; the ranges are physical ones (docs/tracks.md, "Terrain"): a sample every
  // 1 cm (a scanned test pad) to 1 km (a coarse elevation model), 10 km of relief at most (Everest stands 8.8 km),
  // the whole map within 1000 km of the origin. Beyond them the map's extent or its normals stop being finite.
  s.cell_size = t.number("cell_size_m", Range::closed(0.01, 1000.0));
  s.height_scale = t.number("height_scale_m", Range::left_open(0.0, 1.0e4));
  s.height_offset = t.optional_number("height_offset_m", Range::closed(-1.0e4, 1.0e4)).value_or(0.0);
  if (t.has("center_m")) {
    const std::vector<double> c = t.number_array("center_m", Range::closed(-1.0e6, 1.0e6), 2);
    if (c.size() != 2) t.fail("center_m", "expected [x, y] in metres");
    s.center = Vec2(c[0], c[1]);
  }
  if (t.has("surface")) {
    s.surface = t.string("surface");
    s.surface_line = t.line_of("surface");
  }
  return s;
}

}  // namespace apex
