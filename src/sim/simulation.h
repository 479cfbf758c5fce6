// Simulation: one car on a ground, the view every one-car study, test and benchmark uses: a World (sim/world.h)
// holding one car, with that car's queries at hand. Races and anything with more cars use World directly.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "core/frame.h"
#include "core/math.h"
#include "physics/world.h"
#include "sim/snapshot.h"
#include "sim/world.h"
#include "vehicle/driver_inputs.h"
#include "track/ground.h"
#include "track/ground_query.h"
#include "vehicle/car_params.h"
#include "vehicle/driveline.h"
#include "vehicle/driver_aids.h"
#include "vehicle/tire.h"

namespace apex {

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
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// SimCar::set_initial_speed.
  void set_initial_speed(double v, int gear = kGearNeutral) { car_->set_initial_speed(v, gear); }
  /// SimCar::reset.
  void reset_car(const SpawnPose& pose) { car_->reset(pose); }
  const SpawnPose& last_valid_pose() const { return car_->last_valid_pose(); }
  const GroundIndex& ground_index() const { return world_.ground_index(); }
  const GroundMesh& ground() const { return world_.ground(); }
  const std::shared_ptr<const GroundMesh>& shared_ground() const { return world_.shared_ground(); }
  /// Advances one fixed step. Returns the status flags of this step (also in snapshot().status).
  uint32_t step(const DriverInputs& in) { return world_.step(std::span<const DriverInputs>(&in, 1)); }

  const SimSnapshot& snapshot() const { return car_->snapshot(); }
  const CarParams& car() const { return car_->params(); }
  const SimSettings& settings() const { return world_.settings(); }
  double dt() const { return world_.dt(); }
  const DrivelineState& driveline() const { return car_->driveline(); }
  const AbsState& abs_state() const { return car_->abs_state(); }
  const TractionControlState& traction_control_state() const { return car_->traction_control_state(); }
  /// SimCar::state_hash.
  uint64_t state_hash() const { return car_->state_hash(); }
  World& world() { return world_; }
  const World& world() const { return world_; }
  PhysicsWorld& physics() { return world_.physics(); }
  const PhysicsWorld& physics() const { return world_.physics(); }
  /// The car's bodies (joint errors, energy, contact patches).
  const PhysicsCar& body() const { return car_->body(); }
  double static_sag(int wheel) const { return car_->static_sag(wheel); }
  const ChassisBuild& chassis_build() const { return car_->chassis_build(); }
  const std::array<WheelBuild, kNumWheels>& wheel_builds() const { return car_->wheel_builds(); }

 private:
  World world_;
  SimCar* car_;
};

}  // namespace apex
