#include "vehicle/differential.h"

#include <cmath>

namespace apex {

double diff_lock_limit(const DrivelineParams& p, double input_torque) {
  if (p.diff == DiffKind::kOpen) return 0.0;
  return p.lsd_preload + p.lsd_ramp * std::fabs(input_torque);
}

}  // namespace apex
