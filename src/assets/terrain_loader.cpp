#include "assets/terrain_loader.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>

#include "assets/image_file.h"
#include "assets/stb_decode.h"
#include "core/error.h"
#include "io/surfaces_loader.h"
#include "track/ground.h"

namespace apex {

Terrain load_terrain(const TerrainSpec& spec, int surface) {
  const auto fail = [&](const std::string& message) {
    throw InputError(Error{spec.file, spec.heightmap_line, "terrain.heightmap", spec.heightmap + ": " + message});
  };
  {  // a PNG by its signature: stb would also read a JPEG or a BMP, whose 8 bits and lossy steps make poor heights
    std::ifstream in(spec.heightmap, std::ios::binary);
    if (!in) fail("cannot open it");
    unsigned char sig[8] = {};
    in.read(reinterpret_cast<char*>(sig), 8);
    static const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (in.gcount() != 8 || !std::equal(sig, sig + 8, png)) fail("not a PNG file (a height map is a grey PNG)");
  }
  if (const std::string lie = png_chunk_lengths_error(spec.heightmap); !lie.empty()) fail("corrupt: " + lie);
  stb::Header head;
  std::string why;
  if (!stb::read_header(spec.heightmap, head, &why)) fail("cannot read it as a PNG: " + why);
  const int w = head.width, h = head.height;
  if (head.channels > 2) fail("has colour channels (a height map is a grey PNG, 16 or 8 bits)");
  if (w < 2 || h < 2 || w > kMaxHeightmapSide || h > kMaxHeightmapSide)
    fail(std::to_string(w) + " x " + std::to_string(h) + " samples: each side must be 2 .. " +
         std::to_string(kMaxHeightmapSide));
  const bool wide = head.sixteen_bit;
  const double full = wide ? 65535.0 : 255.0;
  Terrain t;
  t.source = spec.heightmap;
  t.columns = w, t.rows = h;
  t.cell = spec.cell_size;
  t.x_min = spec.center.x() - 0.5 * (w - 1) * spec.cell_size;
  t.y_max = spec.center.y() + 0.5 * (h - 1) * spec.cell_size;
  t.vertical_resolution = spec.height_scale / full;
  t.surface = surface;
  t.heights.resize(static_cast<size_t>(w) * h);
  const double k = spec.height_scale / full;
  stb::Pixels px;
  if (!stb::decode(spec.heightmap, 1, wide, px, why)) fail(why);
  for (size_t i = 0; i < t.heights.size(); ++i)
    t.heights[i] = spec.height_offset + k * (wide ? px.u16()[i] : px.u8()[i]);
  t.update_bounds();
  return t;
}

void add_terrain(GroundMesh& ground, const TerrainSpec& spec, const SurfaceTable& table) {
  const int surface = table.find(spec.surface);
  if (surface < 0)
    throw InputError(Error{spec.file, spec.surface_line, "terrain.surface",
                           "no surface is called \"" + spec.surface + "\" in the surfaces file"});
  if (table.rules[surface].surface.kind == SurfaceKind::kBarrier)
    throw InputError(Error{spec.file, spec.surface_line, "terrain.surface",
                           "\"" + spec.surface + "\" is a barrier: a terrain is ground to drive on"});
  ground.terrain = std::make_shared<const Terrain>(load_terrain(spec, surface));
}

}  // namespace apex
