// Point queries on a GroundMesh without the physics engine: the height and surface of the ground under a point,
// through a uniform 2D grid over the triangles' footprints. Used for spawning, resets and track checks; the car's
// contacts come from the physics module's own collision.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "core/math.h"
#include "track/ground.h"
#include "track/triangle_grid.h"

namespace apex {

struct GroundHit {
  double z = 0.0;             ///< [m] ground height at the query point
  Vec3 normal{0, 0, 1};       ///< world, unit, the triangle's drivable side (z > 0)
  uint32_t triangle = 0;
  int surface = 0;            ///< index into GroundMesh::surfaces
  bool terrain = false;       ///< the ground here is the height-map terrain (`triangle` means nothing then)
};

class GroundIndex {
 public:
  /// Indexes the upward-facing triangles of `ground` (normal z > 0.05; walls and overhangs are left out). The
  /// mesh must outlive the index.
  explicit GroundIndex(const GroundMesh& ground);
  /// The highest upward-facing triangle, or the terrain, at (x, y) whose height is at most z_from [m] (default:
  /// the topmost).
  std::optional<GroundHit> below(double x, double y, double z_from = 1e300) const;
  const GroundMesh& ground() const { return *g_; }
  /// Points the index at `moved`, the same mesh moved elsewhere (its arrays are the ones indexed: moving a
  /// GroundMesh keeps them). Throws std::logic_error for any other mesh.
  void rebind(const GroundMesh& moved);

 private:
  const GroundMesh* g_;
  const uint32_t* indexed_ = nullptr;  // g_->indices.data() when built: what rebind() checks
  TriangleGrid grid_;                  // of the upward-facing triangles
};

struct SpawnPose {
  Vec3 position{0, 0, 0};  ///< [m] on the ground (or, with at_height, where the wheels' contact plane starts)
  double heading = 0.0;    ///< [rad] counter-clockwise from +x
  bool at_height = false;  ///< start at position.z when it is above the ground (a drop), not on the ground below
  double roll = 0.0;       ///< [rad] about the car's forward axis, positive right side down (pi: on its roof)
};

/// How choose_spawn searches.
struct SpawnSearch {
  int candidates = 160;      ///< points spread evenly over the road's area
  double max_length = 800.0; ///< [m] longest straight measured each way
  double half_length = 2.4;  ///< [m] the footprint that must stand on road: a car's wheels with a margin
  double half_width = 1.1;   ///< [m]
  Vec2 forward{0, 0};        ///< preferred direction of travel (e.g. from a start/finish gate); zero: none
};

/// A spawn for a track without one: on the longest straight of the road (the longest line through any of
/// `search.candidates` points over the road that stays on road-kind, level ground), a fifth of the way along it,
/// facing along it, centred across the road, with the footprint's four corners on road. Throws InputError when
/// the mesh has no level road triangle; `what` names the file in the message.
SpawnPose choose_spawn(const GroundIndex& index, const std::string& what, const SpawnSearch& search = {});

/// Distance [m] from p along the horizontal direction `heading` over road-kind ground, sampled every `step` [m]
/// and stopping at `max_distance`: the room ahead of a spawn.
double road_run_length(const GroundIndex& index, const Vec3& p, double heading, double step = 1.0,
                       double max_distance = 2000.0);

}  // namespace apex
