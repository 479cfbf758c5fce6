// PhysicsWorld on ODE: world, trimesh ground, each car's five bodies and four Hinge-2 joints in its own nested
// space, contacts (wheel-ground for the tire model, everything else Coulomb friction).
#include <ode/ode.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "core/assert.h"
#include "core/units.h"
#include "physics/ode_car_build.h"
#include "physics/ode_ground.h"
#include "physics/ode_library.h"
#include "physics/wheel_ground.h"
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

struct PhysicsCar::Impl {
  CarId id = 0;
  dWorldID world = nullptr;
  dSpaceID space = nullptr;                     // this car's geoms (box + four spheres), nested in the cars' space
  dBodyID chassis = nullptr;
  std::array<dBodyID, kNumWheels> wheel{};
  std::array<dJointID, kNumWheels> joint{};
  std::array<dJointFeedback, kNumWheels> joint_fb{};
  std::array<ContactPatch, kNumWheels> patch{};
  std::array<dJointFeedback, kNumWheels> contact_fb{};
  std::array<int, kNumWheels> n_fb{};
  std::array<TireContact, kNumWheels> tire{};
  int car_contacts = 0;
  int chassis_contacts = 0;         // chassis box against the ground this step
  bool chassis_barrier = false;     // ... one of them on a barrier-kind surface

  physics::OdeCar ode() const { return {chassis, wheel, joint}; }

  // The wheel bodies turn with the chassis about their axles (world.h, PhysicsCar): the torques applied to them
  // about the axle go to the chassis before the solver ...
  void carry_spin_torque() {
    const dReal* tc = dBodyGetTorque(chassis);
    Vec3 to_chassis = v3(tc);
    for (int i = 0; i < kNumWheels; ++i) {
      dVector3 a;
      dJointGetHinge2Axis2(joint[i], a);
      const Vec3 axis = v3(a), t = v3(dBodyGetTorque(wheel[i]));
      const Vec3 spin = t.dot(axis) * axis;
      const Vec3 kept = t - spin;
      dBodySetTorque(wheel[i], kept.x(), kept.y(), kept.z());
      to_chassis += spin;
    }
    dBodySetTorque(chassis, to_chassis.x(), to_chassis.y(), to_chassis.z());
  }
  // ... and their spin relative to the chassis is zero after it.
  void lock_wheel_spin() {
    const Vec3 wc = v3(dBodyGetAngularVel(chassis));
    for (int i = 0; i < kNumWheels; ++i) {
      dVector3 a;
      dJointGetHinge2Axis2(joint[i], a);
      const Vec3 axis = v3(a), w = v3(dBodyGetAngularVel(wheel[i]));
      const Vec3 locked = w - (w - wc).dot(axis) * axis;
      dBodySetAngularVel(wheel[i], locked.x(), locked.y(), locked.z());
    }
  }
};

namespace {

// Geom data: the car's id and which of its bodies (0-3 wheels, kChassisTag the box), packed in the pointer.
void* geom_tag(CarId car, intptr_t part) { return reinterpret_cast<void*>(static_cast<intptr_t>(car) * 8 + part); }

// Car against car: painted body panels and tires against them. Coulomb friction mu 0.5 (rubber or steel on
// painted steel, 0.4-0.7), a little restitution (crash-test bodies rebound at 0.1-0.2 of the closing speed), and a
// soft contact (ERP 0.2, CFM 1e-5 m/N per contact: stiff as a panel, but no explosive penetration recovery).
constexpr double kCarCarMu = 0.5, kCarCarBounce = 0.1, kCarCarErp = 0.2, kCarCarCfm = 1e-5;
constexpr int kMaxCarCarContacts = 8;

}  // namespace

