// Simulation::step(inputs): one fixed step of the car on a ground, in the order written once in simulation.cpp.
// The app, the headless runner, tests and benchmarks all drive the car through this class and read SimSnapshot.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "core/frame.h"
#include "core/math.h"
#include "physics/world.h"
#include "vehicle/driver_inputs.h"
#include "track/ground.h"
#include "track/ground_query.h"
#include "vehicle/car_params.h"
#include "vehicle/driveline.h"
#include "vehicle/driver_aids.h"
#include "vehicle/tire.h"

namespace apex {

struct SimSettings {
  double rate_hz = 250.0;   ///< [Hz] fixed step rate (dt = 1 / rate_hz)
  int substeps = 1;         ///< ODE steps per step
  SolverSettings solver;
  /// The ground's collision pieces away from the spawn are built on a worker thread while the car drives
  /// (PhysicsWorld); false builds them all before the first step. Either way the run is the same, bit for bit.
  bool ground_in_background = true;
};

struct WheelSnapshot {
  Vec3 center{0, 0, 0};       ///< [m] world
  double steer = 0.0;         ///< [rad] road-wheel angle, positive left
  double spin = 0.0;          ///< [rad/s] relative to the chassis, positive rolling forward
  double travel = 0.0;        ///< [m] compression from static ride height
  double fz = 0.0;            ///< [N] load
  TireForces force;           ///< tire frame
  double slip_ratio = 0.0;    ///< [-]
  double slip_angle = 0.0;    ///< [rad]
  double camber = 0.0;        ///< [rad] outward
  double tire_blend = 1.0;    ///< [-] 0 = standstill (bristle) model, 1 = slip model
  double drive_torque = 0.0;  ///< [N m]
  double brake_torque = 0.0;  ///< [N m] capacity applied this step (after the ABS modulator)
  bool abs_active = false;    ///< the ABS channel of this wheel is regulating (vehicle/driver_aids.h)
  double arb_force = 0.0;     ///< [N] anti-roll-bar force on this wheel, positive pushes the wheel down
  Vec3 gyro_torque{0, 0, 0};  ///< [N m] world: the spinning wheel's gyroscopic moment on the car (L x Omega)
  int surface = 0;            ///< index into the ground's surfaces of the patch's triangle (last contact)
  bool contact = false;
  bool on_road = false;       ///< in contact with a road-kind surface (road or curb): track limits
};

/// Runtime conditions found during a step (never exceptions).
enum StepStatus : uint32_t {
  kStepOk = 0,
  kStepNonFinite = 1u << 0,      ///< NaN or infinite state
  kStepRunaway = 1u << 1,        ///< speed or rotation beyond physical bounds
  kStepFellOff = 1u << 2,        ///< below the lowest point of the ground
};

struct SimSnapshot {
  double time = 0.0;                ///< [s]
  BodyKinematics chassis;           ///< world
  Vec3 velocity_body{0, 0, 0};      ///< [m/s] vehicle frame
  Vec3 accel_body{0, 0, 0};         ///< [m/s^2] vehicle frame, kinematic (gravity not included)
  Vec3 angular_velocity_body{0, 0, 0};  ///< [rad/s] vehicle frame (z = yaw rate)
  double roll = 0.0, pitch = 0.0, yaw = 0.0;  ///< [rad] ZYX Euler angles of the chassis
  double speed = 0.0;               ///< [m/s] magnitude of the CG velocity
  std::array<WheelSnapshot, kNumWheels> wheels;
  std::array<double, 2> steer_axis_torque{};  ///< [N m] front left, front right: what the rack motor applied
  /// [N m] the front tires' torque about the steering axes (aligning moments + lateral forces through the caster
  /// trail) divided by the steering ratio: what the driver feels at the rim, positive turning it left (the force
  /// feedback source, sim/force_feedback.h)
  double steering_wheel_torque = 0.0;
  double engine_speed = 0.0;        ///< [rad/s]
  double engine_torque = 0.0;       ///< [N m]
  double engine_throttle = 0.0;     ///< [-] effective, after idle controller and limiter
  int gear = 0;
  double clutch_engagement = 0.0;   ///< [-]
  double clutch_torque = 0.0;       ///< [N m]
  bool clutch_locked = false;       ///< engine and gearbox turned together in the last step (no clutch slip)
  bool tc_active = false;           ///< traction control is holding the throttle back
  double tc_throttle_factor = 1.0;  ///< [-] what traction control multiplies the driver's throttle by
  DriverInputs inputs;
  uint32_t status = kStepOk;
};

/// Fills the chassis part of a snapshot (kinematics in the vehicle frame, Euler angles, speed) from the chassis
/// body; accel_body is the velocity change since prev_velocity [m/s] over dt [s], and prev_velocity is updated.
void fill_chassis_snapshot(SimSnapshot& snap, const BodyKinematics& chassis, Vec3& prev_velocity, double dt);

class Simulation {
 public:
  /// Builds the car at rest at the ground's spawn (GroundMesh::spawn_position and spawn_heading), on the ground
  /// there and aligned with its normal.
  /// With a copy of `ground`.
  Simulation(const CarParams& car, const GroundMesh& ground, const SimSettings& settings);
  /// Sharing `ground` (no copy: a big track's arrays exist once, and the physics engine collides with them), with
  /// its height index when one was built already (LoadedTrack::index; rebound here to the shared mesh).
  Simulation(const CarParams& car, std::shared_ptr<const GroundMesh> ground, const SimSettings& settings,
             std::unique_ptr<GroundIndex> index = nullptr);
  ~Simulation();
  Simulation(const Simulation&) = delete;  // the ground index points into *ground_
  Simulation& operator=(const Simulation&) = delete;

