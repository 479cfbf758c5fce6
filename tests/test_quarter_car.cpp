// Quarter-car rig: ODE's Hinge-2 suspension with ERP/CFM from k and c (step-matched damping) oscillates at
// sqrt(k/m)/2pi with damping ratio c/(2 sqrt(k m)) (ARCHITECTURE 13; issue: 5 % at 1 kHz, 15 % at 60 Hz).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "physics/world.h"
#include "vehicle/suspension.h"

namespace apex {
namespace {

struct Measured {
  double freq = 0.0;   // [Hz] damped natural frequency from zero crossings
  double zeta = 0.0;   // [-] from the logarithmic decrement of successive peaks
};

Measured measure(const std::vector<double>& x, double h) {
  std::vector<double> crossings, peaks;
  for (size_t i = 1; i < x.size(); ++i)
    if ((x[i - 1] > 0) != (x[i] > 0)) crossings.push_back((i - 1 + x[i - 1] / (x[i - 1] - x[i])) * h);
  for (size_t i = 1; i + 1 < x.size(); ++i)
    if (x[i] > x[i - 1] && x[i] >= x[i + 1] && x[i] > 0) peaks.push_back(x[i]);
  Measured m;
  const double period = 2.0 * (crossings.back() - crossings.front()) / (crossings.size() - 1);
  const double wd = 2.0 * M_PI / period;
  const double delta = std::log(peaks[0] / peaks[1]);  // decay per period
  m.zeta = delta / std::sqrt(4.0 * M_PI * M_PI + delta * delta);
  m.freq = wd / (2.0 * M_PI) / std::sqrt(1.0 - m.zeta * m.zeta);  // undamped natural frequency
  return m;
}

void check(double hz, double tol) {
  const double m = 355.0, k = 31500.0, zeta = 0.25;  // a C5 front corner
  const double c = 2.0 * zeta * std::sqrt(k * m);
  const double h = 1.0 / hz;
  const SoftConstraint sc = soft_constraint(k, step_matched_damping(m, k, c, h), h);
  const std::vector<double> x = quarter_car_free_response(m, sc.erp, sc.cfm, h, 0.05, 3.0);
  const Measured r = measure(x, h);
  const double f_expected = std::sqrt(k / m) / (2.0 * M_PI);
  EXPECT_NEAR(r.freq, f_expected, tol * f_expected) << hz << " Hz";
  EXPECT_NEAR(r.zeta, zeta, tol * zeta) << hz << " Hz";
}

TEST(QuarterCar, FrequencyAndDampingAt1kHz) { check(1000.0, 0.05); }
TEST(QuarterCar, FrequencyAndDampingAt60Hz) { check(60.0, 0.15); }

// Without the step matching, implicit Euler's numerical damping at 60 Hz is visible (documents why it exists).
TEST(QuarterCar, UnmatchedDampingOverdampsAt60Hz) {
  const double m = 355.0, k = 31500.0, zeta = 0.25, c = 2.0 * zeta * std::sqrt(k * m), h = 1.0 / 60.0;
  const SoftConstraint sc = soft_constraint(k, c, h);
  const Measured r = measure(quarter_car_free_response(m, sc.erp, sc.cfm, h, 0.05, 3.0), h);
  EXPECT_GT(r.zeta, 1.15 * zeta);
}

}  // namespace
}  // namespace apex
