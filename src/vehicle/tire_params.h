// Parameters of one tire: Pacejka '89 coefficients, geometry, vertical model and low-speed treatment.
#pragma once
#include <array>
#include <string>

namespace apex {

/// Pacejka '89 coefficient set in the formula's native units (Fz in kN, slip in percent or degrees), named as in
/// shared/reference/pacejka89.md. Lateral: a0..a10, a111, a112, a12, a13 (15). Longitudinal: b0..b10 (11).
/// Aligning: c0..c17 (18).
struct Pacejka89Coefficients {
  std::array<double, 15> a{};  ///< index 11 = a111, 12 = a112, 13 = a12, 14 = a13
  std::array<double, 11> b{};
  std::array<double, 18> c{};
};

enum class CombinedSlip {
  kFrictionEllipse,  ///< the report's (Racer's): Fy = Fy0 * sqrt(1 - (Fx/Fx0)^2), favours Fx
  kSlipVector,       ///< normalised slip vector: each slip scaled by its peak, force along the combined slip
};

struct TireParams {
  std::string model = "pacejka89";   ///< selects the tire model at run time; only "pacejka89" exists
  Pacejka89Coefficients pacejka;
  CombinedSlip combined_slip = CombinedSlip::kSlipVector;
  double friction_scale = 1.0;        ///< [-] multiplies Fx, Fy, Mz (and the peak) of the raw coefficient set
  double radius = 0.0;                ///< [m] unloaded radius
  double width = 0.0;                 ///< [m] section width (cylinder length of the collision geom)
  double mass = 0.0;                  ///< [kg] wheel + tire + hub (unsprung mass per corner)
  double spin_inertia = 0.0;          ///< [kg m^2] about the spin axis, wheel + tire + brake disc
  double vertical_stiffness = 0.0;    ///< [N/m] radial stiffness of the carcass (contact softness)
  double vertical_damping = 0.0;      ///< [N s/m] radial damping of the carcass
  double rolling_resistance = 0.0;    ///< [-] Crr: rolling-resistance force = Crr * Fz (load form; see car)
  /// Low-speed treatment (shared/reference/low-speed-stability.md, cure 4): below blend_low the patch force comes
  /// from a damped bristle (anchor) model, above blend_high from Pacejka, smoothly blended in between.
  double low_speed_blend_low = 0.5;   ///< [m/s]
  double low_speed_blend_high = 2.0;  ///< [m/s]
};

}  // namespace apex
