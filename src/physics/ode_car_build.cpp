#include "physics/ode_car_build.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/units.h"

namespace apex::physics {

dGeomID make_trimesh(dSpaceID space, dTriMeshDataID& data, std::vector<double>& verts, std::vector<dTriIndex>& tris,
                     const GroundMesh& ground) {
  verts = ground.vertices;
  tris.assign(ground.indices.begin(), ground.indices.end());
  data = dGeomTriMeshDataCreate();
  dGeomTriMeshDataBuildDouble(data, verts.data(), 3 * sizeof(double), static_cast<int>(verts.size() / 3),
                              tris.data(), static_cast<int>(tris.size()), 3 * sizeof(dTriIndex));
  return dCreateTriMesh(space, data, nullptr, nullptr, nullptr);
}

namespace {

// ODE cylinders and our wheel frames lie along their local z: rotate -90 deg about x so local z is the car's left.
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

void place_ode_car(const OdeCar& car, const ChassisBuild& c, const std::array<WheelBuild, kNumWheels>& wheels) {
  set_pose(car.chassis, c.position, c.orientation);
  const Quat wq = wheel_orientation(c.orientation);
  for (int i = 0; i < kNumWheels; ++i) set_pose(car.wheel[i], wheels[i].position, wq);
}

OdeCar build_ode_car(dWorldID world, dSpaceID space, const ChassisBuild& c,
                     const std::array<WheelBuild, kNumWheels>& wheels) {
  OdeCar car;
  car.chassis = dBodyCreate(world);
  dMass mass;
  dMassSetParameters(&mass, c.mass, 0, 0, 0, c.inertia.x(), c.inertia.y(), c.inertia.z(), 0, 0, 0);
  dBodySetMass(car.chassis, &mass);
  set_pose(car.chassis, c.position, c.orientation);  // poses before the joints: they record relative positions
  dGeomID box = dCreateBox(space, c.box_size.x(), c.box_size.y(), c.box_size.z());
  dGeomSetBody(box, car.chassis);
  dGeomSetOffsetPosition(box, c.box_offset.x(), c.box_offset.y(), c.box_offset.z());

  const Vec3 up = c.orientation * Vec3::UnitZ(), left = c.orientation * Vec3::UnitY();
  for (int i = 0; i < kNumWheels; ++i) {
    const WheelBuild& w = wheels[i];
    dBodyID b = dBodyCreate(world);
    const double Id = w.mass * (3.0 * w.radius * w.radius + w.width * w.width) / 12.0;
    dMassSetParameters(&mass, w.mass, 0, 0, 0, Id, Id, w.spin_inertia, 0, 0, 0);
    dBodySetMass(b, &mass);
    set_pose(b, w.position, wheel_orientation(c.orientation));
    // Contact shape: a sphere of the tire radius. It gives one contact per triangle with the triangle's normal,
    // continuous across the edges of a flat or smoothly curved mesh. ODE's cylinder-trimesh collider gives 1-3
    // points that jump where the tire crosses a triangle edge; on the 25 m flat grid those jumps (left and right
    // wheels cross edges at different times) made a car at 60 % throttle drift 0.67 m in 300 m against 0.07 m with
    // the sphere. The tire's width lives in the tire model; the sphere reaches 0.1-0.2 m further sideways than the
    // tread, which matters only against walls.
    dGeomSetBody(dCreateSphere(space, w.radius), b);
    car.wheel[i] = b;

    dJointID j = dJointCreateHinge2(world, nullptr);
    dJointAttach(j, car.chassis, b);
    dJointSetHinge2Anchor(j, w.position.x(), w.position.y(), w.position.z());
    const dReal a1[3] = {up.x(), up.y(), up.z()}, a2[3] = {left.x(), left.y(), left.z()};
    dJointSetHinge2Axes(j, a1, a2);
    const double lim = w.steerable ? w.max_steer : 0.0;
    dJointSetHinge2Param(j, dParamLoStop, -lim);
    dJointSetHinge2Param(j, dParamHiStop, lim);
    dJointSetHinge2Param(j, dParamStopERP, 0.8);
    dJointSetHinge2Param(j, dParamStopCFM, 1e-8);
    car.joint[i] = j;
  }
  return car;
}

void add_friction_contact(dWorldID world, dJointGroupID group, const dContactGeom& g, dBodyID body, double mu,
                          double erp, double cfm) {
  dContact ct;
  std::memset(&ct, 0, sizeof ct);
  ct.geom = g;
  ct.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
  ct.surface.mu = mu;
  ct.surface.soft_erp = erp;
  ct.surface.soft_cfm = cfm;
  dJointAttach(dJointCreateContact(world, group, &ct), body, nullptr);
}

void set_rolling_speed(const OdeCar& car, double v, const std::array<double, kNumWheels>& radius) {
  const dReal* R = dBodyGetRotation(car.chassis);
  const Vec3 fwd(R[0], R[4], R[8]), left(R[1], R[5], R[9]);
  const Vec3 vel = v * fwd;
  dBodySetLinearVel(car.chassis, vel.x(), vel.y(), vel.z());
  for (int i = 0; i < kNumWheels; ++i) {
    dBodySetLinearVel(car.wheel[i], vel.x(), vel.y(), vel.z());
    const Vec3 w = (v / radius[i]) * left;
    dBodySetAngularVel(car.wheel[i], w.x(), w.y(), w.z());
  }
}

Vec3 v3(const dReal* p) { return {p[0], p[1], p[2]}; }

BodyKinematics body_kinematics(dBodyID b) {
  BodyKinematics k;
  k.position = v3(dBodyGetPosition(b));
  const dReal* q = dBodyGetQuaternion(b);
  k.orientation = Quat(q[0], q[1], q[2], q[3]);
  k.velocity = v3(dBodyGetLinearVel(b));
  k.angular_velocity = v3(dBodyGetAngularVel(b));
  return k;
}

double body_energy(dBodyID b, double gravity) {
  dMass m;
  dBodyGetMass(b, &m);
  const BodyKinematics k = body_kinematics(b);
  Mat3 I;  // body-frame inertia, ODE's row-major 3x4 layout
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) I(r, c) = m.I[4 * r + c];
  const Vec3 w_body = k.orientation.conjugate() * k.angular_velocity;
  return 0.5 * m.mass * k.velocity.squaredNorm() + 0.5 * w_body.dot(I * w_body) + m.mass * gravity * k.position.z();
}

double car_energy(const OdeCar& car) {
  double e = body_energy(car.chassis, units::kStandardGravity);
  for (dBodyID w : car.wheel) e += body_energy(w, units::kStandardGravity);
  return e;
}

std::vector<double> car_state(const OdeCar& car) {
  std::vector<double> s;
  s.reserve(13 * (1 + kNumWheels));  // position, velocity, angular velocity, quaternion for each body: one allocation
  auto add = [&](dBodyID b) {
    for (const dReal* p : {dBodyGetPosition(b), dBodyGetLinearVel(b), dBodyGetAngularVel(b)}) s.insert(s.end(), p, p + 3);
    const dReal* q = dBodyGetQuaternion(b);
    s.insert(s.end(), q, q + 4);
  };
  add(car.chassis);
  for (dBodyID w : car.wheel) add(w);
  return s;
}

double hinge2_error(dJointID j) {
  dVector3 a1, a2;
  dJointGetHinge2Axis1(j, a1);
  dJointGetHinge2Axis2(j, a2);
  return std::asin(std::min(1.0, std::fabs(v3(a1).dot(v3(a2)))));
}

void drive_steer_angle(dJointID j, double angle, double max_torque, double dt) {
  // Hinge-2 angle 1 is the chassis relative to the wheel: a wheel turned left by a reads -a.
  const double current = -dJointGetHinge2Angle1(j);
  const double rate = 0.5 * (angle - current) / dt;
  dJointSetHinge2Param(j, dParamVel, -rate);
  dJointSetHinge2Param(j, dParamFMax, max_torque);
}

void drive_spin_rate(dJointID j, double rate, double max_torque) {
  dJointSetHinge2Param(j, dParamVel2, -rate);  // same sign convention as angle 1
  dJointSetHinge2Param(j, dParamFMax2, max_torque);
}

}  // namespace apex::physics
