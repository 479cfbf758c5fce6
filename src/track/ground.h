// Collision ground as plain data: triangles with a surface per triangle, the reference path a driver model can
// follow, and the built-in test grounds (flat, slope5, slope15, skidpad, dragstrip). Tracks loaded from meshes
// (assets/track_loader) produce the same struct.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/math.h"
#include "track/terrain.h"

namespace apex {

enum class SurfaceKind {
  kRoad,     ///< the track itself (asphalt, curbs): spawn points and track limits
  kRunoff,   ///< drivable but off the track (grass, gravel)
  kBarrier,  ///< walls; never a spawn point
};

struct Surface {
  std::string name;                ///< e.g. "asphalt"
  double friction = 1.0;           ///< [-] multiplies the tire's grip
  double rolling_resistance = 1.0; ///< [-] multiplies the tire's rolling-resistance coefficient
  SurfaceKind kind = SurfaceKind::kRoad;
  /// [-] sRGB, 0 to 1: what a part of this surface draws in when its texture is missing and its material gives
  /// no colour of its own (white), so a track with unreadable textures is not drawn white.
  std::array<float, 3> color_srgb{0.5f, 0.5f, 0.5f};
};

/// A piece of the ground: triangles [first, first + count) and their bounds. Collision is built a piece at a time,
/// the pieces near the car first (physics/ode_ground).
struct GroundTile {
  uint32_t first = 0, count = 0;
  Vec3 min{0, 0, 0}, max{0, 0, 0};  ///< [m] world
};

struct GroundMesh {
  std::string name;
  std::vector<double> vertices;          ///< [m] x, y, z triples, world frame (z up)
  std::vector<uint32_t> indices;         ///< three per triangle, counter-clockwise seen from the drivable side
  std::vector<uint16_t> triangle_surface;///< surface index per triangle
  std::vector<Surface> surfaces;         ///< at least one
  std::vector<Vec2> path;                ///< [m] reference line (x, y) for driver models; may be empty
  bool path_closed = false;              ///< path is a loop (skidpad circle)
  double grade = 0.0;                    ///< [-] rise over run along +x for the slope grounds (0 elsewhere)
  /// Where the car starts: it is placed on the ground below (or just above) this point, aligned with the ground's
  /// normal there, and settles onto its wheels.
  Vec3 spawn_position{0, 0, 0};          ///< [m] world
  double spawn_heading = 0.0;            ///< [rad] direction the car faces, counter-clockwise from +x
  bool spawn_at_height = false;          ///< spawn_position.z is asked for (--spawn): start there, dropping
  /// The triangles stored tile by tile on a square grid over the ground (tile_ground); empty: one piece.
  std::vector<GroundTile> tiles;
  /// A height-map terrain under (and around) the triangles, or none. Both collide; where a triangle lies above
  /// the terrain it is the one a wheel stands on (the deepest contact wins).
  std::shared_ptr<const Terrain> terrain;
  size_t triangle_count() const { return indices.size() / 3; }
};

/// Sorts the triangles into square tiles of about `per_tile` triangles on average (by centroid; a tile's bounds
/// hold its triangles whole) and fills `tiles`; a ground of at most 2 * per_tile triangles stays one piece.
/// Triangle order within a tile is kept, and triangle_surface moves with its triangle.
void tile_ground(GroundMesh& g, size_t per_tile = 16384);

/// [m] the lowest point of the ground, triangles and terrain (1e300 for an empty one): below it a car has fallen off.
double ground_lowest_z(const GroundMesh& g);

/// Names accepted by make_ground.
std::vector<std::string> ground_names();

/// A built-in ground. Throws InputError for an unknown name. The car spawns at the origin facing +x (uphill on
/// the slopes); the skidpad's R = 50 m circle passes through the origin tangent to +x, centred at (0, 50).
GroundMesh make_ground(const std::string& name);

/// A flat square of side `size` [m] centred on the origin, split into cells x cells quads (2 triangles each).
GroundMesh make_flat_grid(double size, int cells, double grade = 0.0);
/// A flat rectangle x in [x_min, x_max], |y| <= half_width, cells_x by cells_y quads (cells_y even keeps the
/// triangulation mirror-symmetric about y = 0).
GroundMesh make_flat_rect(double x_min, double x_max, double half_width, int cells_x, int cells_y, double grade = 0.0);

}  // namespace apex
