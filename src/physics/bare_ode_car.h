// The baseline for benchmarks: the same five bodies, masses and Hinge-2 joints on the same ground, but plain ODE
// friction contacts on the tires (mu = 1, Approx1) and no Pacejka, driveline or low-speed model. It is driven the
// way a plain ODE car is (ODE's demo_buggy): spin motors on the wheels and a steering motor on the front joints.
#pragma once
#include <memory>
#include <vector>

#include "physics/world.h"

namespace apex {

inline constexpr double kBareDriveTorque = 600.0;  ///< [N m] spin-motor limit per driven wheel when driving

/// Actuator commands of the bare car for one step.
struct BareOdeControls {
  double steer = 0.0;                            ///< [rad] both front wheels (parallel steer), positive left
  double steer_torque = 1e5;                     ///< [N m] most the steering motor applies about each strut axis
  std::array<double, kNumWheels> spin_rate{};    ///< [rad/s] spin-motor target, positive rolling forward
  std::array<double, kNumWheels> spin_torque{};  ///< [N m] spin-motor limit (0 = wheel spins freely)
};

class BareOdeCar {
 public:
  /// spring_rate [N/m] and damper_rate [N s/m] of every corner's suspension (ERP/CFM recomputed per step).
  BareOdeCar(const GroundMesh& ground, const ChassisBuild& chassis, const std::array<WheelBuild, kNumWheels>& wheels,
             double spring_rate, double damper_rate, const SolverSettings& solver);
  ~BareOdeCar();
  /// One step: collide, ODE friction contacts, step with the configured solver.
  void step(double dt, const BareOdeControls& c);
  /// Drives the rear wheels with a spin motor at `rear_spin` [rad/s] (kBareDriveTorque), steering held straight.
  void step(double dt, double rear_spin);
  /// Chassis and wheels moving at v [m/s] along the heading, wheels rolling.
  void set_rolling_speed(double v);

  Vec3 chassis_position() const;
  BodyKinematics chassis() const;
  /// Hinge-2 joint error [rad] of a wheel (as PhysicsWorld::joint_error).
  double joint_error(int wheel) const;
  /// Deepest penetration [m] of a wheel's contacts in the last step (0 when in the air).
  double penetration(int wheel) const;
  /// Kinetic plus gravitational potential energy of the five bodies [J] (as PhysicsWorld::mechanical_energy).
  double mechanical_energy() const;
  /// Same layout as PhysicsWorld::state_vector.
  std::vector<double> state_vector() const;
  const PhysicsTiming& timing() const;
  void reset_timing();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace apex
