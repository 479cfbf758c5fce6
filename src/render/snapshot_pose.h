// From the simulation's snapshots to what the renderer draws: the car pose interpolated between the last two
// fixed steps (render rate independent of physics rate), wheel rolling angles integrated from the driveline's
// wheel speeds (the ODE wheel bodies do not spin), and where the car model sits on the simulated chassis.
#pragma once
#include <array>

#include "render/renderer.h"
#include "sim/ghost.h"
#include "sim/simulation.h"

namespace apex {

/// Model origin (ground, midway between the axles) in the CG frame, and wheel scale for the model wheel of
/// radius `model_wheel_radius` [m].
CarModelPlacement car_model_placement(const CarParams& car, float model_wheel_radius = 0.339f);

/// Integrates each wheel's rolling angle [rad] by its spin [rad/s] (interpolated like the pose) over dt [s].
void advance_spin(std::array<float, 4>& angles, const SimSnapshot& prev, const SimSnapshot& cur, float alpha,
                  float dt);

/// The pose at alpha in [0, 1] between prev (0) and cur (1).
CarPose interpolate_pose(const SimSnapshot& prev, const SimSnapshot& cur, float alpha,
                         const std::array<float, 4>& spin_angles);

/// The ghost's sample as the renderer draws a car (FrameView::ghost); its brake lamps dark.
CarPose ghost_pose(const GhostSample& g);

}  // namespace apex
