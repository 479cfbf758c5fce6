// Aerodynamic drag (1/2 rho Cd A v^2, or the report's combined constant) and optional downforce per axle.
#pragma once
#include "vehicle/car_params.h"

namespace apex {

/// Drag constant k [N s^2/m^2] so that F_drag = k v^2.
double drag_constant(const AeroParams& p);

}  // namespace apex
