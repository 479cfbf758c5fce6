// The car under study by the benchmark battery (sim/stability.h): the apex car (Simulation) or the bare-ODE
// baseline (BareOdeCar: same bodies and joints, ODE friction contacts), behind one interface so that every
// scenario drives both with the same DriverInputs and measures both the same way.
#pragma once
#include <memory>
#include <string>

#include "sim/simulation.h"

namespace apex {

enum class StudyCarKind { kApex, kBareOde };
const char* study_car_name(StudyCarKind k);  ///< "apex", "bare-ode"

class StudyCar {
 public:
  virtual ~StudyCar() = default;
  /// One fixed step with these inputs; the watchdog's StepStatus flags.
  virtual uint32_t step(const DriverInputs& in) = 0;
  /// Chassis kinematics, time and status are filled for both cars; wheel data only for the apex car.
  virtual const SimSnapshot& snapshot() const = 0;
  /// Starts rolling at v [m/s]; the apex car engages `gear` (see Simulation::set_initial_speed).
  virtual void set_initial_speed(double v, int gear) = 0;
  /// Kinetic + gravitational potential energy of the five bodies [J].
  virtual double energy() const = 0;
  /// Largest Hinge-2 joint error [rad] over the four wheels, now.
  virtual double joint_error() const = 0;
  /// Deepest wheel penetration into the ground [m] over the four wheels in the last step.
  virtual double penetration() const = 0;
  virtual double dt() const = 0;
};

/// The bare car's actuators from DriverInputs, the way a plain ODE car is driven (ODE's demo_buggy): the
/// throttle sets the rear spin motors' target speed (throttle x kBareTopSpeed, at most kBareDriveTorque), brake
/// and handbrake hold the wheels' spin at zero with the car's brake torques, steer_angle is a parallel steer.
inline constexpr double kBareTopSpeed = 80.0;       ///< [m/s] rear-wheel rim speed at full throttle

/// Both cars start at the ground's spawn (GroundMesh::spawn_position, spawn_heading).
std::unique_ptr<StudyCar> make_study_car(StudyCarKind kind, const CarParams& car, const GroundMesh& ground,
                                         const SimSettings& settings);

}  // namespace apex
