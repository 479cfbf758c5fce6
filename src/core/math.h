// Eigen aliases and small helpers used everywhere in the simulation core.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace apex {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

inline double clamp(double x, double lo, double hi) { return std::min(std::max(x, lo), hi); }
inline double sign(double x) { return (x > 0.0) - (x < 0.0); }
inline double lerp(double a, double b, double t) { return a + (b - a) * t; }

/// Cubic smoothstep: 0 below e0, 1 above e1, C1-continuous in between.
inline double smoothstep(double e0, double e1, double x) {
  const double t = clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace apex
