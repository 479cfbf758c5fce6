// What the driver (keyboard, wheel, script or driver model) asks of the car in one step: the vehicle model's input,
// so it lives in vehicle/ (vehicle/ never includes sim/; tests/check_fences.sh).
#pragma once
#include <climits>

namespace apex {

inline constexpr int kGearReverse = -1;
inline constexpr int kGearNeutral = 0;
inline constexpr int kGearKeep = INT_MIN;  ///< no gear request this step

struct DriverInputs {
  double throttle = 0.0;             ///< [0..1] accelerator pedal
  double brake = 0.0;                ///< [0..1] brake pedal
  double clutch = 0.0;               ///< [0..1] clutch pedal, 1 = fully pressed (disengaged)
  double handbrake = 0.0;            ///< [0..1] handbrake lever (rear wheels)
  double steer_angle = 0.0;          ///< [rad] road-wheel angle command, positive left (ISO 8855)
  double steering_wheel_angle = 0.0; ///< [rad] steering-wheel angle, positive left; adds steering_wheel/ratio
  int gear = kGearKeep;              ///< kGearReverse, kGearNeutral, 1..n or kGearKeep
  bool shift_up = false;             ///< sequential up-shift request (edge, this step only)
  bool shift_down = false;           ///< sequential down-shift request (edge, this step only)
  bool automatic = true;             ///< automatic shifter chooses forward gears
};

}  // namespace apex
