#include "input/haptic.h"

#include <algorithm>
#include <cmath>

namespace apex {

double FfbOutput::send(double torque) {
  if (!dev_.supported()) {
    if (message_.empty()) message_ = "no force feedback: " + dev_.describe();
    return 0.0;
  }
  const double f = std::clamp(torque / max_torque_, -1.0, 1.0);
  // Devices update at ~1 kHz internally; resending an unchanged level only costs USB traffic.
  if (std::fabs(f - last_) >= 1.0 / 32768.0) {
    dev_.set_constant(f);
    last_ = f;
  }
  return f;
}

}  // namespace apex
