// Differential: open (equal torque split) or clutch-pack limited slip (locking torque up to preload + ramp*|input|,
// transferred from the faster to the slower wheel).
#pragma once
#include "vehicle/car_params.h"

namespace apex {

/// Locking-torque limit [N m] for an input torque at the carrier [N m]; 0 for an open differential.
double diff_lock_limit(const DrivelineParams& p, double input_torque);

}  // namespace apex
