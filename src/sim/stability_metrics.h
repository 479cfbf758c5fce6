// Metrics of the stability battery, computed from a recorded trajectory: pure functions of the samples so they can
// be checked on synthetic trajectories (tests/test_stability_metrics.cpp).
#pragma once
#include <cstdint>
#include <vector>

#include "core/math.h"

namespace apex {

/// One step of a recorded trajectory.
struct TrajectorySample {
  double time = 0.0;            ///< [s]
  Vec3 position{0, 0, 0};       ///< [m] chassis CG, world
  Vec3 velocity{0, 0, 0};       ///< [m/s] chassis CG, world
  double yaw = 0.0;             ///< [rad] heading of the chassis x axis, world
  double yaw_rate = 0.0;        ///< [rad/s] vehicle frame z
  double lateral_accel = 0.0;   ///< [m/s^2] vehicle frame y, kinematic
  double energy = 0.0;          ///< [J] kinetic + gravitational potential
  double joint_error = 0.0;     ///< [rad] largest Hinge-2 error over the wheels
  double penetration = 0.0;     ///< [m] deepest wheel penetration
  uint32_t status = 0;          ///< watchdog flags of the step
};
using Trajectory = std::vector<TrajectorySample>;

/// Largest CG speed [m/s].
double max_speed(const Trajectory& t);
/// RMS of the CG height about its mean [m] (vertical jitter of a car at rest).
double rms_vertical_jitter(const Trajectory& t);
/// Largest horizontal distance [m] of the CG from its first sample.
double max_horizontal_drift(const Trajectory& t);
/// Largest 3-D distance [m] of the CG from its first sample (creep on a slope, measured along the surface).
double max_displacement(const Trajectory& t);
/// Largest distance [m] of the CG from the line through `origin` along `heading` [rad], in the ground plane.
double max_lateral_deviation(const Trajectory& t, const Vec2& origin, double heading);
/// Heading change [rad] from `heading` at the last sample, wrapped to (-pi, pi].
double final_yaw(const Trajectory& t, double heading);
/// Means of yaw rate [rad/s] and lateral acceleration [m/s^2] over the samples with time >= t_from [s].
struct SteadyState {
  double yaw_rate = 0.0;
  double lateral_accel = 0.0;
};
SteadyState steady_state(const Trajectory& t, double t_from);
/// Largest rise of energy [J]: max over i of E_i - min_{j <= i} E_j (0 for a non-increasing energy).
double energy_injected(const Trajectory& t);
double max_joint_error(const Trajectory& t);   ///< [rad]
double max_penetration(const Trajectory& t);   ///< [m]
/// OR of every sample's watchdog flags.
uint32_t status_flags(const Trajectory& t);
/// |value - reference| / |reference|, or |value - reference| when the reference is 0.
double relative_error(double value, double reference);

}  // namespace apex
