// Internal to physics/: the ODE bodies and joints of a car (chassis box + four sphere wheels on Hinge-2 joints) and
// the per-body queries, shared by PhysicsWorld and BareOdeCar so the baseline has exactly the same multibody.
#pragma once
#include <ode/ode.h>

#include <array>
#include <chrono>
#include <vector>

#include "physics/world.h"

namespace apex::physics {

struct OdeCar {
  dBodyID chassis = nullptr;
  std::array<dBodyID, kNumWheels> wheel{};
  std::array<dJointID, kNumWheels> joint{};
};

/// A trimesh ground geom over `verts` / `tris` (ODE keeps pointers to them: they must outlive the geom).
dGeomID make_trimesh(dSpaceID space, dTriMeshDataID& data, std::vector<double>& verts, std::vector<dTriIndex>& tris,
                     const GroundMesh& ground);
/// Chassis, wheels, contact geoms (box, spheres of the tire radius) and Hinge-2 joints in the chassis' pose;
/// axis 1 along the chassis' up, axis 2 along its left, steering stops at +-max_steer (0 for rear wheels).
OdeCar build_ode_car(dWorldID world, dSpaceID space, const ChassisBuild& c,
                     const std::array<WheelBuild, kNumWheels>& wheels);
/// Moves a built car rigidly to another build configuration of the same car, at rest (for resets): the joints
/// keep their anchors and axes relative to the bodies, so they stay satisfied.
void place_ode_car(const OdeCar& car, const ChassisBuild& c, const std::array<WheelBuild, kNumWheels>& wheels);
/// An ODE Coulomb friction contact (Approx1, soft ERP/CFM) between `body` and the static world.
void add_friction_contact(dWorldID world, dJointGroupID group, const dContactGeom& g, dBodyID body, double mu,
                          double erp, double cfm);
/// Chassis and wheels moving at v [m/s] along the chassis' heading, wheels spinning to roll at that speed.
void set_rolling_speed(const OdeCar& car, double v, const std::array<double, kNumWheels>& radius);

Vec3 v3(const dReal* p);
BodyKinematics body_kinematics(dBodyID b);
/// Kinetic (translation + rotation) plus gravitational potential energy [J] of one body, z = 0 as datum.
double body_energy(dBodyID b, double gravity);
/// Sum of body_energy over the car's five bodies [J].
double car_energy(const OdeCar& car);
/// Per body (chassis, then wheels): position, linear velocity, angular velocity, quaternion (13 values each).
std::vector<double> car_state(const OdeCar& car);
/// Angle [rad] between the Hinge-2 spin axis and the plane normal to the strut axis.
double hinge2_error(dJointID j);
/// Steering actuator: a velocity motor on axis 1 that closes the angle error over the step at most max_torque.
void drive_steer_angle(dJointID j, double angle, double max_torque, double dt);
/// Spin actuator: a velocity motor on axis 2 towards `rate` [rad/s] (positive rolls forward), at most max_torque.
void drive_spin_rate(dJointID j, double rate, double max_torque);

/// Adds the wall time of a scope to an accumulator [s] (the collide/solve split of `apex bench step`).
class ScopedTimer {
 public:
  explicit ScopedTimer(double& acc) : acc_(acc), t0_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() { acc_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double& acc_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace apex::physics
