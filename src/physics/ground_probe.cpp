// collision_heights (physics/world.h): rays down onto the ground's ODE collision, triangles and terrain.
#include <ode/ode.h>

#include <cmath>
#include <limits>

#include "physics/ode_ground.h"
#include "physics/ode_library.h"
#include "physics/world.h"

namespace apex {

std::vector<double> collision_heights(const GroundMesh& ground, const std::vector<Vec2>& points, double z_top) {
  physics::ensure_ode_initialised();
  constexpr double kLength = 1e4;  // [m] far enough below any ground
  physics::OdeGround collision(ground, Vec3(0, 0, 0), 0.0, false);
  dGeomID ray = dCreateRay(nullptr, kLength);
  std::vector<double> z;
  std::vector<dContactGeom> hits;
  for (const Vec2& p : points) {
    dGeomRaySet(ray, p.x(), p.y(), z_top, 0.0, 0.0, -1.0);
    hits.clear();
    collision.collide(ray, 16, hits);
    double nearest = std::numeric_limits<double>::infinity();
    for (const dContactGeom& c : hits) nearest = std::min(nearest, static_cast<double>(c.depth));
    z.push_back(std::isfinite(nearest) ? z_top - nearest : std::numeric_limits<double>::quiet_NaN());
  }
  dGeomDestroy(ray);
  return z;
}

}  // namespace apex
