// Named maneuvers shared by the headless demo, tests and benchmarks (ARCHITECTURE convention 14).
#pragma once
#include <string>

#include "sim/simulation.h"

namespace apex {

struct LaunchResult {
  bool ok = false;
  std::string message;        ///< why it failed
  double accel_time = 0.0;    ///< [s] standstill to the target speed, full throttle, automatic box
  double accel_distance = 0.0;///< [m]
  int shifts = 0;
  double brake_time = 0.0;    ///< [s] target speed to rest, full brake
  double brake_distance = 0.0;///< [m]
  double peak_decel = 0.0;    ///< [m/s^2]
};

/// On the drag strip: settle, full throttle in 1st to v_target [m/s], then full brakes to rest. The pedals are
/// those of a driver who backs off at wheelspin and lock-up (DriverModel::pedals), on top of the car's own ABS
/// and traction control where its file enables them.
LaunchResult run_launch_and_brake(const CarParams& car, const SimSettings& s, double v_target);

struct SkidpadResult {
  bool ok = false;
  std::string message;
  double speed = 0.0;              ///< [m/s] mean over the lap
  double lap_time = 0.0;           ///< [s]
  double mean_lateral_accel = 0.0; ///< [m/s^2] over the timed lap
  double peak_lateral_accel = 0.0; ///< [m/s^2]
  double max_path_error = 0.0;     ///< [m] largest distance from the circle during the timed lap
};

/// On the skidpad: the driver model accelerates onto the circle of radius R [m] (only 50 m is built in), holds
/// v [m/s] for a run-in lap, then times one lap.
SkidpadResult run_skidpad_lap(const CarParams& car, const SimSettings& s, double radius, double v);

/// Steps with fixed inputs for t seconds; false if the watchdog trips.
bool run_for(Simulation& sim, const DriverInputs& in, double t);

}  // namespace apex
