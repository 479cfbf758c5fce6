#include "vehicle/aero.h"

namespace apex {

double drag_constant(const AeroParams& p) {
  return p.drag == DragModel::kCombined ? p.drag_constant : 0.5 * p.air_density * p.drag_coefficient * p.frontal_area;
}

}  // namespace apex
