#include "vehicle/steering.h"

#include <cmath>

#include "core/math.h"

namespace apex {

double steer_command(const SteeringParams& p, const DriverInputs& in) {
  return clamp(in.steer_angle + in.steering_wheel_angle / p.steering_ratio, -p.max_steer, p.max_steer);
}

std::array<double, kNumWheels> wheel_steer_angles(const SteeringParams& p, double L, double t, double d) {
  std::array<double, kNumWheels> a{0.0, 0.0, 0.0, 0.0};
  if (std::fabs(d) < 1e-9) return a;
  // Turn radius of the front-axle midpoint's projection on the rear axle line, from the mean angle.
  const double R = L / std::tan(std::fabs(d));
  const double inner = std::atan(L / (R - 0.5 * t));
  const double outer = std::atan(L / (R + 0.5 * t));
  const double s = sign(d);
  const double in_a = lerp(std::fabs(d), inner, p.ackermann), out_a = lerp(std::fabs(d), outer, p.ackermann);
  // Turning left (d > 0): the left wheel is the inner one.
  a[kFrontLeft] = s * clamp(d > 0 ? in_a : out_a, 0.0, p.max_steer);
  a[kFrontRight] = s * clamp(d > 0 ? out_a : in_a, 0.0, p.max_steer);
  return a;
}

}  // namespace apex
