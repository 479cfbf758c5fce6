#include "vehicle/suspension.h"

#include <algorithm>
#include <cmath>

namespace apex {

double step_matched_damping(double m, double k, double c, double h) {
  const double decay = c / (2.0 * m);  // zeta * omega_n [1/s]
  const double cm = (m * (std::exp(2.0 * decay * h) - 1.0) - h * h * k) / h;
  return std::max(cm, 0.0);
}

SoftConstraint soft_constraint(double k, double c, double h) {
  const double d = h * k + c;
  return {h * k / d, 1.0 / d};
}

}  // namespace apex
