// Steering rack: command (road-wheel angle and/or steering-wheel angle through the ratio) → per-wheel angles with
// Ackermann geometry, limited to max_steer. Rear wheels do not steer.
#pragma once
#include <array>

#include "core/frame.h"
#include "vehicle/driver_inputs.h"
#include "vehicle/car_params.h"

namespace apex {

/// Mean road-wheel angle [rad] the driver asks for, limited to +-max_steer.
double steer_command(const SteeringParams& p, const DriverInputs& in);

/// Road-wheel angles [rad] (positive left) of the four wheels for a mean angle: the inner wheel turns more so
/// both front wheels roll about one centre on the rear axle line (cot d_out - cot d_in = track / wheelbase),
/// blended with parallel steer by the ackermann fraction.
std::array<double, kNumWheels> wheel_steer_angles(const SteeringParams& p, double wheelbase, double front_track,
                                                  double mean_angle);

}  // namespace apex
