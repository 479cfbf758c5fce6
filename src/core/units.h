// Physical constants and the unit conversions used when parameters are loaded. Physics code works in SI and
// never converts; the only other users are the tire model's boundary (Pacejka '89 works in kN, deg and percent)
// and report printing.
#pragma once
#include <numbers>

namespace apex::units {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kStandardGravity = 9.80665;  ///< [m/s^2]

inline constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }
inline constexpr double rpm_to_rad_per_s(double rpm) { return rpm * 2.0 * kPi / 60.0; }
inline constexpr double rad_per_s_to_rpm(double w) { return w * 60.0 / (2.0 * kPi); }
inline constexpr double kmh_to_m_per_s(double kmh) { return kmh / 3.6; }
inline constexpr double m_per_s_to_kmh(double v) { return v * 3.6; }
inline constexpr double mph_to_m_per_s(double mph) { return mph * 0.44704; }
inline constexpr double m_per_s_to_mph(double v) { return v / 0.44704; }

}  // namespace apex::units
