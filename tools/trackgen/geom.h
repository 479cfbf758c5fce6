// Small vector helpers for the track generator (world frame: metres, z up).
#pragma once

#include <cmath>

namespace trackgen {

struct V2 {
  double x = 0, y = 0;
};
struct V3 {
  double x = 0, y = 0, z = 0;
};

inline V2 operator+(V2 a, V2 b) { return {a.x + b.x, a.y + b.y}; }
inline V2 operator-(V2 a, V2 b) { return {a.x - b.x, a.y - b.y}; }
inline V2 operator*(double k, V2 a) { return {k * a.x, k * a.y}; }
inline double dot(V2 a, V2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(V2 a, V2 b) { return a.x * b.y - a.y * b.x; }
inline double length(V2 a) { return std::sqrt(dot(a, a)); }

inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(double k, V3 a) { return {k * a.x, k * a.y, k * a.z}; }
inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double length(V3 a) { return std::sqrt(dot(a, a)); }
inline V3 normalized(V3 a) {
  const double l = length(a);
  return l > 0 ? (1.0 / l) * a : V3{};
}
inline V3 lift(V2 p, double z) { return {p.x, p.y, z}; }

constexpr double kPi = 3.14159265358979323846;
inline double deg(double rad) { return rad * 180.0 / kPi; }
inline double rad(double deg) { return deg * kPi / 180.0; }

// C1 ramp 0 -> 1 over [a, b] (cubic smoothstep, max slope 1.5 / (b - a)).
inline double smoothstep(double a, double b, double x) {
  if (x <= a) return 0.0;
  if (x >= b) return 1.0;
  const double t = (x - a) / (b - a);
  return t * t * (3.0 - 2.0 * t);
}

// C2 ramp 0 -> 1 over [a, b] (quintic smootherstep, max slope 1.875 / (b - a)), and its derivative in x.
inline double smootherstep(double a, double b, double x) {
  if (x <= a) return 0.0;
  if (x >= b) return 1.0;
  const double t = (x - a) / (b - a);
  return t * t * t * (t * (6.0 * t - 15.0) + 10.0);
}
inline double smootherstep_slope(double a, double b, double x) {
  if (x <= a || x >= b) return 0.0;
  const double t = (x - a) / (b - a);
  return 30.0 * t * t * (1.0 - t) * (1.0 - t) / (b - a);
}

}  // namespace trackgen
