// Parameters of one tire: Pacejka '89 coefficients, geometry, vertical model and low-speed treatment.
#pragma once
#include <array>
#include <string>

#include "vehicle/magic_formula.h"

namespace apex {

/// Pacejka '89 coefficient set in the formula's native units (Fz in kN, slip in percent or degrees), named as in
/// docs/tires.md. Lateral: a0..a10, a111, a112, a12, a13 (15). Longitudinal: b0..b10 (11).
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

enum class TireModelKind {
  kPacejka89,     ///< the 2010 report's Pacejka '89 set (coefficients in the tire TOML)
  kMagicFormula,  ///< MF 5.2 / 6.1 / 6.2 from a .tir tyre property file
};

struct TireParams {
  TireModelKind model = TireModelKind::kPacejka89;  ///< selects the tire model at run time
  std::string source_file;            ///< the tire TOML (or .tir) it was loaded from, for messages
  std::string tir_file;               ///< kMagicFormula: the .tir file the coefficients came from
  Pacejka89Coefficients pacejka;      ///< kPacejka89 only
  CombinedSlip combined_slip = CombinedSlip::kSlipVector;  ///< kPacejka89 only (MF has its own combined slip)
  double friction_scale = 1.0;        ///< [-] kPacejka89: multiplies Fx, Fy, Mz (and the peak) of the raw set
  MagicFormulaParams mf;              ///< kMagicFormula only; SI, ISO-W, the file's tyre side
  double radius = 0.0;                ///< [m] unloaded radius (MF: UNLOADED_RADIUS)
  double width = 0.0;                 ///< [m] section width (cylinder length of the collision geom; MF: WIDTH)
  double mass = 0.0;                  ///< [kg] wheel + tire + hub (unsprung mass per corner)
  double spin_inertia = 0.0;          ///< [kg m^2] about the spin axis, wheel + tire + brake disc
  double vertical_stiffness = 0.0;    ///< [N/m] radial stiffness of the carcass (contact softness)
  double vertical_damping = 0.0;      ///< [N s/m] radial damping of the carcass
  double rolling_resistance = 0.0;    ///< [-] kPacejka89: Crr, rolling-resistance force = Crr * Fz (load form);
                                      ///< kMagicFormula: the file's My / (R0 Fz) at FNOMIN and rest (QSY1), for
                                      ///< closed forms only (the model uses the full speed-dependent My)
  /// Low-speed treatment (docs/tires.md, "Low speed"): below blend_low the patch force comes
  /// from a damped bristle (anchor) model, above blend_high from Pacejka, smoothly blended in between.
  double low_speed_blend_low = 0.5;   ///< [m/s]
  double low_speed_blend_high = 2.0;  ///< [m/s]
};

}  // namespace apex
