// Gearbox 1..n, neutral, reverse, with shift time; automatic shifter from a throttle x rpm shift map (the report's
// idea, after Short et al.) and sequential manual shifting.
#pragma once
#include "vehicle/driver_inputs.h"
#include "vehicle/car_params.h"

namespace apex {

struct GearboxState {
  int gear = kGearNeutral;       ///< engaged gear: kGearReverse, kGearNeutral, 1..n
  int target = kGearNeutral;     ///< gear being shifted into
  double shift_timer = 0.0;      ///< [s] time left in the current shift (clutch open, no gear)
  double since_shift = 1e9;      ///< [s] time since the last shift started (shifter hold-off)
  int shifts = 0;                ///< number of shifts so far (telemetry, anti-hunting tests)
  double throttle_filtered = 0.0;  ///< [0..1] throttle as the shifter sees it (low-passed, 0.5 s)
};

/// Overall ratio engine speed / wheel (carrier) speed, signed: negative in reverse, 0 in neutral or mid-shift.
double gearbox_ratio(const DrivelineParams& p, const GearboxState& s);

/// Advances the shift timer and handles requests: explicit gear, sequential up/down, and the automatic shifter
/// (only between forward gears, never into an over-rev). engine_speed [rad/s]; carrier_speed [rad/s]: the road
/// speed over the driven wheels' radius (their spin without slip), from the undriven wheels.
void gearbox_update(const DrivelineParams& p, const EngineParams& e, GearboxState& s, const DriverInputs& in,
                    double engine_speed, double carrier_speed, double dt);

}  // namespace apex
