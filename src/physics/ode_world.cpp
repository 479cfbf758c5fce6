// PhysicsWorld on ODE: world, space, trimesh ground, the car's five bodies and four Hinge-2 joints, contacts.
#include <ode/ode.h>

#include <cstring>
#include <stdexcept>

#include "core/assert.h"
#include "core/units.h"
#include "physics/ode_library.h"
#include "physics/world.h"

namespace apex {
namespace {

constexpr int kMaxWheelContacts = 8;
constexpr int kMaxChassisContacts = 16;
constexpr intptr_t kGroundTag = -1;
constexpr intptr_t kChassisTag = kNumWheels;

Vec3 v3(const dReal* p) { return {p[0], p[1], p[2]}; }

}  // namespace

struct PhysicsWorld::Impl {
  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contacts = nullptr;
  dTriMeshDataID tri_data = nullptr;
  dGeomID ground = nullptr;
  std::vector<double> verts;           // ODE keeps pointers into these: they live as long as the geom
  std::vector<dTriIndex> tris;
  std::vector<uint16_t> tri_surface;
  SolverSettings solver;

  dBodyID chassis = nullptr;
  std::array<dBodyID, kNumWheels> wheel{};
  std::array<dJointID, kNumWheels> joint{};
  std::array<dJointFeedback, kNumWheels> joint_fb{};
  std::array<double, kNumWheels> radius{};
  std::array<ContactPatch, kNumWheels> patch{};
  std::array<std::array<dJointFeedback, kMaxWheelContacts>, kNumWheels> contact_fb{};
  std::array<int, kNumWheels> n_fb{};

  ~Impl() {
    if (contacts) dJointGroupDestroy(contacts);
    if (world) dWorldDestroy(world);    // destroys bodies and joints
    if (space) dSpaceDestroy(space);    // destroys the geoms in it (cleanup mode on)
    if (tri_data) dGeomTriMeshDataDestroy(tri_data);
  }

