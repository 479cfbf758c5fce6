// Internal to physics/: the wheels' contacts with the ground's triangles, found through a uniform grid over the
// triangles' plan-view bounds instead of the physics engine's collision tree. The contacts are those ODE's
// sphere-trimesh collider makes (docs/design.md, "Wheel contacts"): one per triangle whose front side faces the
// sphere's centre and whose nearest point lies within the radius; the normal is the triangle's own, towards its
// front (drivable) side, the point the triangle's point nearest the centre, and the depth the radius less that
// distance, projected on the normal. No ODE type here.
#pragma once
#include <cstdint>
#include <vector>

#include "core/math.h"
#include "track/ground.h"
#include "track/triangle_grid.h"

namespace apex::physics {

struct SphereContact {
  Vec3 point{0, 0, 0};   ///< [m] world, on the triangle
  Vec3 normal{0, 0, 1};  ///< world, unit, the triangle's front side
  double depth = 0.0;    ///< [m] > 0
  uint32_t triangle = 0; ///< index in the GroundMesh
};

class WheelGround {
 public:
  /// Grids every triangle of `ground` (its arrays must outlive this).
  explicit WheelGround(const GroundMesh& ground);
  /// Appends the contacts of the sphere (centre c [m], radius r [m]) to `out`, in the grid's order.
  void sphere(const Vec3& c, double r, std::vector<SphereContact>& out) const;
  double cell() const { return grid_.cell(); }  ///< [m] the grid's cell size

 private:
  const GroundMesh& g_;
  TriangleGrid grid_;
};

}  // namespace apex::physics
