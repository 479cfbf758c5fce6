#include "physics/bare_ode_car.h"

#include <ode/ode.h>

#include <algorithm>
#include <vector>

#include "core/units.h"
#include "physics/ode_car_build.h"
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
  physics::OdeCar car;
  std::array<double, kNumWheels> radius{}, depth{};
  double k = 0.0, c = 0.0;
  Solver solver = Solver::kQuickStep;
  PhysicsTiming timing;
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
  dRandSetSeed(1);  // QuickStep's constraint order: same seed, same run (as PhysicsWorld)
  Impl& m = *impl_;
  m.k = k;
  m.c = c;
  m.solver = solver.solver;
  m.world = dWorldCreate();
  m.space = dSimpleSpaceCreate(nullptr);
  m.contacts = dJointGroupCreate(0);
  dWorldSetGravity(m.world, 0, 0, -units::kStandardGravity);
  dWorldSetQuickStepNumIterations(m.world, solver.iterations);
  dWorldSetERP(m.world, solver.erp);
  dWorldSetCFM(m.world, solver.cfm);
  dWorldSetContactSurfaceLayer(m.world, 0.0005);
  dWorldSetAutoDisableFlag(m.world, 0);
  m.ground = physics::make_trimesh(m.space, m.data, m.verts, m.tris, g);
  m.car = physics::build_ode_car(m.world, m.space, cb, wb);
  for (int i = 0; i < kNumWheels; ++i) m.radius[i] = wb[i].radius;
}

BareOdeCar::~BareOdeCar() = default;

void BareOdeCar::step(double h, double rear_spin) {
  BareOdeControls c;
  for (int i = kRearLeft; i <= kRearRight; ++i) {
    c.spin_rate[i] = rear_spin;
    c.spin_torque[i] = kBareDriveTorque;
  }
  step(h, c);
}

void BareOdeCar::step(double h, const BareOdeControls& u) {
  Impl& m = *impl_;
  for (int i = 0; i < kNumWheels; ++i) {
    dJointID j = m.car.joint[i];
    dJointSetHinge2Param(j, dParamSuspensionERP, h * m.k / (h * m.k + m.c));
    dJointSetHinge2Param(j, dParamSuspensionCFM, 1.0 / (h * m.k + m.c));
    if (is_front(i)) physics::drive_steer_angle(j, u.steer, u.steer_torque, h);
    physics::drive_spin_rate(j, u.spin_rate[i], u.spin_torque[i]);
  }
  {
    physics::ScopedTimer timer(m.timing.collide);
    dJointGroupEmpty(m.contacts);
    dGeomID geoms[kNumWheels + 1];
    for (int i = 0; i < kNumWheels; ++i) geoms[i] = dBodyGetFirstGeom(m.car.wheel[i]);
    geoms[kNumWheels] = dBodyGetFirstGeom(m.car.chassis);
    for (int gi = 0; gi <= kNumWheels; ++gi) {
      dContactGeom cg[8];
      const int n = dCollide(geoms[gi], m.ground, 8, cg, sizeof(dContactGeom));
      if (gi < kNumWheels) m.depth[gi] = 0.0;
      for (int j = 0; j < n; ++j) {
        if (gi < kNumWheels) m.depth[gi] = std::max(m.depth[gi], cg[j].depth);
        physics::add_friction_contact(m.world, m.contacts, cg[j], dGeomGetBody(geoms[gi]), 1.0, 0.5, 1e-5);
      }
    }
  }
  physics::ScopedTimer timer(m.timing.solve);
  if (m.solver == Solver::kWorldStep) dWorldStep(m.world, h);
  else dWorldQuickStep(m.world, h);
}

void BareOdeCar::set_rolling_speed(double v) { physics::set_rolling_speed(impl_->car, v, impl_->radius); }

Vec3 BareOdeCar::chassis_position() const { return physics::v3(dBodyGetPosition(impl_->car.chassis)); }
BodyKinematics BareOdeCar::chassis() const { return physics::body_kinematics(impl_->car.chassis); }
double BareOdeCar::joint_error(int i) const { return physics::hinge2_error(impl_->car.joint[i]); }
double BareOdeCar::penetration(int i) const { return impl_->depth[i]; }

double BareOdeCar::mechanical_energy() const { return physics::car_energy(impl_->car); }
std::vector<double> BareOdeCar::state_vector() const { return physics::car_state(impl_->car); }

const PhysicsTiming& BareOdeCar::timing() const { return impl_->timing; }
void BareOdeCar::reset_timing() { impl_->timing = PhysicsTiming{}; }

}  // namespace apex
