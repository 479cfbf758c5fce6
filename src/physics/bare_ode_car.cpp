#include "physics/bare_ode_car.h"

#include <ode/ode.h>

#include <cstring>
#include <vector>

#include "core/units.h"
#include "physics/ode_library.h"

namespace apex {

struct BareOdeCar::Impl {
  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contacts = nullptr;
  dTriMeshDataID data = nullptr;
  dGeomID ground = nullptr;
  std::vector<double> verts;
  std::vector<dTriIndex> tris;
  dBodyID chassis = nullptr;
  std::array<dBodyID, kNumWheels> wheel{};
  std::array<dJointID, kNumWheels> joint{};
  double k = 0.0, c = 0.0;
  ~Impl() {
    dJointGroupDestroy(contacts);
    dWorldDestroy(world);
    dSpaceDestroy(space);
    dGeomTriMeshDataDestroy(data);
  }
};

BareOdeCar::BareOdeCar(const GroundMesh& g, const ChassisBuild& cb, const std::array<WheelBuild, kNumWheels>& wb,
                       double k, double c, const SolverSettings& solver)
    : impl_(new Impl) {
  physics::ensure_ode_initialised();
  Impl& m = *impl_;
  m.k = k;
  m.c = c;
  m.world = dWorldCreate();
  m.space = dSimpleSpaceCreate(nullptr);
  m.contacts = dJointGroupCreate(0);
  dWorldSetGravity(m.world, 0, 0, -units::kStandardGravity);
  dWorldSetQuickStepNumIterations(m.world, solver.iterations);
  dWorldSetERP(m.world, solver.erp);
  dWorldSetCFM(m.world, solver.cfm);
  dWorldSetContactSurfaceLayer(m.world, 0.0005);
  m.verts = g.vertices;
  m.tris.assign(g.indices.begin(), g.indices.end());
  m.data = dGeomTriMeshDataCreate();
  dGeomTriMeshDataBuildDouble(m.data, m.verts.data(), 3 * sizeof(double), static_cast<int>(m.verts.size() / 3),
                              m.tris.data(), static_cast<int>(m.tris.size()), 3 * sizeof(dTriIndex));
  m.ground = dCreateTriMesh(m.space, m.data, nullptr, nullptr, nullptr);
  dMass mass;
  m.chassis = dBodyCreate(m.world);
  dMassSetParameters(&mass, cb.mass, 0, 0, 0, cb.inertia.x(), cb.inertia.y(), cb.inertia.z(), 0, 0, 0);
  dBodySetMass(m.chassis, &mass);
  dBodySetPosition(m.chassis, cb.position.x(), cb.position.y(), cb.position.z());
  dGeomID box = dCreateBox(m.space, cb.box_size.x(), cb.box_size.y(), cb.box_size.z());
  dGeomSetBody(box, m.chassis);
  dGeomSetOffsetPosition(box, cb.box_offset.x(), cb.box_offset.y(), cb.box_offset.z());
  for (int i = 0; i < kNumWheels; ++i) {
    const WheelBuild& w = wb[i];
    m.wheel[i] = dBodyCreate(m.world);
    const double Id = w.mass * (3.0 * w.radius * w.radius + w.width * w.width) / 12.0;
    dMassSetParameters(&mass, w.mass, 0, 0, 0, Id, Id, w.spin_inertia, 0, 0, 0);
    dBodySetMass(m.wheel[i], &mass);
    dBodySetPosition(m.wheel[i], w.position.x(), w.position.y(), w.position.z());
    dGeomSetBody(dCreateSphere(m.space, w.radius), m.wheel[i]);
    dJointID j = dJointCreateHinge2(m.world, nullptr);
    dJointAttach(j, m.chassis, m.wheel[i]);
    dJointSetHinge2Anchor(j, w.position.x(), w.position.y(), w.position.z());
    const dReal a1[3] = {0, 0, 1}, a2[3] = {0, 1, 0};
    dJointSetHinge2Axes(j, a1, a2);
    dJointSetHinge2Param(j, dParamLoStop, 0);
    dJointSetHinge2Param(j, dParamHiStop, 0);
    m.joint[i] = j;
  }
}

BareOdeCar::~BareOdeCar() = default;

void BareOdeCar::step(double h, double rear_spin) {
  Impl& m = *impl_;
  dJointGroupEmpty(m.contacts);
  for (int i = 0; i < kNumWheels; ++i) {
    dJointSetHinge2Param(m.joint[i], dParamSuspensionERP, h * m.k / (h * m.k + m.c));
    dJointSetHinge2Param(m.joint[i], dParamSuspensionCFM, 1.0 / (h * m.k + m.c));
    if (i >= 2) {
      dJointSetHinge2Param(m.joint[i], dParamVel2, -rear_spin);
      dJointSetHinge2Param(m.joint[i], dParamFMax2, 600.0);
    }
  }
  dGeomID geoms[kNumWheels + 1];
  for (int i = 0; i < kNumWheels; ++i) geoms[i] = dBodyGetFirstGeom(m.wheel[i]);
  geoms[kNumWheels] = dBodyGetFirstGeom(m.chassis);
  for (dGeomID g : geoms) {
    dContactGeom cg[8];
    const int n = dCollide(g, m.ground, 8, cg, sizeof(dContactGeom));
    for (int j = 0; j < n; ++j) {
      dContact ct;
      std::memset(&ct, 0, sizeof ct);
      ct.geom = cg[j];
      ct.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      ct.surface.mu = 1.0;
      ct.surface.soft_erp = 0.5;
      ct.surface.soft_cfm = 1e-5;
      dJointAttach(dJointCreateContact(m.world, m.contacts, &ct), dGeomGetBody(g), nullptr);
    }
  }
  dWorldQuickStep(m.world, h);
}

Vec3 BareOdeCar::chassis_position() const {
  const dReal* p = dBodyGetPosition(impl_->chassis);
  return {p[0], p[1], p[2]};
}

}  // namespace apex