struct PhysicsWorld::Impl {
  dWorldID world = nullptr;
  dSpaceID cars_space = nullptr;                // one nested space per car
  dJointGroupID contacts = nullptr;
  const GroundMesh* ground_mesh = nullptr;
  std::unique_ptr<physics::OdeGround> ground;  // over the GroundMesh's arrays
  std::unique_ptr<physics::WheelGround> wheel_ground;  // the wheels' contacts with the triangles
  std::vector<dContactGeom> hits;              // collide()'s contacts, reused every step
  std::vector<physics::SphereContact> wheel_hits;
  std::vector<std::unique_ptr<PhysicsCar>> cars;
  SolverSettings solver;
  PhysicsTiming timing;

  ~Impl() {
    ground.reset();                     // stops its worker
    cars.clear();
    if (contacts) dJointGroupDestroy(contacts);
    if (world) dWorldDestroy(world);    // destroys bodies and joints
    if (cars_space) dSpaceDestroy(cars_space);  // destroys the car spaces and their geoms (cleanup mode on)
  }

  struct Aabb {
    std::array<dReal, 6> all{};                        // the car's five parts together
    std::array<std::array<dReal, 6>, 1 + kNumWheels> part{};
  };
  std::vector<std::array<dGeomID, 1 + kNumWheels>> parts;  // collide_cars()'s, reused every step
  std::vector<Aabb> boxes;

  void collide_with_ground(PhysicsCar::Impl& c, double dt);
  void collide_cars();
  void car_contact(CarId ca, dGeomID a, CarId cb, dGeomID b);
  /// The ground triangle `tri` (a contact's side2) is on a barrier-kind surface.
  bool is_barrier(int tri) const {
    const std::vector<uint16_t>& ts = ground_mesh->triangle_surface;
    if (tri < 0 || tri >= static_cast<int>(ts.size()) || ts[tri] >= ground_mesh->surfaces.size()) return false;
    return ground_mesh->surfaces[ts[tri]].kind == SurfaceKind::kBarrier;
  }
};

