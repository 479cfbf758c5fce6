// Engine: full-throttle torque curve (the report's quadratic or a table), throttle map, friction and engine braking,
// idle-speed controller and rev limiter. Crank speed itself is integrated by the driveline.
#pragma once
#include "vehicle/car_params.h"

namespace apex {

struct EngineState {
  double speed = 0.0;         ///< [rad/s] crankshaft
  bool limiter_cut = false;   ///< fuel cut by the rev limiter (with hysteresis)
  double throttle = 0.0;      ///< [0..1] effective throttle after map, idle controller and limiter (telemetry)
  bool stalled = false;       ///< below stall speed: no fuel, no idle control, until restarted
};

/// Full-throttle brake torque [N m] at a crank speed [rad/s] (the curve; never negative).
double engine_full_torque(const EngineParams& p, double speed);
/// Friction and pumping torque [N m] (positive number, acts against rotation).
double engine_friction_torque(const EngineParams& p, double speed);
/// Net crank torque [N m] for a pedal position at the state's speed; updates the limiter and effective throttle.
/// T = th * (T_full + T_fric) - T_fric, so th = 1 gives the curve and th = 0 gives engine braking.
double engine_torque(const EngineParams& p, EngineState& s, double pedal);

/// Stall and restart (only when stall_speed > 0): the engine stalls when dragged below stall_speed, and the starter
/// brings it back to idle as soon as nothing holds it down (neutral or clutch pedal pressed). The crank spins up
/// instantly: the starter's few hundred milliseconds are not modelled.
void engine_stall_update(const EngineParams& p, EngineState& s, bool free_to_start);

}  // namespace apex
