// PhysicsWorld on ODE: world, space, trimesh ground, the car's five bodies and four Hinge-2 joints, contacts.
#include <ode/ode.h>

#include <cstring>
#include <stdexcept>

#include "core/assert.h"
#include "core/units.h"
#include "physics/ode_car_build.h"
#include "physics/ode_ground.h"
#include "physics/ode_library.h"
#include "physics/world.h"

namespace apex {
namespace {

constexpr int kMaxWheelContacts = 8;
constexpr int kMaxChassisContacts = 16;
constexpr intptr_t kChassisTag = kNumWheels;
// [m] ground tiles within this of the spawn are built before the first step; the rest while the car drives (a
// car reaching one early builds it then)
constexpr double kNearGround = 50.0;

using physics::v3;

}  // namespace

struct PhysicsWorld::Impl {
  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contacts = nullptr;
  const GroundMesh* ground_mesh = nullptr;
  std::unique_ptr<physics::OdeGround> ground;  // over the GroundMesh's arrays
  std::vector<dContactGeom> hits;              // collide()'s contacts, reused every step
  SolverSettings solver;

  dBodyID chassis = nullptr;
  std::array<dBodyID, kNumWheels> wheel{};
  std::array<dJointID, kNumWheels> joint{};
  std::array<dJointFeedback, kNumWheels> joint_fb{};
  std::array<double, kNumWheels> radius{};
  std::array<ContactPatch, kNumWheels> patch{};
  std::array<std::array<dJointFeedback, kMaxWheelContacts>, kNumWheels> contact_fb{};
  std::array<int, kNumWheels> n_fb{};
  PhysicsTiming timing;

  ~Impl() {
    ground.reset();                     // stops its worker
    if (contacts) dJointGroupDestroy(contacts);
    if (world) dWorldDestroy(world);    // destroys bodies and joints
    if (space) dSpaceDestroy(space);    // destroys the geoms in it (cleanup mode on)
  }

