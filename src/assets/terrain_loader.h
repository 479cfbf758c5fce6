// A height map PNG (16-bit or 8-bit grey) and its sidecar's [terrain] scales as a Terrain (track/terrain.h).
#pragma once
#include "io/terrain_sidecar.h"
#include "track/terrain.h"

namespace apex {

/// Largest side [samples] of a height map: 4097 x 4097 heights are 134 MB as doubles.
constexpr int kMaxHeightmapSide = 4097;

/// Reads the height map named by `spec`; `surface` is the terrain's index into the ground's surfaces. Throws
/// InputError "sidecar:line: terrain.heightmap: message" for a missing, unreadable, corrupt or non-PNG file, a
/// colour image, or a size outside 2 .. kMaxHeightmapSide.
Terrain load_terrain(const TerrainSpec& spec, int surface);

struct GroundMesh;
struct SurfaceTable;
/// Loads the terrain of `spec` under `ground` (its surface by name from `table`, which must be the ground's
/// surfaces). Throws InputError as load_terrain, and for an unknown or barrier-kind surface name.
void add_terrain(GroundMesh& ground, const TerrainSpec& spec, const SurfaceTable& table);

}  // namespace apex
