// Force feedback from the tires: the torque about the front steering axes (aligning moments plus lateral forces
// through the mechanical trail) seen at the steering wheel, and what a wheel device is sent: gain, damping,
// low-speed centring, a first-order filter, a soft limiter that counts clipping, and a minimum force.
#pragma once
#include <cstdint>

#include "vehicle/tire.h"

namespace apex {

/// Torque about the front steering axes [N m] (sum of both), positive turning the road wheels left (ISO z). Each
/// tire contributes its aligning moment Mz and its lateral force Fy acting `trail` [m] behind the steering axis
/// (caster trail): -trail * Fy. Both resist the slip, so in a left turn the sum is negative: it returns the wheels
/// to centre. Past the peak slip angle Mz collapses (the pneumatic trail goes to zero) and the sum lightens.
double kingpin_torque(const TireForces& front_left, const TireForces& front_right, double trail);

struct FfbParams {
  double gain = 1.0;                   ///< [-] device torque per N m at the steering wheel
  double max_torque = 8.0;             ///< [N m] the device's full-scale torque
  double limiter_knee = 0.75;          ///< [-] fraction of max_torque where the soft limiter starts to bend
  double damping = 0.05;               ///< [N m s/rad] against the steering wheel's angular rate
  double min_torque = 0.0;             ///< [N m] added in the torque's direction (overcomes the device's friction)
  double centring = 1.0;               ///< [N m/rad] spring to centre at low speed (tires give nothing at rest)
  double centring_speed = 5.0;         ///< [m/s] centring fades out linearly up to this speed
  double filter_hz = 30.0;             ///< [Hz] first-order low-pass cut-off; 0 = no filter
};

struct FfbState {
  double filtered = 0.0;  ///< [N m] low-passed device torque before the limiter
  uint64_t samples = 0;   ///< outputs computed
  uint64_t clipped = 0;   ///< outputs whose request exceeded the limiter's knee (the overlay's clipping %)
  double clipping_fraction() const { return samples ? static_cast<double>(clipped) / samples : 0.0; }
};

struct FfbInput {
  double steering_wheel_torque = 0.0;  ///< [N m] from the tires (SimSnapshot::steering_wheel_torque)
  double steering_wheel_angle = 0.0;   ///< [rad] the device's angle, positive left
  double steering_wheel_rate = 0.0;    ///< [rad/s]
  double speed = 0.0;                  ///< [m/s] car speed
};

/// Device torque [N m], positive turning the wheel left, |output| <= max_torque (a smooth limiter: linear up to
/// knee * max, then a tanh blend towards max).
double ffb_output(const FfbParams& p, FfbState& s, const FfbInput& in, double dt);

}  // namespace apex
