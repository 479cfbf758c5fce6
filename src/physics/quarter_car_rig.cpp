// Quarter-car rig: sprung mass on a Hinge-2 suspension over a hub welded to the world (no gravity, no tire).
#include <ode/ode.h>

#include "physics/ode_library.h"
#include "physics/world.h"

namespace apex {

std::vector<double> quarter_car_free_response(double mass, double erp, double cfm, double h, double x0,
                                              double duration) {
  physics::ensure_ode_initialised();
  dWorldID w = dWorldCreate();
  dWorldSetGravity(w, 0, 0, 0);
  dBodyID body = dBodyCreate(w), hub = dBodyCreate(w);
  dMass m;
  dMassSetBoxTotal(&m, mass, 1, 1, 1);
  dBodySetMass(body, &m);
  dMassSetSphereTotal(&m, 10.0, 0.3);
  dBodySetMass(hub, &m);
  dBodySetPosition(body, 0, 0, x0);
  dBodySetPosition(hub, 0, 0, 0);
  dJointID fix = dJointCreateFixed(w, nullptr);
  dJointAttach(fix, hub, nullptr);
  dJointSetFixed(fix);
  dJointID j = dJointCreateHinge2(w, nullptr);
  dJointAttach(j, body, hub);
  dJointSetHinge2Anchor(j, 0, 0, x0);  // spring rest: body at x0 above the hub
  const dReal a1[3] = {0, 0, 1}, a2[3] = {0, 1, 0};
  dJointSetHinge2Axes(j, a1, a2);
  dJointSetHinge2Param(j, dParamLoStop, 0);
  dJointSetHinge2Param(j, dParamHiStop, 0);
  dJointSetHinge2Param(j, dParamSuspensionERP, erp);
  dJointSetHinge2Param(j, dParamSuspensionCFM, cfm);
  // Start displaced by x0 from rest.
  dBodySetPosition(body, 0, 0, 2 * x0);
  std::vector<double> x;
  const int n = static_cast<int>(duration / h + 0.5);
  x.reserve(n);
  for (int s = 0; s < n; ++s) {
    dWorldStep(w, h);
    x.push_back(dBodyGetPosition(body)[2] - x0);
  }
  dWorldDestroy(w);
  return x;
}

}  // namespace apex
