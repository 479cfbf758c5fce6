// Spring-damper suspension in physical units, expressed as ODE's ERP/CFM for the actual step size.
//
// ODE's soft constraint is implicit Euler of a spring-damper (ODE manual, "How to use ERP and CFM"):
//   ERP = h k / (h k + c),  CFM = 1 / (h k + c).
// Kept as is, implicit Euler adds numerical damping that grows with h (at 60 Hz a 1.7 Hz corner with zeta 0.3
// decays like zeta 0.38). The spring is kept exact, so static sag is m g / k at any h, and the damper is reduced
// so the discrete decay per step equals the continuous one: for the design mass m the implicit-Euler poles satisfy
// |z|^2 = m / (m + h^2 k + h c'), so c' = (m (exp(2 zeta w h) - 1) - h^2 k) / h, with zeta w = c / 2m. Clamped at 0
// when the step is so coarse that implicit Euler alone already damps more than asked.
#pragma once

namespace apex {

struct SoftConstraint {
  double erp = 0.0;  ///< [-]
  double cfm = 0.0;  ///< [m/N] for a linear row (ODE units: velocity error per unit force per step)
};

/// Damper rate [N s/m] that reproduces the continuous decay rate of (m, k, c) under implicit Euler with step h.
double step_matched_damping(double m, double k, double c, double h);

/// ERP/CFM of a spring k [N/m] and damper c [N s/m] at step h [s] (no matching; see step_matched_damping).
SoftConstraint soft_constraint(double k, double c, double h);

}  // namespace apex
