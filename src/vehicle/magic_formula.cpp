#include "vehicle/magic_formula.h"

#include <algorithm>
#include <cmath>

namespace apex {
namespace {

constexpr double kEps = 1e-6;  // keeps B = K / (C D) finite at zero load or zero shape factor (MF-Tyre's epsilon)

double sgn(double x) { return (x > 0.0) - (x < 0.0); }
double nonzero(double x) { return x + (x < 0.0 ? -kEps : kEps); }
double limited(double v, double lo, double hi) { return hi > lo ? std::clamp(v, lo, hi) : v; }
// cos(atan(x)), the formula's weighting by a slip, as the identity 1 / sqrt(1 + x^2): one square root instead of
// two transcendental calls (the same function to rounding; the tire is evaluated some 40 times a car-step).
double cos_atan(double x) { return 1.0 / std::sqrt(1.0 + x * x); }

// sin(C atan(B x - E (B x - atan(B x)))): the magic formula's shape.
double shape(double B, double C, double E, double x) {
  const double Bx = B * x;
  return std::sin(C * std::atan(Bx - E * (Bx - std::atan(Bx))));
}
// cos(C atan(B x - E (B x - atan(B x)))): the combined-slip weighting functions' and the trail's shape.
double cos_shape(double B, double C, double E, double x) {
  const double Bx = B * x;
  return std::cos(C * std::atan(Bx - E * (Bx - std::atan(Bx))));
}

// The quantities every part of the model shares (4.E1-4.E8): inputs limited to the fit's ranges, scaled nominal
// load, normalised load and pressure increments, tan-based slip angle, sin-based inclination, friction scales.
struct Common {
  double fz, kappa, alpha, gamma;  // limited inputs
  double fz0;                      // [N] Fz0' = LFZO FNOMIN
  double dfz, dpi;                 // [-]
  double alpha_s, gamma_s;         // alpha* = tan(alpha), gamma* = sin(gamma)
  double lmux, lmuy;               // lambda*_mu: LMU / (1 + LMUV Vs / V0); lambda'_mu = lambda*_mu (A_mu = 1)
};

Common common(const MagicFormulaParams& p, const MfInput& in) {
  Common c;
  c.fz = std::max(in.fz, 0.0);
  if (p.FZMAX > 0.0) c.fz = std::min(c.fz, p.FZMAX);
  c.kappa = limited(in.kappa, p.KPUMIN, p.KPUMAX);
  c.alpha = limited(in.alpha, p.ALPMIN, p.ALPMAX);
  c.gamma = limited(in.gamma, p.CAMMIN, p.CAMMAX);
  c.fz0 = p.LFZO * p.FNOMIN;
  c.dfz = (c.fz - c.fz0) / c.fz0;
  const double pres = limited(p.INFLPRES, p.PRESMIN, p.PRESMAX);
  c.dpi = p.NOMPRES > 0.0 ? (pres - p.NOMPRES) / p.NOMPRES : 0.0;
  c.alpha_s = std::tan(c.alpha);
  c.gamma_s = std::sin(c.gamma);
  const double vs = std::fabs(in.vx) * std::hypot(c.kappa, c.alpha_s);  // slip speed [m/s]
  const double v0 = p.LONGVL > 0.0 ? p.LONGVL : 16.7;
  c.lmux = p.LMUX / (1.0 + p.LMUV * vs / v0);
  c.lmuy = p.LMUY / (1.0 + p.LMUV * vs / v0);
  return c;
}

// MF 5.2 scales the inclination per force (gamma_x = LGAX gamma, ...); 6.1 uses sin(gamma) throughout.
double gamma_x(const MagicFormulaParams& p, const Common& c) { return p.is_mf52() ? c.gamma * p.LGAX : c.gamma_s; }
double gamma_y(const MagicFormulaParams& p, const Common& c) { return p.is_mf52() ? c.gamma * p.LGAY : c.gamma_s; }
double gamma_z(const MagicFormulaParams& p, const Common& c) { return p.is_mf52() ? c.gamma * p.LGAZ : c.gamma_s; }

// shape() and its derivative with respect to x.
double shape_dx(double B, double C, double E, double x, double* d) {
  const double Bx = B * x;
  const double u = Bx - E * (Bx - std::atan(Bx));
  const double y = C * std::atan(u);
  *d = std::cos(y) * C / (1.0 + u * u) * B * (1.0 - E + E / (1.0 + Bx * Bx));
  return std::sin(y);
}
// cos_shape() and its derivative with respect to B (x held).
double cos_shape_dB(double B, double C, double E, double x, double* d) {
  const double Bx = B * x;
  const double u = Bx - E * (Bx - std::atan(Bx));
  const double y = C * std::atan(u);
  *d = -std::sin(y) * C / (1.0 + u * u) * x * (1.0 - E + E / (1.0 + Bx * Bx));
  return std::cos(y);
}

// The peak friction coefficient of Fx before lambda*_mu (4.E13).
double mu_x0(const MagicFormulaParams& p, const Common& c, double g) {
  return (p.PDX1 + p.PDX2 * c.dfz) * (1.0 + p.PPX3 * c.dpi + p.PPX4 * c.dpi * c.dpi) * (1.0 - p.PDX3 * g * g);
}

// Pure longitudinal slip (4.E9-4.E18) and the combined-slip weighting by the slip angle (4.E50-4.E57), split into
// what depends on kappa (mf_fx) and what does not (here).
MfFxCurve fx_curve(const MagicFormulaParams& p, const Common& c, double vx) {
  MfFxCurve q;
  q.zero = false;
  q.kpu_min = p.KPUMIN, q.kpu_max = p.KPUMAX;
  q.fz = c.fz;
  q.lmuv = p.LMUV, q.lmux0 = p.LMUX, q.v0 = p.LONGVL > 0.0 ? p.LONGVL : 16.7;
  q.speed = std::fabs(vx), q.alpha_s = c.alpha_s;
  const double g = gamma_x(p, c);
  q.Cx = p.PCX1 * p.LCX;                                                                             // (4.E11)
  q.mux0 = mu_x0(p, c, g);
  q.mux = q.mux0 * c.lmux;                                                                           // (4.E13)
  q.Dx = q.mux * c.fz;                                                                               // (4.E12)
  q.Kxk = c.fz * (p.PKX1 + p.PKX2 * c.dfz) * std::exp(p.PKX3 * c.dfz) *
          (1.0 + p.PPX1 * c.dpi + p.PPX2 * c.dpi * c.dpi) * p.LKX;                                    // (4.E15)
  q.Bx = q.Kxk / (q.Cx * q.Dx + kEps);                                                               // (4.E16)
  q.SHx = (p.PHX1 + p.PHX2 * c.dfz) * p.LHX;                                                         // (4.E17)
  q.sv0 = c.fz * (p.PVX1 + p.PVX2 * c.dfz) * p.LVX;
  q.SVx = q.sv0 * c.lmux;                                                                            // (4.E18)
  const double e0 = p.PEX1 + p.PEX2 * c.dfz + p.PEX3 * c.dfz * c.dfz;
  for (int s = -1; s <= 1; ++s) q.ex[s + 1] = std::min(e0 * (1.0 - p.PEX4 * s) * p.LEX, 1.0);        // (4.E14)
  q.bxa0 = p.RBX1 + p.RBX3 * g * g;                                                                  // (4.E54)
  q.rbx2 = p.RBX2, q.lxal = p.LXAL;
  q.Cxa = p.RCX1;                                                                                    // (4.E55)
  q.Exa = std::min(p.REX1 + p.REX2 * c.dfz, 1.0);                                                    // (4.E56)
  q.xa1 = c.alpha_s + p.RHX1, q.xa2 = p.RHX1;                                                        // (4.E53, 4.E57)
  return q;
}

// Fx0 (4.E9) at slip kappa (limited), with lambda*_mu of the slip speed when LMUV is set; *d = dFx0/dkappa.
double fx0_at(const MfFxCurve& q, double kappa, double* d) {
  double Dx = q.Dx, Bx = q.Bx, SVx = q.SVx;
  if (q.lmuv != 0.0) {  // lambda*_mu falls with the slip speed |vx| hypot(kappa, alpha*) (4.E7)
    const double vs = q.speed * std::hypot(kappa, q.alpha_s);
    const double lmux = q.lmux0 / (1.0 + q.lmuv * vs / q.v0);
    Dx = q.mux0 * lmux * q.fz;
    Bx = q.Kxk / (q.Cx * Dx + kEps);
    SVx = q.sv0 * lmux;
  }
  const double kx = kappa + q.SHx;                                                                   // (4.E10)
  const double Ex = q.ex[1 + static_cast<int>(sgn(kx))];
  if (!d) return Dx * shape(Bx, q.Cx, Ex, kx) + SVx;
  double ds = 0.0;
  const double s = shape_dx(Bx, q.Cx, Ex, kx, &ds);
  *d = Dx * ds;
  return Dx * s + SVx;
}

}  // namespace

MfFxCurve mf_fx_curve(const MagicFormulaParams& p, const MfInput& in) {
  if (!(in.fz > 0.0)) return {};
  MfInput at = in;
  at.kappa = 0.0;
  return fx_curve(p, common(p, at), in.vx);
}

double mf_fx(const MfFxCurve& q, double kappa_in, double* dfx_dkappa) {
  if (q.zero) {
    if (dfx_dkappa) *dfx_dkappa = 0.0;
    return 0.0;
  }
  const double kappa = limited(kappa_in, q.kpu_min, q.kpu_max);
  const double cr = cos_atan(q.rbx2 * kappa);
  const double Bxa = q.bxa0 * cr * q.lxal;                                                           // (4.E54)
  if (!dfx_dkappa) {
    const double fx0 = fx0_at(q, kappa, nullptr);
    return cos_shape(Bxa, q.Cxa, q.Exa, q.xa1) / cos_shape(Bxa, q.Cxa, q.Exa, q.xa2) * fx0;          // (4.E50)
  }
  if (q.lmuv != 0.0 || kappa != kappa_in) {
    // Held at the fit's limit: no slope. LMUV's slip-speed term: by central differences (not differentiated).
    const double h = 1e-6;
    *dfx_dkappa = kappa != kappa_in ? 0.0 : (mf_fx(q, kappa + h) - mf_fx(q, kappa - h)) / (2.0 * h);
    return mf_fx(q, kappa_in);
  }
  double dfx0 = 0.0, dn = 0.0, dm = 0.0;
  const double fx0 = fx0_at(q, kappa, &dfx0);
  const double n = cos_shape_dB(Bxa, q.Cxa, q.Exa, q.xa1, &dn);
  const double m = cos_shape_dB(Bxa, q.Cxa, q.Exa, q.xa2, &dm);
  const double G = n / m;
  // dBxa/dkappa: d cos(atan(r k))/dk = -r^2 k cos^3(atan(r k)).
  const double dBxa = q.bxa0 * (-q.rbx2 * q.rbx2 * kappa * cr * cr * cr) * q.lxal;
  *dfx_dkappa = (dn * m - n * dm) / (m * m) * dBxa * fx0 + G * dfx0;
  return G * fx0;
}

namespace {

struct PureY {
  double fy0, kya, muy, By, Cy, SHy, SVy;
};
double mu_y(const MagicFormulaParams& p, const Common& c, double g) {
  return (p.PDY1 + p.PDY2 * c.dfz) * (1.0 + p.PPY3 * c.dpi + p.PPY4 * c.dpi * c.dpi) * (1.0 - p.PDY3 * g * g) *
         c.lmuy;                                                                                     // (4.E23)
}
PureY pure_y(const MagicFormulaParams& p, const Common& c, double g) {
  const double Cy = p.PCY1 * p.LCY;                                                                  // (4.E21)
  const double muy = mu_y(p, c, g);
  const double Dy = muy * c.fz;                                                                      // (4.E22)
  const double Kya = p.PKY1 * c.fz0 * (1.0 + p.PPY1 * c.dpi) * (1.0 - p.PKY3 * std::fabs(g)) *
                     std::sin(p.PKY4 * std::atan(c.fz / ((p.PKY2 + p.PKY5 * g * g) * (1.0 + p.PPY2 * c.dpi) * c.fz0))) *
                     p.LKY;                                                                          // (4.E25)
  const double Kya_s = nonzero(Kya);
  const double SVyg = c.fz * (p.PVY3 + p.PVY4 * c.dfz) * g * p.LKYC * c.lmuy;                        // (4.E28)
  double SHy = (p.PHY1 + p.PHY2 * c.dfz) * p.LHY;                                                    // (4.E27)
  if (p.is_mf52()) {
    SHy += p.PHY3 * g * p.LKYC;  // MF 5.2: a camber shift of its own
  } else {
    const double Kyg0 = c.fz * (p.PKY6 + p.PKY7 * c.dfz) * (1.0 + p.PPY5 * c.dpi) * p.LKYC;           // (4.E30)
    SHy += (Kyg0 * g - SVyg) / Kya_s;
  }
  const double SVy = c.fz * (p.PVY1 + p.PVY2 * c.dfz) * p.LVY * c.lmuy + SVyg;                       // (4.E29)
  const double ay = c.alpha_s + SHy;                                                                 // (4.E20)
  const double Ey = std::min((p.PEY1 + p.PEY2 * c.dfz) *
                                 (1.0 + p.PEY5 * g * g - (p.PEY3 + p.PEY4 * g) * sgn(ay)) * p.LEY,
                             1.0);                                                                   // (4.E24)
  const double By = Kya / (Cy * Dy + kEps);                                                          // (4.E26)
  return {Dy * shape(By, Cy, Ey, ay) + SVy, Kya, muy, By, Cy, SHy, SVy};                             // (4.E19)
}

struct WeightY {
  double gyk, svyk;
};
// Combined-slip weighting of Fy by the longitudinal slip, and the kappa-induced side force (4.E58-4.E67).
WeightY weight_y(const MagicFormulaParams& p, const Common& c, double muy) {
  const double g = gamma_y(p, c);
  const double DVyk = muy * c.fz * (p.RVY1 + p.RVY2 * c.dfz + p.RVY3 * g) * cos_atan(p.RVY4 * c.alpha_s);
  const double SVyk = DVyk * std::sin(p.RVY5 * std::atan(p.RVY6 * c.kappa)) * p.LVYKA;
  const double SHyk = p.RHY1 + p.RHY2 * c.dfz;
  const double Byk = (p.RBY1 + p.RBY4 * g * g) * cos_atan(p.RBY2 * (c.alpha_s - p.RBY3)) * p.LYKA;
  const double Cyk = p.RCY1;
  const double Eyk = std::min(p.REY1 + p.REY2 * c.dfz, 1.0);
  return {cos_shape(Byk, Cyk, Eyk, c.kappa + SHyk) / cos_shape(Byk, Cyk, Eyk, SHyk), SVyk};
}

double slip_stiffness_at(const MagicFormulaParams& p, const Common& c) { return fx_curve(p, c, 0.0).Kxk; }
double rolling_moment(const MagicFormulaParams& p, const Common& c, double vx, double fx);

}  // namespace

MfOutput magic_formula(const MagicFormulaParams& p, const MfInput& in, MfOutputs what) {
  MfOutput out;
  if (!(in.fz > 0.0)) return out;
  const Common c = common(p, in);
  const MfFxCurve px = fx_curve(p, c, in.vx);
  out.fx = mf_fx(px, in.kappa);                                                                      // (4.E50)
  if (what == MfOutputs::kFxOnly) return out;

  const double gy = gamma_y(p, c), gz = gamma_z(p, c);
  const PureY py = pure_y(p, c, gy);
  const WeightY wy = weight_y(p, c, py.muy);
  out.fy = wy.gyk * py.fy0 + wy.svyk;                                                                // (4.E58)

  // Aligning moment: pneumatic trail on the camber-free side force plus the residual moment and Fx's arm.
  const double R0 = p.UNLOADED_RADIUS;
  const double Kya_s = nonzero(py.kya);
  const double SHt = p.QHZ1 + p.QHZ2 * c.dfz + (p.QHZ3 + p.QHZ4 * c.dfz) * gz;                       // (4.E35)
  const double at = c.alpha_s + SHt;                                                                 // (4.E34)
  const double SHf = py.SHy + py.SVy / Kya_s;                                                        // (4.E38)
  const double ar = c.alpha_s + SHf;                                                                 // (4.E37)
  const double Bt = (p.QBZ1 + p.QBZ2 * c.dfz + p.QBZ3 * c.dfz * c.dfz) * (1.0 + p.QBZ4 * gz + p.QBZ5 * std::fabs(gz)) *
                    p.LKY / c.lmuy;                                                                  // (4.E40)
  const double Ct = p.QCZ1;                                                                          // (4.E41)
  const double Dt0 = c.fz * (R0 / c.fz0) * (p.QDZ1 + p.QDZ2 * c.dfz) * (1.0 - p.PPZ1 * c.dpi) * p.LTR;  // (4.E42)
  // (4.E43) with the signed camber term of the 2010 paper (A60): the book's |gamma| does not match TNO's solver
  // at negative inclination (MFeval's comparison).
  const double Dt = Dt0 * (1.0 + p.QDZ3 * gz + p.QDZ4 * gz * gz);
  const double Et = std::min((p.QEZ1 + p.QEZ2 * c.dfz + p.QEZ3 * c.dfz * c.dfz) *
                                 (1.0 + (p.QEZ4 + p.QEZ5 * gz) * (2.0 / M_PI) * std::atan(Bt * Ct * at)),
                             1.0);                                                                   // (4.E44)
  const double cos_a = std::cos(c.alpha);
  const double Br = p.QBZ9 * p.LKY / c.lmuy + p.QBZ10 * py.By * py.Cy;                               // (4.E45)
  double Dr;                                                                                         // (4.E47)
  if (p.is_mf52()) {
    Dr = c.fz * R0 * ((p.QDZ6 + p.QDZ7 * c.dfz) * p.LRES + (p.QDZ8 + p.QDZ9 * c.dfz) * gz) * c.lmuy;
  } else {
    Dr = c.fz * R0 *
         ((p.QDZ6 + p.QDZ7 * c.dfz) * p.LRES +
          ((p.QDZ8 + p.QDZ9 * c.dfz) * (1.0 + p.PPZ2 * c.dpi) + (p.QDZ10 + p.QDZ11 * c.dfz) * std::fabs(gz)) * gz *
              p.LKZC) *
         c.lmuy * cos_a;
  }
  // Combined slip: equivalent slip angles (4.E77, 4.E78), the side force without camber (4.E74).
  const double r = px.Kxk / Kya_s;
  const double at_eq = std::copysign(std::sqrt(at * at + r * r * c.kappa * c.kappa), at);
  const double ar_eq = std::copysign(std::sqrt(ar * ar + r * r * c.kappa * c.kappa), ar);
  // The side force the trail acts on: 6.1's camber-free Fy (4.E74); MF 5.2's Fy without the kappa-induced part
  // (the MF-Tyre 5.2 manual's Mz = -t (Fy - SVyk) + Mzr + s Fx).
  double fy_trail;
  if (p.is_mf52()) fy_trail = out.fy - wy.svyk;
  else fy_trail = gy == 0.0 ? wy.gyk * py.fy0 : wy.gyk * pure_y(p, c, 0.0).fy0;
  const double t = Dt * cos_shape(Bt, Ct, Et, at_eq) * cos_a;                                        // (4.E73)
  const double mzr = Dr * cos_atan(Br * ar_eq);                                                     // (4.E75)
  const double s = R0 * (p.SSZ1 + p.SSZ2 * (out.fy / c.fz0) + (p.SSZ3 + p.SSZ4 * c.dfz) * gz) * p.LS;  // (4.E76)
  out.mz = -t * fy_trail + mzr + s * out.fx;                                                    // (4.E71)

  // Overturning couple (4.E69) in the form of the 2010 paper's eq. 49 that matches TNO's solver: the square inside
  // the atan (the book drops a pair of parentheses there), loads over the unscaled FNOMIN.
  const double g = c.gamma_s, fyn = out.fy / p.FNOMIN, fzn = c.fz / p.FNOMIN;
  out.mx = R0 * c.fz * p.LMX *
               (p.QSX1 * p.LVMX - p.QSX2 * g * (1.0 + p.PPMX1 * c.dpi) + p.QSX3 * fyn - p.QSX12 * g * std::fabs(g) +
                p.QSX4 * std::cos(p.QSX5 * std::atan((p.QSX6 * fzn) * (p.QSX6 * fzn))) *
                    std::sin(p.QSX7 * g + p.QSX8 * std::atan(p.QSX9 * fyn)) +
                p.QSX10 * std::atan(p.QSX11 * fzn) * g) +
           R0 * out.fy * p.LMX * (p.QSX13 + p.QSX14 * std::fabs(g));

  out.my = rolling_moment(p, c, in.vx, out.fx);
  return out;
}

double mf_rolling_moment(const MagicFormulaParams& p, double fz, double vx, double gamma, double fx) {
  if (!(fz > 0.0)) return 0.0;
  return rolling_moment(p, common(p, {fz, 0.0, 0.0, gamma, vx}), vx, fx);
}

namespace {

// 4.E70 (MF 5.2: proportional to Fz) at c's load and inclination. Negative for forward rolling: it opposes the spin.
double rolling_moment(const MagicFormulaParams& p, const Common& c, double vx, double fx) {
  const double v0 = p.LONGVL > 0.0 ? p.LONGVL : 16.7;
  const double vr = vx / v0;
  const double fnom = p.FNOMIN;
  const double poly = p.QSY1 + p.QSY2 * fx / fnom + p.QSY3 * std::fabs(vr) + p.QSY4 * vr * vr * vr * vr;
  double my;
  if (p.is_mf52()) {
    my = p.UNLOADED_RADIUS * c.fz * poly * p.LMY;
  } else {
    const double pr = p.NOMPRES > 0.0 ? limited(p.INFLPRES, p.PRESMIN, p.PRESMAX) / p.NOMPRES : 1.0;
    my = p.UNLOADED_RADIUS * fnom * p.LMY * (poly + (p.QSY5 + p.QSY6 * c.fz / fnom) * c.gamma * c.gamma) *
         std::pow(c.fz / fnom, p.QSY7) * std::pow(pr, p.QSY8);
  }
  return vx < 0.0 ? my : -my;
}

}  // namespace

double magic_formula_fx0(const MagicFormulaParams& p, double fz, double kappa, double gamma) {
  if (!(fz > 0.0)) return 0.0;
  const Common c = common(p, {fz, kappa, 0.0, gamma, 0.0});
  return fx0_at(fx_curve(p, c, 0.0), c.kappa, nullptr);
}

double magic_formula_fy0(const MagicFormulaParams& p, double fz, double alpha, double gamma) {
  if (!(fz > 0.0)) return 0.0;
  const Common c = common(p, {fz, 0.0, alpha, gamma, 0.0});
  return pure_y(p, c, gamma_y(p, c)).fy0;
}

namespace {

// The load-only functions at the load terms of c (common() at zero slip and inclination).
double peak_mu_x_at(const MagicFormulaParams& p, const Common& c) { return mu_x0(p, c, gamma_x(p, c)) * c.lmux; }
double relaxation_length_x_at(const MagicFormulaParams& p, const Common& c, double kxk) {
  if (p.PTX1 != 0.0) {  // MF 5.2 form (also in many 6.1 files)
    return std::max(c.fz * (p.PTX1 + p.PTX2 * c.dfz) * std::exp(-p.PTX3 * c.dfz) * (p.UNLOADED_RADIUS / c.fz0) *
                        p.LSGKP,
                    0.0);
  }
  if (p.LONGITUDINAL_STIFFNESS > 0.0) return std::fabs(kxk) / p.LONGITUDINAL_STIFFNESS;
  return 0.0;
}
double relaxation_length_y_at(const MagicFormulaParams& p, const Common& c) {
  if (p.PTY1 != 0.0 && p.PTY2 != 0.0) {
    return std::max(p.PTY1 * std::sin(2.0 * std::atan(c.fz / (p.PTY2 * c.fz0))) * p.UNLOADED_RADIUS * p.LFZO *
                        p.LSGAL,
                    0.0);
  }
  if (p.LATERAL_STIFFNESS > 0.0) return std::fabs(pure_y(p, c, 0.0).kya) / p.LATERAL_STIFFNESS;
  return 0.0;
}
Common load_common(const MagicFormulaParams& p, double fz) { return common(p, {fz, 0.0, 0.0, 0.0, 0.0}); }

}  // namespace

double mf_slip_stiffness(const MagicFormulaParams& p, double fz) {
  return slip_stiffness_at(p, load_common(p, std::max(fz, 0.0)));
}

double mf_cornering_stiffness(const MagicFormulaParams& p, double fz) {
  return pure_y(p, load_common(p, std::max(fz, 0.0)), 0.0).kya;
}

// The peak coefficients floor the load at 1 N, the rest at 0.
double mf_peak_mu_x(const MagicFormulaParams& p, double fz) {
  return peak_mu_x_at(p, load_common(p, std::max(fz, 1.0)));
}

double mf_peak_mu_y(const MagicFormulaParams& p, double fz) { return mu_y(p, load_common(p, std::max(fz, 1.0)), 0.0); }

double mf_relaxation_length_x(const MagicFormulaParams& p, double fz) {
  const Common c = load_common(p, std::max(fz, 0.0));
  return relaxation_length_x_at(p, c, p.PTX1 != 0.0 ? 0.0 : slip_stiffness_at(p, c));
}

double mf_relaxation_length_y(const MagicFormulaParams& p, double fz) {
  return relaxation_length_y_at(p, load_common(p, std::max(fz, 0.0)));
}

MfLoadTerms mf_load_terms(const MagicFormulaParams& p, double fz) {
  const Common c = load_common(p, std::max(fz, 0.0));
  const Common cp = fz >= 1.0 ? c : load_common(p, 1.0);  // the peaks' floor
  MfLoadTerms t;
  t.peak_mu_x = peak_mu_x_at(p, cp);
  t.peak_mu_y = mu_y(p, cp, 0.0);
  t.slip_stiffness = slip_stiffness_at(p, c);
  t.relaxation_length_x = relaxation_length_x_at(p, c, t.slip_stiffness);
  t.relaxation_length_y = relaxation_length_y_at(p, c);
  return t;
}

}  // namespace apex
