#include "vehicle/pacejka89.h"

#include <cmath>

namespace apex::pacejka89 {
namespace {

// F = D sin(C atan(B x - E (B x - atan(B x)))) + Sv, with x = slip + Sh and B = BCD / (C D).
double magic(double C, double D, double BCD, double E, double Sh, double Sv, double slip) {
  const double CD = C * D;
  const double B = (CD != 0.0) ? BCD / CD : 0.0;
  const double Bx = B * (slip + Sh);
  return D * std::sin(C * std::atan(Bx - E * (Bx - std::atan(Bx)))) + Sv;
}

// Golden-section search for the slip in [0, hi] where |f| is largest; the curves here are unimodal on that range.
template <class F>
double argmax_abs(F f, double hi) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = 0.0, b = hi;
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = std::fabs(f(x1)), f2 = std::fabs(f(x2));
  for (int i = 0; i < 60; ++i) {
    if (f1 < f2) { a = x1; x1 = x2; f1 = f2; x2 = a + g * (b - a); f2 = std::fabs(f(x2)); }
    else { b = x2; x2 = x1; f2 = f1; x1 = b - g * (b - a); f1 = std::fabs(f(x1)); }
  }
  return 0.5 * (a + b);
}

}  // namespace

double fx(const Pacejka89Coefficients& p, double Fz, double slip) {
  const auto& b = p.b;
  const double C = b[0];
  const double D = Fz * (b[1] * Fz + b[2]);
  const double BCD = (b[3] * Fz * Fz + b[4] * Fz) * std::exp(-b[5] * Fz);
  const double E = b[6] * Fz * Fz + b[7] * Fz + b[8];
  const double Sh = b[9] * Fz + b[10];
  return magic(C, D, BCD, E, Sh, 0.0, slip);
}

double fy(const Pacejka89Coefficients& p, double Fz, double alpha, double gamma) {
  const auto& a = p.a;  // a[11] = a111, a[12] = a112, a[13] = a12, a[14] = a13
  const double C = a[0];
  const double D = Fz * (a[1] * Fz + a[2]);
  const double BCD = a[3] * std::sin(2.0 * std::atan(Fz / a[4])) * (1.0 - a[5] * std::fabs(gamma));
  const double E = a[6] * Fz + a[7];
  const double Sh = a[8] * gamma + a[9] * Fz + a[10];
  return magic(C, D, BCD, E, Sh, fy_vertical_shift(p, Fz, gamma), alpha);
}

double fy_vertical_shift(const Pacejka89Coefficients& p, double Fz, double gamma) {
  const auto& a = p.a;
  return a[11] * Fz * Fz * gamma + a[12] * Fz * gamma + a[13] * Fz + a[14];
}

double mz(const Pacejka89Coefficients& p, double Fz, double alpha, double gamma) {
  const auto& c = p.c;
  const double C = c[0];
  const double D = Fz * (c[1] * Fz + c[2]);
  const double BCD = (c[3] * Fz * Fz + c[4] * Fz) * (1.0 - c[6] * std::fabs(gamma)) * std::exp(-c[5] * Fz);
  const double E = (c[7] * Fz * Fz + c[8] * Fz + c[9]) * (1.0 - c[10] * std::fabs(gamma));
  const double Sh = c[11] * gamma + c[12] * Fz + c[13];
  const double Sv = (c[14] * Fz * Fz + c[15] * Fz) * gamma + c[16] * Fz + c[17];
  return magic(C, D, BCD, E, Sh, Sv, alpha);
}

double peak_slip_percent(const Pacejka89Coefficients& p, double Fz) {
  return argmax_abs([&](double s) { return fx(p, Fz, s); }, 100.0);
}

double peak_slip_deg(const Pacejka89Coefficients& p, double Fz, double gamma) {
  // Measure the peak of the offset-free part: subtract Fy at zero slip so ply-steer does not bias the search.
  const double f0 = fy(p, Fz, 0.0, gamma);
  return argmax_abs([&](double a) { return fy(p, Fz, a, gamma) - f0; }, 45.0);
}

}  // namespace apex::pacejka89