PhysicsCar::PhysicsCar(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
PhysicsCar::~PhysicsCar() = default;

PhysicsWorld::PhysicsWorld(const GroundMesh& ground, const SolverSettings& solver, bool background_ground)
    : impl_(new Impl) {
  physics::ensure_ode_initialised();
  dRandSetSeed(1);  // QuickStep reorders constraints with ODE's global generator: same seed, same run
  Impl& m = *impl_;
  m.world = dWorldCreate();
  m.cars_space = dSimpleSpaceCreate(nullptr);
  m.contacts = dJointGroupCreate(0);
  dWorldSetGravity(m.world, 0, 0, -units::kStandardGravity);
  dWorldSetContactSurfaceLayer(m.world, 0.0005);
  dWorldSetAutoDisableFlag(m.world, 0);
  set_solver(solver);

  if (ground.triangle_count() == 0 && !ground.terrain) throw std::invalid_argument("ground has no triangles");
  m.ground_mesh = &ground;
  m.ground = std::make_unique<physics::OdeGround>(ground, ground.spawn_position, kNearGround, background_ground);
  m.wheel_ground = std::make_unique<physics::WheelGround>(ground);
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

CarId PhysicsWorld::add_car(const ChassisBuild& c, const std::array<WheelBuild, kNumWheels>& wheels) {
  Impl& m = *impl_;
  auto car = std::make_unique<PhysicsCar::Impl>();
  car->id = static_cast<CarId>(m.cars.size());
  car->world = m.world;
  car->space = dSimpleSpaceCreate(m.cars_space);
  const physics::OdeCar ode = physics::build_ode_car(m.world, car->space, c, wheels);
  car->chassis = ode.chassis;
  car->wheel = ode.wheel;
  car->joint = ode.joint;
  dGeomSetData(dBodyGetFirstGeom(car->chassis), geom_tag(car->id, kChassisTag));
  for (int i = 0; i < kNumWheels; ++i) {
    dGeomSetData(dBodyGetFirstGeom(car->wheel[i]), geom_tag(car->id, i));
    dJointSetFeedback(car->joint[i], &car->joint_fb[i]);
  }
  m.cars.push_back(std::unique_ptr<PhysicsCar>(new PhysicsCar(std::move(car))));
  return m.cars.back()->id();
}

int PhysicsWorld::car_count() const { return static_cast<int>(impl_->cars.size()); }
PhysicsCar& PhysicsWorld::car(CarId id) { return *impl_->cars.at(static_cast<size_t>(id)); }
const PhysicsCar& PhysicsWorld::car(CarId id) const { return *impl_->cars.at(static_cast<size_t>(id)); }

CarId PhysicsCar::id() const { return impl_->id; }

void PhysicsCar::place(const ChassisBuild& c, const std::array<WheelBuild, kNumWheels>& wheels) {
  physics::place_ode_car(impl_->ode(), c, wheels);
  for (ContactPatch& p : impl_->patch) p = ContactPatch{};
  impl_->chassis_contacts = 0;
  impl_->chassis_barrier = false;
}

void PhysicsCar::set_rolling_speed(double v, const std::array<double, kNumWheels>& radius) {
  physics::set_rolling_speed(impl_->ode(), v, radius);
  impl_->lock_wheel_spin();
}

void PhysicsCar::set_tire_contact(const std::array<TireContact, kNumWheels>& tires) { impl_->tire = tires; }

void PhysicsCar::set_suspension(int i, double erp, double cfm) {
  dJointSetHinge2Param(impl_->joint[i], dParamSuspensionERP, erp);
  dJointSetHinge2Param(impl_->joint[i], dParamSuspensionCFM, cfm);
}

void PhysicsCar::set_steer_target(int i, double angle, double max_torque, double dt) {
  physics::drive_steer_angle(impl_->joint[i], angle, max_torque, dt);
}

void PhysicsCar::add_wheel_force(int i, const Vec3& f, const Vec3& p) {
  dBodyAddForceAtPos(impl_->wheel[i], f.x(), f.y(), f.z(), p.x(), p.y(), p.z());
}

void PhysicsCar::add_wheel_torque(int i, const Vec3& t) { dBodyAddTorque(impl_->wheel[i], t.x(), t.y(), t.z()); }

void PhysicsCar::add_chassis_force(const Vec3& f, const Vec3& p) {
  dBodyAddForceAtPos(impl_->chassis, f.x(), f.y(), f.z(), p.x(), p.y(), p.z());
}

void PhysicsCar::add_strut_force(int i, double force) {
  Impl& m = *impl_;
  dVector3 a, anchor;
  dJointGetHinge2Axis1(m.joint[i], a);
  dJointGetHinge2Anchor(m.joint[i], anchor);
  const Vec3 f = force * v3(a);
  dBodyAddForce(m.wheel[i], -f.x(), -f.y(), -f.z());
  dBodyAddForceAtPos(m.chassis, f.x(), f.y(), f.z(), anchor[0], anchor[1], anchor[2]);
}

void PhysicsWorld::Impl::collide_with_ground(PhysicsCar::Impl& car, double dt) {
  // Wheels: normal-only contacts (mu = 0: ODE adds no friction rows); the tire model supplies the tangential
  // forces. The contact softness is the tire's radial spring.
  for (int i = 0; i < kNumWheels; ++i) {
    // The triangles' contacts from the wheels' own grid (physics/wheel_ground.h: the contacts ODE's sphere-trimesh
    // collider makes, without its tree), then the terrain's from ODE's heightfield.
    const dGeomID sphere = dBodyGetFirstGeom(car.wheel[i]);
    wheel_hits.clear();
    wheel_ground->sphere(v3(dGeomGetPosition(sphere)), dGeomSphereGetRadius(sphere), wheel_hits);
    hits.clear();
    for (const physics::SphereContact& w : wheel_hits) {
      dContactGeom g;
      std::memset(&g, 0, sizeof g);
      for (int a = 0; a < 3; ++a) g.pos[a] = w.point[a], g.normal[a] = w.normal[a];
      g.depth = w.depth;
      g.g1 = sphere;
      g.side1 = -1;
      g.side2 = static_cast<int>(w.triangle);
      hits.push_back(g);
    }
    ground->collide_terrain(sphere, kMaxWheelContacts, hits);
    const dContactGeom* cg = hits.data();
    const int n = static_cast<int>(hits.size());
    ContactPatch& p = car.patch[i];
    const double fz_prev = p.normal_force;
    p = ContactPatch{};
    p.normal_force = n > 0 ? fz_prev : 0.0;
    car.n_fb[i] = 0;
    if (n == 0) continue;
    // One contact per tire: the deepest. Near a triangle edge the sphere touches both triangles and ODE returns
    // two nearly identical points; two redundant rows made the load jump by +-40 % for a step each time a wheel
    // crossed an edge. The tire model works with one patch anyway.
    int deepest = 0;
    for (int j = 1; j < n; ++j)
      if (cg[j].depth > cg[deepest].depth) deepest = j;
    const dContactGeom& c0 = cg[deepest];
    p.contacts = 1;
    car.n_fb[i] = 1;
    p.depth = c0.depth;
    p.point = v3(c0.pos);
    p.normal = v3(c0.normal);
    const std::vector<uint16_t>& tri_surface = ground_mesh->triangle_surface;
    const int tri = c0.side2;
    p.surface = (tri >= 0 && tri < static_cast<int>(tri_surface.size())) ? tri_surface[tri] : 0;
    if (tri == physics::kTerrainContact && ground_mesh->terrain) p.surface = ground_mesh->terrain->surface;
    // The deepest contact names the patch's surface; a wall touched beside the road by the tire's shoulder is any.
    for (int j = 0; j < n && !p.barrier; ++j) p.barrier = is_barrier(cg[j].side2);
    const double k = car.tire[i].stiffness, c = car.tire[i].damping;
    dContact ct;
    std::memset(&ct, 0, sizeof ct);
    ct.geom = c0;
    ct.surface.mode = dContactSoftERP | dContactSoftCFM;
    ct.surface.mu = 0.0;
    ct.surface.soft_erp = dt * k / (dt * k + c);
    ct.surface.soft_cfm = 1.0 / (dt * k + c);
    dJointID cj = dJointCreateContact(world, contacts, &ct);
    dJointAttach(cj, car.wheel[i], nullptr);
    dJointSetFeedback(cj, &car.contact_fb[i]);
  }
  // Chassis (body touching the ground when bottoming or rolled): ordinary ODE Coulomb friction.
  hits.clear();
  ground->collide(dBodyGetFirstGeom(car.chassis), kMaxChassisContacts, hits);
  car.chassis_contacts = static_cast<int>(hits.size());
  car.chassis_barrier = false;
  for (const dContactGeom& c : hits) {
    physics::add_friction_contact(world, contacts, c, car.chassis, 0.8, 0.2, 1e-6);
    car.chassis_barrier = car.chassis_barrier || is_barrier(c.side2);
  }
}

// Car against car, in an order fixed by the cars' ids and their parts (box, then wheels fl fr rl rr): car i's
// parts against car j's, i < j, for every pair whose bounding boxes overlap. Not dSpaceCollide over the cars'
// space: a simple space walks its geoms in the order they last moved, which after a replay restores a keyframe
// (the bodies set in another order than ODE's step moves them) would create the same contacts in another order,
// and the solver's result depends on the order of its rows in the last bits.
void PhysicsWorld::Impl::collide_cars() {
  const size_t n = cars.size();
  parts.resize(n);
  boxes.resize(n);
  for (size_t k = 0; k < n; ++k) {
    const PhysicsCar::Impl& c = *cars[k]->impl_;
    parts[k][0] = dBodyGetFirstGeom(c.chassis);
    for (int i = 0; i < kNumWheels; ++i) parts[k][1 + i] = dBodyGetFirstGeom(c.wheel[i]);
    Aabb& box = boxes[k];
    for (size_t p = 0; p < parts[k].size(); ++p) {
      dGeomGetAABB(parts[k][p], box.part[p].data());
      for (int a = 0; a < 3; ++a) {
        box.all[2 * a] = p == 0 ? box.part[p][2 * a] : std::min(box.all[2 * a], box.part[p][2 * a]);
        box.all[2 * a + 1] = p == 0 ? box.part[p][2 * a + 1] : std::max(box.all[2 * a + 1], box.part[p][2 * a + 1]);
      }
    }
  }
  auto overlap = [](const std::array<dReal, 6>& a, const std::array<dReal, 6>& b) {
    return a[0] <= b[1] && b[0] <= a[1] && a[2] <= b[3] && b[2] <= a[3] && a[4] <= b[5] && b[4] <= a[5];
  };
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      if (!overlap(boxes[i].all, boxes[j].all)) continue;
      for (size_t p = 0; p < parts[i].size(); ++p)
        for (size_t q = 0; q < parts[j].size(); ++q)
          if (overlap(boxes[i].part[p], boxes[j].part[q])) car_contact(static_cast<CarId>(i), parts[i][p],
                                                                      static_cast<CarId>(j), parts[j][q]);
    }
}

void PhysicsWorld::Impl::car_contact(CarId ca, dGeomID a, CarId cb, dGeomID b) {
  const dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
  dContactGeom g[kMaxCarCarContacts];
  const int n = dCollide(a, b, kMaxCarCarContacts, g, sizeof(dContactGeom));
  for (int i = 0; i < n; ++i) {
    dContact ct;
    std::memset(&ct, 0, sizeof ct);
    ct.geom = g[i];
    ct.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM | dContactBounce;
    ct.surface.mu = kCarCarMu;
    ct.surface.bounce = kCarCarBounce;
    ct.surface.bounce_vel = 0.5;  // [m/s] below this closing speed no rebound (resting contact stays put)
    ct.surface.soft_erp = kCarCarErp;
    ct.surface.soft_cfm = kCarCarCfm;
    dJointAttach(dJointCreateContact(world, contacts, &ct), ba, bb);
  }
  cars[static_cast<size_t>(ca)]->impl_->car_contacts += n;
  cars[static_cast<size_t>(cb)]->impl_->car_contacts += n;
}

void PhysicsWorld::collide(double dt) {
  Impl& m = *impl_;
  physics::ScopedTimer timer(m.timing.collide);
  dJointGroupEmpty(m.contacts);
  for (const auto& car : m.cars) {
    car->impl_->car_contacts = 0;
    m.collide_with_ground(*car->impl_, dt);
  }
  if (m.cars.size() > 1) m.collide_cars();
}

void PhysicsWorld::step(double dt) {
  Impl& m = *impl_;
  for (const auto& car : m.cars) car->impl_->carry_spin_torque();
  {
    physics::ScopedTimer timer(m.timing.solve);
    if (m.solver.solver == Solver::kWorldStep) dWorldStep(m.world, dt);
    else dWorldQuickStep(m.world, dt);
  }
  for (const auto& car : m.cars) {
    PhysicsCar::Impl& c = *car->impl_;
    c.lock_wheel_spin();
    for (int i = 0; i < kNumWheels; ++i)
      c.patch[i].normal_force = c.n_fb[i] > 0 ? std::max(v3(c.contact_fb[i].f1).dot(c.patch[i].normal), 0.0) : 0.0;
  }
}

const ContactPatch& PhysicsCar::patch(int i) const { return impl_->patch[i]; }

WheelKinematics PhysicsCar::wheel(int i) const {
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

BodyKinematics PhysicsCar::chassis() const { return physics::body_kinematics(impl_->chassis); }

double PhysicsCar::steer_axis_torque(int i) const {
  const Impl& m = *impl_;
  dVector3 a1;
  dJointGetHinge2Axis1(m.joint[i], a1);
  return v3(m.joint_fb[i].t2).dot(v3(a1));
}

double PhysicsCar::joint_error(int i) const { return physics::hinge2_error(impl_->joint[i]); }
double PhysicsCar::mechanical_energy() const { return physics::car_energy(impl_->ode()); }
std::vector<double> PhysicsCar::state_vector() const { return physics::car_state(impl_->ode()); }
int PhysicsCar::car_contacts() const { return impl_->car_contacts; }
int PhysicsCar::chassis_ground_contacts() const { return impl_->chassis_contacts; }
bool PhysicsCar::chassis_barrier_contact() const { return impl_->chassis_barrier; }

namespace {

BodyState save_body(dBodyID b) {
  BodyState s;
  std::memcpy(s.position.data(), dBodyGetPosition(b), sizeof s.position);
  std::memcpy(s.quaternion.data(), dBodyGetQuaternion(b), sizeof s.quaternion);
  std::memcpy(s.velocity.data(), dBodyGetLinearVel(b), sizeof s.velocity);
  std::memcpy(s.angular_velocity.data(), dBodyGetAngularVel(b), sizeof s.angular_velocity);
  return s;
}

void restore_body(dBodyID b, const BodyState& s) {
  dBodySetPosition(b, s.position[0], s.position[1], s.position[2]);
  const dQuaternion q = {s.quaternion[0], s.quaternion[1], s.quaternion[2], s.quaternion[3]};
  dBodySetQuaternion(b, q);  // marks the geoms moved; but it normalises q again, which can move its last bits
  // Bit for bit: the quaternion as saved and the matrix derived from it as ODE's step derives it (dxStepBody:
  // dNormalize4, then dQtoR). Both pointers address the body's own storage, which ODE hands out read-only.
  std::memcpy(const_cast<dReal*>(dBodyGetQuaternion(b)), q, sizeof q);
  dQtoR(q, const_cast<dReal*>(dBodyGetRotation(b)));
  dBodySetLinearVel(b, s.velocity[0], s.velocity[1], s.velocity[2]);
  dBodySetAngularVel(b, s.angular_velocity[0], s.angular_velocity[1], s.angular_velocity[2]);
  dBodySetForce(b, 0, 0, 0);  // a step leaves the accumulators at zero
  dBodySetTorque(b, 0, 0, 0);
  dBodyEnable(b);
}

}  // namespace

PhysicsCarState PhysicsCar::save_state() const {
  const Impl& m = *impl_;
  PhysicsCarState s;
  s.bodies[0] = save_body(m.chassis);
  for (int i = 0; i < kNumWheels; ++i) {
    s.bodies[1 + i] = save_body(m.wheel[i]);
    s.patch_normal_force[i] = m.patch[i].normal_force;
  }
  return s;
}

void PhysicsCar::restore_state(const PhysicsCarState& s) {
  Impl& m = *impl_;
  restore_body(m.chassis, s.bodies[0]);
  for (int i = 0; i < kNumWheels; ++i) {
    restore_body(m.wheel[i], s.bodies[1 + i]);
    // The next collide keeps the normal force of a wheel that touches again (the tire's load before the solver
    // runs); the rest of the patch is made anew there.
    m.patch[i] = ContactPatch{};
    m.patch[i].normal_force = s.patch_normal_force[i];
  }
}

unsigned long PhysicsWorld::random_seed() { return dRandGetSeed(); }
void PhysicsWorld::set_random_seed(unsigned long seed) { dRandSetSeed(seed); }

const PhysicsTiming& PhysicsWorld::timing() const { return impl_->timing; }
void PhysicsWorld::reset_timing() { impl_->timing = PhysicsTiming{}; }

}  // namespace apex
