// Clutch: torque capacity from the pedal and, with auto_launch, from engine speed like a centrifugal launch clutch,
// so the car starts from standstill in 1st with no clutch input. Once it has closed it stays closed until the
// engine falls back near the bite point (hysteresis), so a car cruising at low rpm does not slip its clutch.
#pragma once
#include "vehicle/car_params.h"

namespace apex {

struct ClutchState {
  double engagement = 0.0;  ///< [0..1] fraction of max torque available
  bool closed = false;      ///< auto clutch has fully engaged and is held closed
  bool locked = false;      ///< no slip in the last step (set by the driveline)
  double reengage = 1.0;    ///< [0..1] ramp that closes the clutch again after a shift
};

/// pedal: 1 = pressed (open). shifting: gearbox mid-shift (clutch opens, then closes again over reengage_time [s]
/// like a driver's foot or an automated gearbox, instead of dumping the clutch). Returns the capacity [N m].
double clutch_update(const ClutchParams& p, ClutchState& s, double pedal, double engine_speed, bool in_gear,
                     bool shifting, double reengage_time, double dt);

}  // namespace apex