  int wheel_of(dGeomID g) const {
    const auto tag = reinterpret_cast<intptr_t>(dGeomGetData(g));
    return (tag >= 0 && tag < kNumWheels) ? static_cast<int>(tag) : -1;
  }
};

PhysicsWorld::PhysicsWorld(const GroundMesh& ground, const SolverSettings& solver, bool background_ground)
    : impl_(new Impl) {
  physics::ensure_ode_initialised();
  dRandSetSeed(1);  // QuickStep reorders constraints with ODE's global generator: same seed, same run
  Impl& m = *impl_;
  m.world = dWorldCreate();
  m.space = dSimpleSpaceCreate(nullptr);
  m.contacts = dJointGroupCreate(0);
  dWorldSetGravity(m.world, 0, 0, -units::kStandardGravity);
  dWorldSetContactSurfaceLayer(m.world, 0.0005);
  dWorldSetAutoDisableFlag(m.world, 0);
  set_solver(solver);

  if (ground.triangle_count() == 0) throw std::invalid_argument("ground has no triangles");
  m.ground_mesh = &ground;
  m.ground = std::make_unique<physics::OdeGround>(ground, ground.spawn_position, kNearGround, background_ground);
}

void PhysicsWorld::finish_ground() { impl_->ground->finish(); }

std::pair<size_t, size_t> PhysicsWorld::ground_pieces() const {
  return {impl_->ground->built(), impl_->ground->tiles()};
}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::set_solver(const SolverSettings& s) {
  impl_->solver = s;
  dWorldSetQuickStepNumIterations(impl_->world, s.iterations);
  dWorldSetERP(impl_->world, s.erp);
  dWorldSetCFM(impl_->world, s.cfm);
}


void PhysicsWorld::build_car(const ChassisBuild& c, const std::array<WheelBuild, kNumWheels>& wheels) {
  Impl& m = *impl_;
  APEX_ASSERT(m.chassis == nullptr);
  const physics::OdeCar car = physics::build_ode_car(m.world, m.space, c, wheels);
  m.chassis = car.chassis;
  m.wheel = car.wheel;
  m.joint = car.joint;
  dGeomSetData(dBodyGetFirstGeom(m.chassis), reinterpret_cast<void*>(kChassisTag));
  for (int i = 0; i < kNumWheels; ++i) {
    dGeomSetData(dBodyGetFirstGeom(m.wheel[i]), reinterpret_cast<void*>(static_cast<intptr_t>(i)));
    m.radius[i] = wheels[i].radius;
    dJointSetFeedback(m.joint[i], &m.joint_fb[i]);
  }
}

void PhysicsWorld::place_car(const ChassisBuild& c, const std::array<WheelBuild, kNumWheels>& wheels) {
  Impl& m = *impl_;
  APEX_ASSERT(m.chassis != nullptr);
  physics::place_ode_car(physics::OdeCar{m.chassis, m.wheel, m.joint}, c, wheels);
  for (ContactPatch& p : m.patch) p = ContactPatch{};
}

void PhysicsWorld::set_rolling_speed(double v, const std::array<double, kNumWheels>& radius) {
  const Impl& m = *impl_;
  physics::set_rolling_speed({m.chassis, m.wheel, m.joint}, v, radius);
}

void PhysicsWorld::set_suspension(int i, double erp, double cfm) {
  dJointSetHinge2Param(impl_->joint[i], dParamSuspensionERP, erp);
  dJointSetHinge2Param(impl_->joint[i], dParamSuspensionCFM, cfm);
}

void PhysicsWorld::set_steer_target(int i, double angle, double max_torque, double dt) {
  physics::drive_steer_angle(impl_->joint[i], angle, max_torque, dt);
}

void PhysicsWorld::set_spin_rate(int i, double rate, double max_torque) {
  physics::drive_spin_rate(impl_->joint[i], rate, max_torque);
}

void PhysicsWorld::add_wheel_force(int i, const Vec3& f, const Vec3& p) {
  dBodyAddForceAtPos(impl_->wheel[i], f.x(), f.y(), f.z(), p.x(), p.y(), p.z());
}

void PhysicsWorld::add_wheel_torque(int i, const Vec3& t) { dBodyAddTorque(impl_->wheel[i], t.x(), t.y(), t.z()); }

void PhysicsWorld::add_chassis_force(const Vec3& f, const Vec3& p) {
  dBodyAddForceAtPos(impl_->chassis, f.x(), f.y(), f.z(), p.x(), p.y(), p.z());
}

void PhysicsWorld::add_strut_force(int i, double force) {
  Impl& m = *impl_;
  dVector3 a, anchor;
  dJointGetHinge2Axis1(m.joint[i], a);
  dJointGetHinge2Anchor(m.joint[i], anchor);
  const Vec3 f = force * v3(a);
  dBodyAddForce(m.wheel[i], -f.x(), -f.y(), -f.z());
  dBodyAddForceAtPos(m.chassis, f.x(), f.y(), f.z(), anchor[0], anchor[1], anchor[2]);
}

void PhysicsWorld::collide(const std::array<TireContact, kNumWheels>& tires, double dt) {
  Impl& m = *impl_;
  physics::ScopedTimer timer(m.timing.collide);
  dJointGroupEmpty(m.contacts);
  // Wheels: normal-only contacts (mu = 0: ODE adds no friction rows); the tire model supplies the tangential
  // forces. The contact softness is the tire's radial spring, split over the contact points in parallel.
  for (int i = 0; i < kNumWheels; ++i) {
    m.hits.clear();
    m.ground->collide(dBodyGetFirstGeom(m.wheel[i]), kMaxWheelContacts, m.hits);
    const dContactGeom* cg = m.hits.data();
    const int n = static_cast<int>(m.hits.size());
    ContactPatch& p = m.patch[i];
    const double fz_prev = p.normal_force;
    p = ContactPatch{};
    p.normal_force = n > 0 ? fz_prev : 0.0;
    p.contacts = n;
    m.n_fb[i] = n;
    if (n == 0) continue;
    // One contact per tire: the deepest. Near a triangle edge the sphere touches both triangles and ODE returns
    // two nearly identical points; two redundant rows made the load jump by +-40 % for a step each time a wheel
    // crossed an edge. The tire model works with one patch anyway.
    int deepest = 0;
    for (int j = 1; j < n; ++j)
      if (cg[j].depth > cg[deepest].depth) deepest = j;
    const dContactGeom& c0 = cg[deepest];
    p.contacts = 1;
    m.n_fb[i] = 1;
    p.depth = c0.depth;
    p.point = v3(c0.pos);
    p.normal = v3(c0.normal);
    const std::vector<uint16_t>& tri_surface = m.ground_mesh->triangle_surface;
    const int tri = c0.side2;
    p.surface = (tri >= 0 && tri < static_cast<int>(tri_surface.size())) ? tri_surface[tri] : 0;
    const double k = tires[i].stiffness, c = tires[i].damping;
    dContact ct;
    std::memset(&ct, 0, sizeof ct);
    ct.geom = c0;
    ct.surface.mode = dContactSoftERP | dContactSoftCFM;
    ct.surface.mu = 0.0;
    ct.surface.soft_erp = dt * k / (dt * k + c);
    ct.surface.soft_cfm = 1.0 / (dt * k + c);
    dJointID cj = dJointCreateContact(m.world, m.contacts, &ct);
    dJointAttach(cj, m.wheel[i], nullptr);
    dJointSetFeedback(cj, &m.contact_fb[i][0]);
  }
  // Chassis (body touching the ground when bottoming or rolled): ordinary ODE Coulomb friction.
  m.hits.clear();
  m.ground->collide(dBodyGetFirstGeom(m.chassis), kMaxChassisContacts, m.hits);
  for (const dContactGeom& c : m.hits) physics::add_friction_contact(m.world, m.contacts, c, m.chassis, 0.8, 0.2, 1e-6);
}

void PhysicsWorld::step(double dt) {
  Impl& m = *impl_;
  {
    physics::ScopedTimer timer(m.timing.solve);
    if (m.solver.solver == Solver::kWorldStep) dWorldStep(m.world, dt);
    else dWorldQuickStep(m.world, dt);
  }
  for (int i = 0; i < kNumWheels; ++i) {
    double fz = 0.0;
    for (int j = 0; j < m.n_fb[i]; ++j) fz += v3(m.contact_fb[i][j].f1).dot(m.patch[i].normal);
    m.patch[i].normal_force = std::max(fz, 0.0);
  }
}

const ContactPatch& PhysicsWorld::patch(int i) const { return impl_->patch[i]; }

WheelKinematics PhysicsWorld::wheel(int i) const {
  const Impl& m = *impl_;
  WheelKinematics w;
  w.body = physics::body_kinematics(m.wheel[i]);
  dVector3 a1, a2, p1, p2;
  dJointGetHinge2Axis1(m.joint[i], a1);
  dJointGetHinge2Axis2(m.joint[i], a2);
  dJointGetHinge2Anchor(m.joint[i], p1);
  dJointGetHinge2Anchor2(m.joint[i], p2);
  w.strut_axis = v3(a1);
  w.spin_axis = v3(a2);
  w.steer_angle = -dJointGetHinge2Angle1(m.joint[i]);
  w.spin_rate = -dJointGetHinge2Angle2Rate(m.joint[i]);
  w.travel = (v3(p2) - v3(p1)).dot(w.strut_axis);
  dVector3 va;
  dBodyGetPointVel(m.chassis, p1[0], p1[1], p1[2], va);
  w.travel_rate = (w.body.velocity - v3(va)).dot(w.strut_axis);
  return w;
}

BodyKinematics PhysicsWorld::chassis() const { return physics::body_kinematics(impl_->chassis); }

double PhysicsWorld::steer_axis_torque(int i) const {
  const Impl& m = *impl_;
  dVector3 a1;
  dJointGetHinge2Axis1(m.joint[i], a1);
  return v3(m.joint_fb[i].t2).dot(v3(a1));
}

double PhysicsWorld::joint_error(int i) const { return physics::hinge2_error(impl_->joint[i]); }

double PhysicsWorld::mechanical_energy() const {
  return physics::car_energy({impl_->chassis, impl_->wheel, impl_->joint});
}

std::vector<double> PhysicsWorld::state_vector() const {
  return physics::car_state({impl_->chassis, impl_->wheel, impl_->joint});
}

const PhysicsTiming& PhysicsWorld::timing() const { return impl_->timing; }
void PhysicsWorld::reset_timing() { impl_->timing = PhysicsTiming{}; }

}  // namespace apex
