// The baseline for benchmarks: the same five bodies, masses and Hinge-2 joints on the same ground, but plain ODE
// friction contacts on the tires (mu = 1, Approx1) and no Pacejka, driveline or low-speed model.
#pragma once
#include <memory>

#include "physics/world.h"

namespace apex {

class BareOdeCar {
 public:
  BareOdeCar(const GroundMesh& ground, const ChassisBuild& chassis, const std::array<WheelBuild, kNumWheels>& wheels,
             double spring_rate, double damper_rate, const SolverSettings& solver);
  ~BareOdeCar();
  /// One step: collide, ODE friction contacts, step. Drives the rear wheels with a spin motor at `rear_spin`.
  void step(double dt, double rear_spin);
  Vec3 chassis_position() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace apex
