// SimCar: one car of a World: its params, tire models, driveline, driver aids, snapshot and physics bodies. The
// World steps every car in the order written once in world.cpp; a SimCar is reached by its id (World::car), and
// a reset, a start at speed or a query goes through it.
#pragma once
#include <array>
#include <cstdint>
#include <memory>

#include "physics/world.h"
#include "sim/car_state.h"
#include "sim/snapshot.h"
#include "track/ground.h"
#include "track/ground_query.h"
#include "vehicle/car_params.h"
#include "vehicle/driveline.h"
#include "vehicle/driver_aids.h"
#include "vehicle/tire.h"

namespace apex {

class SimCar {
 public:
  /// Builds the car at rest on the ground at `pose` in `physics` (the World does this: World::add_car).
  SimCar(const CarParams& car, const SpawnPose& pose, const GroundMesh& ground, const GroundIndex& index,
         PhysicsWorld& physics, double dt);
  ~SimCar();
  SimCar(const SimCar&) = delete;
  SimCar& operator=(const SimCar&) = delete;

  CarId id() const { return body_->id(); }
  /// Starts the car rolling at v [m/s] along its heading with wheels spinning to match. With a gear other than
  /// neutral, that gear is engaged with the clutch closed and the engine turning at the matching speed (at least
  /// idle), as in a car already driving.
  void set_initial_speed(double v, int gear = kGearNeutral);
  /// Puts the car, at rest, in neutral with the engine idling, on the ground at `pose` (as when it was built).
  void reset(const SpawnPose& pose);
  /// The last pose (mean contact point, yaw) at which all four tires touched the ground and the state was sound:
  /// where an interactive reset puts a car that left the mesh.
  const SpawnPose& last_valid_pose() const { return last_valid_; }
  /// The pose it was built at (World::add_car): a replay builds it there again, since its joints keep the
  /// relative positions they were made with.
  const SpawnPose& spawn_pose() const { return spawn_; }

  const SimSnapshot& snapshot() const { return snap_; }
  const CarParams& params() const { return car_; }
  const DrivelineState& driveline() const { return drive_; }
  const AbsState& abs_state() const { return abs_; }
  const TractionControlState& traction_control_state() const { return tc_; }
  /// 64-bit hash of the full state (save_state: every field sim/car_state.h lists), bit-exact.
  uint64_t state_hash() const;
  /// The full state between steps (sim/car_state.h), bit-exact; restore_state puts the car back into it, so the
  /// next steps are bit-identical to those that followed the save. The snapshot is rebuilt from the restored
  /// state; its per-step outputs (tire forces, torques) read zero until the next step.
  SimCarState save_state() const;
  void restore_state(const SimCarState& s);
  /// How many times the car was put somewhere by a call rather than by a step (reset, set_initial_speed,
  /// restore_state): a replay recorder saves the car's state after a step in which this changed.
  uint64_t placements() const { return placements_; }
  PhysicsCar& body() { return *body_; }
  const PhysicsCar& body() const { return *body_; }
  /// Static suspension compression [m] of a wheel under the car's own weight (m_sprung_corner g / k): the spring
  /// preload at static ride height, where WheelSnapshot::travel is zero.
  double static_sag(int wheel) const { return sag_[wheel]; }
  /// The bodies as built (for baselines that rebuild the same car, e.g. the bare-ODE benchmark).
  const ChassisBuild& chassis_build() const { return chassis_build_; }
  const std::array<WheelBuild, kNumWheels>& wheel_builds() const { return wheel_build_; }
  /// The build configuration at `pose`: on the ground there, aligned with its normal, at static ride height.
  void spawn_builds(const SpawnPose& pose, ChassisBuild& cb, std::array<WheelBuild, kNumWheels>& wb) const;

 private:
  friend class World;
  /// After the world's collide: everything the car adds before the rigid-body step, from its inputs (steering,
  /// brakes, driver aids, driveline, tire forces, suspension, anti-roll bars, aero, actuators).
  void apply_forces(const DriverInputs& in, double h);
  /// After the step's last substep: snapshot at world time `time`, status, last valid pose.
  uint32_t finish_step(const DriverInputs& in, double dt, double time, double ground_min_z);
  void update_snapshot(const DriverInputs& in, double dt);

  CarParams car_;
  const GroundMesh* ground_;
  const GroundIndex* index_;
  PhysicsCar* body_ = nullptr;
  double dt_;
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
  SpawnPose last_valid_, spawn_;
  uint64_t placements_ = 0;
};

}  // namespace apex