  int wheel_of(dGeomID g) const {
    const auto tag = reinterpret_cast<intptr_t>(dGeomGetData(g));
    return (tag >= 0 && tag < kNumWheels) ? static_cast<int>(tag) : -1;
  }
};

PhysicsWorld::PhysicsWorld(const GroundMesh& ground, const SolverSettings& solver) : impl_(new Impl) {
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
  m.verts = ground.vertices;
  m.tris.assign(ground.indices.begin(), ground.indices.end());
  m.tri_surface = ground.triangle_surface;
  m.tri_data = dGeomTriMeshDataCreate();
  dGeomTriMeshDataBuildDouble(m.tri_data, m.verts.data(), 3 * sizeof(double), static_cast<int>(m.verts.size() / 3),
                              m.tris.data(), static_cast<int>(m.tris.size()), 3 * sizeof(dTriIndex));
  m.ground = dCreateTriMesh(m.space, m.tri_data, nullptr, nullptr, nullptr);
  dGeomSetData(m.ground, reinterpret_cast<void*>(kGroundTag));
}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::set_solver(const SolverSettings& s) {
  impl_->solver = s;
  dWorldSetQuickStepNumIterations(impl_->world, s.iterations);
  dWorldSetERP(impl_->world, s.erp);
  dWorldSetCFM(impl_->world, s.cfm);
}

namespace {

// Wheel body orientation for a chassis orientation: ODE cylinders and our wheel frames have their axis along local
// z; rotate -90 deg about x so local z is the car's left axis.
Quat wheel_orientation(const Quat& chassis) {
  return chassis * Quat(Eigen::AngleAxisd(-0.5 * units::kPi, Vec3::UnitX()));
}

void set_pose(dBodyID b, const Vec3& p, const Quat& q) {
  dBodySetPosition(b, p.x(), p.y(), p.z());
  const dQuaternion qd = {q.w(), q.x(), q.y(), q.z()};
  dBodySetQuaternion(b, qd);
  dBodySetLinearVel(b, 0, 0, 0);
  dBodySetAngularVel(b, 0, 0, 0);
  dBodySetForce(b, 0, 0, 0);
  dBodySetTorque(b, 0, 0, 0);
  dBodyEnable(b);
}

}  // namespace

void PhysicsWorld::build_car(const ChassisBuild& c, const std::array<WheelBuild, kNumWheels>& wheels) {
  Impl& m = *impl_;
  APEX_ASSERT(m.chassis == nullptr);
  m.chassis = dBodyCreate(m.world);
  dMass mass;
  dMassSetParameters(&mass, c.mass, 0, 0, 0, c.inertia.x(), c.inertia.y(), c.inertia.z(), 0, 0, 0);
  dBodySetMass(m.chassis, &mass);
  set_pose(m.chassis, c.position, c.orientation);
  dGeomID box = dCreateBox(m.space, c.box_size.x(), c.box_size.y(), c.box_size.z());
  dGeomSetBody(box, m.chassis);
  dGeomSetOffsetPosition(box, c.box_offset.x(), c.box_offset.y(), c.box_offset.z());
  dGeomSetData(box, reinterpret_cast<void*>(kChassisTag));

  const Vec3 up = c.orientation * Vec3::UnitZ(), left = c.orientation * Vec3::UnitY();
  const Quat wq = wheel_orientation(c.orientation);
  for (int i = 0; i < kNumWheels; ++i) {
    const WheelBuild& w = wheels[i];
    dBodyID b = dBodyCreate(m.world);
    const double Id = w.mass * (3.0 * w.radius * w.radius + w.width * w.width) / 12.0;
    dMassSetParameters(&mass, w.mass, 0, 0, 0, Id, Id, w.spin_inertia, 0, 0, 0);
    dBodySetMass(b, &mass);
    set_pose(b, w.position, wq);
    // Contact shape: a sphere of the tire radius. It gives one contact per triangle with the triangle's normal,
    // continuous across the edges of a flat or smoothly curved mesh. ODE's cylinder-trimesh collider gives 1-3
    // points that jump where the tire crosses a triangle edge; on the 25 m flat grid those jumps (left and right
    // wheels cross edges at different times) made a car at 60 % throttle drift 0.67 m in 300 m against 0.07 m with
    // the sphere. The tire's width lives in the tire model; the sphere reaches 0.1-0.2 m further sideways than the
    // tread, which matters only against walls.
    dGeomID g = dCreateSphere(m.space, w.radius);
    dGeomSetBody(g, b);
    dGeomSetData(g, reinterpret_cast<void*>(static_cast<intptr_t>(i)));
    m.wheel[i] = b;
    m.radius[i] = w.radius;

    dJointID j = dJointCreateHinge2(m.world, nullptr);
    dJointAttach(j, m.chassis, b);
    dJointSetHinge2Anchor(j, w.position.x(), w.position.y(), w.position.z());
    const dReal a1[3] = {up.x(), up.y(), up.z()}, a2[3] = {left.x(), left.y(), left.z()};
    dJointSetHinge2Axes(j, a1, a2);
    const double lim = w.steerable ? w.max_steer : 0.0;
    dJointSetHinge2Param(j, dParamLoStop, -lim);
    dJointSetHinge2Param(j, dParamHiStop, lim);
    dJointSetHinge2Param(j, dParamStopERP, 0.8);
    dJointSetHinge2Param(j, dParamStopCFM, 1e-8);
    dJointSetFeedback(j, &m.joint_fb[i]);
    m.joint[i] = j;
  }
}

void PhysicsWorld::place_car(const ChassisBuild& c, const std::array<WheelBuild, kNumWheels>& wheels) {
  Impl& m = *impl_;
  APEX_ASSERT(m.chassis != nullptr);
  // The joints hold their anchors and axes relative to the bodies, so a rigid move of the build configuration
  // keeps them satisfied: the car is as freshly built, at rest, steering centred.
  set_pose(m.chassis, c.position, c.orientation);
  const Quat wq = wheel_orientation(c.orientation);
  for (int i = 0; i < kNumWheels; ++i) set_pose(m.wheel[i], wheels[i].position, wq);
  for (ContactPatch& p : m.patch) p = ContactPatch{};
}

void PhysicsWorld::set_rolling_speed(double v, const std::array<double, kNumWheels>& radius) {
  Impl& m = *impl_;
  const dReal* R = dBodyGetRotation(m.chassis);
  const Vec3 fwd(R[0], R[4], R[8]), left(R[1], R[5], R[9]);
  const Vec3 vel = v * fwd;
  dBodySetLinearVel(m.chassis, vel.x(), vel.y(), vel.z());
  for (int i = 0; i < kNumWheels; ++i) {
    dBodySetLinearVel(m.wheel[i], vel.x(), vel.y(), vel.z());
    const Vec3 w = (v / radius[i]) * left;
    dBodySetAngularVel(m.wheel[i], w.x(), w.y(), w.z());
  }
}

void PhysicsWorld::set_suspension(int i, double erp, double cfm) {
  dJointSetHinge2Param(impl_->joint[i], dParamSuspensionERP, erp);
  dJointSetHinge2Param(impl_->joint[i], dParamSuspensionCFM, cfm);
}

void PhysicsWorld::set_steer_target(int i, double angle, double max_torque, double dt) {
  // Hinge-2 angle 1 is the chassis relative to the wheel: a wheel turned left by a reads -a.
  const double current = -dJointGetHinge2Angle1(impl_->joint[i]);
  const double rate = 0.5 * (angle - current) / dt;
  dJointSetHinge2Param(impl_->joint[i], dParamVel, -rate);
  dJointSetHinge2Param(impl_->joint[i], dParamFMax, max_torque);
}

void PhysicsWorld::set_spin_rate(int i, double rate, double max_torque) {
  dJointSetHinge2Param(impl_->joint[i], dParamVel2, -rate);  // same sign convention as angle 1
  dJointSetHinge2Param(impl_->joint[i], dParamFMax2, max_torque);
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
  dJointGroupEmpty(m.contacts);
  // Wheels: normal-only contacts (mu = 0: ODE adds no friction rows); the tire model supplies the tangential
  // forces. The contact softness is the tire's radial spring, split over the contact points in parallel.
  for (int i = 0; i < kNumWheels; ++i) {
    dContactGeom cg[kMaxWheelContacts];
    dGeomID g = dBodyGetFirstGeom(m.wheel[i]);
    const int n = dCollide(g, m.ground, kMaxWheelContacts, cg, sizeof(dContactGeom));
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
    const int tri = c0.side2;
    p.surface = (tri >= 0 && tri < static_cast<int>(m.tri_surface.size())) ? m.tri_surface[tri] : 0;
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
  dContactGeom cg[kMaxChassisContacts];
  dGeomID box = dBodyGetFirstGeom(m.chassis);
  const int n = dCollide(box, m.ground, kMaxChassisContacts, cg, sizeof(dContactGeom));
  for (int j = 0; j < n; ++j) {
    dContact ct;
    std::memset(&ct, 0, sizeof ct);
    ct.geom = cg[j];
    ct.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    ct.surface.mu = 0.8;
    ct.surface.soft_erp = 0.2;
    ct.surface.soft_cfm = 1e-6;
    dJointID cj = dJointCreateContact(m.world, m.contacts, &ct);
    dJointAttach(cj, m.chassis, nullptr);
  }
}

void PhysicsWorld::step(double dt) {
  Impl& m = *impl_;
  if (m.solver.solver == Solver::kWorldStep) dWorldStep(m.world, dt);
  else dWorldQuickStep(m.world, dt);
  for (int i = 0; i < kNumWheels; ++i) {
    double fz = 0.0;
    for (int j = 0; j < m.n_fb[i]; ++j) fz += v3(m.contact_fb[i][j].f1).dot(m.patch[i].normal);
    m.patch[i].normal_force = std::max(fz, 0.0);
  }
}

const ContactPatch& PhysicsWorld::patch(int i) const { return impl_->patch[i]; }

static BodyKinematics body_kin(dBodyID b) {
  BodyKinematics k;
  k.position = v3(dBodyGetPosition(b));
  const dReal* q = dBodyGetQuaternion(b);
  k.orientation = Quat(q[0], q[1], q[2], q[3]);
  k.velocity = v3(dBodyGetLinearVel(b));
  k.angular_velocity = v3(dBodyGetAngularVel(b));
  return k;
}

WheelKinematics PhysicsWorld::wheel(int i) const {
  const Impl& m = *impl_;
  WheelKinematics w;
  w.body = body_kin(m.wheel[i]);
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

BodyKinematics PhysicsWorld::chassis() const { return body_kin(impl_->chassis); }

double PhysicsWorld::steer_axis_torque(int i) const {
  const Impl& m = *impl_;
  dVector3 a1;
  dJointGetHinge2Axis1(m.joint[i], a1);
  return v3(m.joint_fb[i].t2).dot(v3(a1));
}

double PhysicsWorld::joint_error(int i) const {
  dVector3 a1, a2;
  dJointGetHinge2Axis1(impl_->joint[i], a1);
  dJointGetHinge2Axis2(impl_->joint[i], a2);
  return std::asin(std::min(1.0, std::fabs(v3(a1).dot(v3(a2)))));
}

std::vector<double> PhysicsWorld::state_vector() const {
  std::vector<double> s;
  auto add = [&](dBodyID b) {
    for (const dReal* p : {dBodyGetPosition(b), dBodyGetLinearVel(b), dBodyGetAngularVel(b)}) s.insert(s.end(), p, p + 3);
    const dReal* q = dBodyGetQuaternion(b);
    s.insert(s.end(), q, q + 4);
  };
  add(impl_->chassis);
  for (dBodyID w : impl_->wheel) add(w);
  return s;
}

}  // namespace apex