  /// Starts the car rolling at v [m/s] along its heading with wheels spinning to match. With a gear other than
  /// neutral, that gear is engaged with the clutch closed and the engine turning at the matching speed (at least
  /// idle), as in a car already driving.
  void set_initial_speed(double v, int gear = kGearNeutral);
  /// Puts the car, at rest, in neutral with the engine idling, on the ground at `pose` (as when it was built).
  void reset_car(const SpawnPose& pose);
  /// The last pose (mean contact point, yaw) at which all four tires touched the ground and the state was sound:
  /// where an interactive reset puts a car that left the mesh.
  const SpawnPose& last_valid_pose() const { return last_valid_; }
  const GroundIndex& ground_index() const { return *index_; }
  const GroundMesh& ground() const { return *ground_; }
  const std::shared_ptr<const GroundMesh>& shared_ground() const { return ground_; }
  /// Advances one fixed step. Returns the status flags of this step (also in snapshot().status).
  uint32_t step(const DriverInputs& in);

  const SimSnapshot& snapshot() const { return snap_; }
  const CarParams& car() const { return car_; }
  const SimSettings& settings() const { return settings_; }
  double dt() const { return 1.0 / settings_.rate_hz; }
  const DrivelineState& driveline() const { return drive_; }
  const AbsState& abs_state() const { return abs_; }
  const TractionControlState& traction_control_state() const { return tc_; }
  /// 64-bit hash of every body's state, the driveline state and the ABS and traction-control states, bit-exact.
  uint64_t state_hash() const;
  PhysicsWorld& physics() { return *world_; }
  const PhysicsWorld& physics() const { return *world_; }
  /// Static suspension compression [m] of a wheel under the car's own weight (m_sprung_corner g / k): the spring
  /// preload at static ride height, where WheelSnapshot::travel is zero.
  double static_sag(int wheel) const { return sag_[wheel]; }
  /// The bodies as built (for baselines that rebuild the same car, e.g. the bare-ODE benchmark).
  const ChassisBuild& chassis_build() const { return chassis_build_; }
  const std::array<WheelBuild, kNumWheels>& wheel_builds() const { return wheel_build_; }

 private:
  void spawn_builds(const SpawnPose& pose, ChassisBuild& cb, std::array<WheelBuild, kNumWheels>& wb) const;
  void substep(const DriverInputs& in, double h);
  void update_snapshot(const DriverInputs& in, double dt);

  CarParams car_;
  std::shared_ptr<const GroundMesh> ground_;
  SimSettings settings_;
  std::unique_ptr<PhysicsWorld> world_;
  std::array<std::unique_ptr<TireModel>, kNumWheels> tire_model_;
  std::array<TireState, kNumWheels> tire_state_{};
  std::array<double, kNumWheels> sag_{}, sprung_corner_mass_{};
  DrivelineState drive_;
  AbsState abs_;
  TractionControlState tc_;
  SimSnapshot snap_;
  Vec3 prev_velocity_{0, 0, 0};
  ChassisBuild chassis_build_;
  std::array<WheelBuild, kNumWheels> wheel_build_{};
  double ground_min_z_ = 0.0;
  std::unique_ptr<GroundIndex> index_;
  SpawnPose last_valid_;
};

}  // namespace apex
