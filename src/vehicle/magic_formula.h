// The Magic Formula tyre model, MF 6.1 steady state (Pacejka and Besselink, "Tire and Vehicle Dynamics", 3rd ed.,
// 2012, sec. 4.3.2; inflation pressure after Besselink, Schmeitz and Pacejka 2010), with MF 5.2 / PAC2002 files
// evaluated by the same equations (their 6.1-only terms are zero; the few 5.2 forms that differ are switched on
// `fittyp`). docs/tires.md lists the equations used and the choices where published variants differ.
//
// Axes and signs: ISO-W (TYDEX W) at the contact patch, as in the tyre property file: x forward along the wheel
// plane, y left, z up; slip angle alpha = atan(Vsy / |Vx|) (a patch sliding left has alpha > 0 and, for a normal
// tyre, Fy < 0); camber gamma > 0 when the top of the wheel leans to -y. Forces as the road applies them to the
// tyre. The coefficients are those of the file's own tyre side (TYRESIDE); mirroring for the other side is done by
// the vehicle tire (vehicle/tire.h). SI units throughout: the .tir reader converts once at load.
#pragma once
#include <string>

namespace apex {

// Every coefficient the reader knows, with the format's default where it defines one (scaling factors 1, PKY4 2
// so that a 5.2 file keeps its sin(2 atan(...)) cornering stiffness, QSY7 1 so that the 6.1 rolling moment scales
// with load when a file does not say). X(name, default, dimension); dimension names the unit the [UNITS] section
// converts (kNone for the dimensionless Magic Formula coefficients).
#define APEX_MF_SCALING(X)                                                                                        \
  X(LFZO, 1, kNone) X(LCX, 1, kNone) X(LMUX, 1, kNone) X(LEX, 1, kNone) X(LKX, 1, kNone) X(LHX, 1, kNone)         \
  X(LVX, 1, kNone) X(LCY, 1, kNone) X(LMUY, 1, kNone) X(LEY, 1, kNone) X(LKY, 1, kNone) X(LKYC, 1, kNone)         \
  X(LKZC, 1, kNone) X(LHY, 1, kNone) X(LVY, 1, kNone) X(LTR, 1, kNone) X(LRES, 1, kNone) X(LXAL, 1, kNone)        \
  X(LYKA, 1, kNone) X(LVYKA, 1, kNone) X(LS, 1, kNone) X(LMX, 1, kNone) X(LVMX, 1, kNone) X(LMY, 1, kNone)        \
  X(LMUV, 0, kNone) X(LSGKP, 1, kNone) X(LSGAL, 1, kNone) X(LGAX, 1, kNone) X(LGAY, 1, kNone)    \
  X(LGAZ, 1, kNone) X(LGYR, 1, kNone) X(LMP, 1, kNone)

#define APEX_MF_LONGITUDINAL(X)                                                                                   \
  X(PCX1, 0, kNone) X(PDX1, 0, kNone) X(PDX2, 0, kNone) X(PDX3, 0, kNone) X(PEX1, 0, kNone) X(PEX2, 0, kNone)     \
  X(PEX3, 0, kNone) X(PEX4, 0, kNone) X(PKX1, 0, kNone) X(PKX2, 0, kNone) X(PKX3, 0, kNone) X(PHX1, 0, kNone)     \
  X(PHX2, 0, kNone) X(PVX1, 0, kNone) X(PVX2, 0, kNone) X(PPX1, 0, kNone) X(PPX2, 0, kNone) X(PPX3, 0, kNone)     \
  X(PPX4, 0, kNone) X(RBX1, 0, kNone) X(RBX2, 0, kNone) X(RBX3, 0, kNone) X(RCX1, 0, kNone) X(REX1, 0, kNone)     \
  X(REX2, 0, kNone) X(RHX1, 0, kNone) X(PTX1, 0, kNone) X(PTX2, 0, kNone) X(PTX3, 0, kNone)

#define APEX_MF_LATERAL(X)                                                                                        \
  X(PCY1, 0, kNone) X(PDY1, 0, kNone) X(PDY2, 0, kNone) X(PDY3, 0, kNone) X(PEY1, 0, kNone) X(PEY2, 0, kNone)     \
  X(PEY3, 0, kNone) X(PEY4, 0, kNone) X(PEY5, 0, kNone) X(PKY1, 0, kNone) X(PKY2, 0, kNone) X(PKY3, 0, kNone)     \
  X(PKY4, 2, kNone) X(PKY5, 0, kNone) X(PKY6, 0, kNone) X(PKY7, 0, kNone) X(PHY1, 0, kNone) X(PHY2, 0, kNone)     \
  X(PHY3, 0, kNone) X(PVY1, 0, kNone) X(PVY2, 0, kNone) X(PVY3, 0, kNone) X(PVY4, 0, kNone) X(PPY1, 0, kNone)     \
  X(PPY2, 0, kNone) X(PPY3, 0, kNone) X(PPY4, 0, kNone) X(PPY5, 0, kNone) X(RBY1, 0, kNone) X(RBY2, 0, kNone)     \
  X(RBY3, 0, kNone) X(RBY4, 0, kNone) X(RCY1, 0, kNone) X(REY1, 0, kNone) X(REY2, 0, kNone) X(RHY1, 0, kNone)     \
  X(RHY2, 0, kNone) X(RVY1, 0, kNone) X(RVY2, 0, kNone) X(RVY3, 0, kNone) X(RVY4, 0, kNone) X(RVY5, 0, kNone)     \
  X(RVY6, 0, kNone) X(PTY1, 0, kNone) X(PTY2, 0, kNone)

#define APEX_MF_ALIGNING(X)                                                                                       \
  X(QBZ1, 0, kNone) X(QBZ2, 0, kNone) X(QBZ3, 0, kNone) X(QBZ4, 0, kNone) X(QBZ5, 0, kNone) X(QBZ6, 0, kNone)     \
  X(QBZ9, 0, kNone) X(QBZ10, 0, kNone) X(QCZ1, 0, kNone) X(QDZ1, 0, kNone) X(QDZ2, 0, kNone) X(QDZ3, 0, kNone)    \
  X(QDZ4, 0, kNone) X(QDZ6, 0, kNone) X(QDZ7, 0, kNone) X(QDZ8, 0, kNone) X(QDZ9, 0, kNone) X(QDZ10, 0, kNone)    \
  X(QDZ11, 0, kNone) X(QEZ1, 0, kNone) X(QEZ2, 0, kNone) X(QEZ3, 0, kNone) X(QEZ4, 0, kNone) X(QEZ5, 0, kNone)    \
  X(QHZ1, 0, kNone) X(QHZ2, 0, kNone) X(QHZ3, 0, kNone) X(QHZ4, 0, kNone) X(SSZ1, 0, kNone) X(SSZ2, 0, kNone)     \
  X(SSZ3, 0, kNone) X(SSZ4, 0, kNone) X(PPZ1, 0, kNone) X(PPZ2, 0, kNone) X(QTZ1, 0, kNone) X(MBELT, 0, kMass)

#define APEX_MF_OVERTURNING(X)                                                                                    \
  X(QSX1, 0, kNone) X(QSX2, 0, kNone) X(QSX3, 0, kNone) X(QSX4, 0, kNone) X(QSX5, 0, kNone) X(QSX6, 0, kNone)     \
  X(QSX7, 0, kNone) X(QSX8, 0, kNone) X(QSX9, 0, kNone) X(QSX10, 0, kNone) X(QSX11, 0, kNone) X(QSX12, 0, kNone)  \
  X(QSX13, 0, kNone) X(QSX14, 0, kNone) X(PPMX1, 0, kNone)

#define APEX_MF_ROLLING(X)                                                                                        \
  X(QSY1, 0, kNone) X(QSY2, 0, kNone) X(QSY3, 0, kNone) X(QSY4, 0, kNone) X(QSY5, 0, kNone) X(QSY6, 0, kNone)     \
  X(QSY7, 1, kNone) X(QSY8, 0, kNone)

/// Unit a dimensional parameter is given in, converted by the [UNITS] section at load.
enum class MfDimension { kNone, kLength, kForce, kAngle, kMass, kSpeed, kStiffness, kDamping, kPressure, kInertia };

struct MagicFormulaParams {
  // [MODEL]
  int fittyp = 61;                 ///< 6 / 21 / 52 (MF 5.2, PAC2002), 61, 62 (MF 6.1 equations)
  bool right_side = false;         ///< TYRESIDE = 'Right': the coefficients describe a right-side tyre
  double LONGVL = 16.7;            ///< [m/s] reference speed of the rolling moment
  double VXLOW = 1.0;              ///< [m/s] (informational; apex's low-speed treatment is vehicle/tire.h)
  // [DIMENSION], [VERTICAL], [INERTIA], [OPERATING_CONDITIONS], [STRUCTURAL]
  double UNLOADED_RADIUS = 0.0;    ///< [m]
  double WIDTH = 0.0;              ///< [m]
  double ASPECT_RATIO = 0.0;       ///< [-]
  double RIM_RADIUS = 0.0;         ///< [m]
  double RIM_WIDTH = 0.0;          ///< [m]
  double FNOMIN = 0.0;             ///< [N] nominal load Fz0
  double VERTICAL_STIFFNESS = 0.0; ///< [N/m]
  double VERTICAL_DAMPING = 0.0;   ///< [N s/m]
  double MASS = 0.0;               ///< [kg] tyre
  double IYY = 0.0;                ///< [kg m^2] tyre, about the spin axis
  double NOMPRES = 0.0;            ///< [Pa] nominal pressure of the pressure terms (0: pressure terms off)
  double INFLPRES = 0.0;           ///< [Pa] inflation pressure the model runs at (the file's, or overridden)
  double LONGITUDINAL_STIFFNESS = 0.0;  ///< [N/m] carcass, for the 6.1 relaxation length Kxk / Cx
  double LATERAL_STIFFNESS = 0.0;       ///< [N/m] carcass, for Kya / Cy
  // Valid ranges of the fit; inputs are clamped to them as MF-Tyre does (0 / 0 = no limit given).
  double FZMIN = 0.0, FZMAX = 0.0;      ///< [N]
  double KPUMIN = 0.0, KPUMAX = 0.0;    ///< [-]
  double ALPMIN = 0.0, ALPMAX = 0.0;    ///< [rad]
  double CAMMIN = 0.0, CAMMAX = 0.0;    ///< [rad]
  double PRESMIN = 0.0, PRESMAX = 0.0;  ///< [Pa]

#define APEX_MF_MEMBER(name, def, dim) double name = def;
  APEX_MF_SCALING(APEX_MF_MEMBER)
  APEX_MF_LONGITUDINAL(APEX_MF_MEMBER)
  APEX_MF_LATERAL(APEX_MF_MEMBER)
  APEX_MF_ALIGNING(APEX_MF_MEMBER)
  APEX_MF_OVERTURNING(APEX_MF_MEMBER)
  APEX_MF_ROLLING(APEX_MF_MEMBER)
#undef APEX_MF_MEMBER

  bool is_mf52() const { return fittyp != 61 && fittyp != 62; }
};

/// Operating point, ISO-W, in the file's tyre side.
struct MfInput {
  double fz = 0.0;        ///< [N] normal load (>= 0)
  double kappa = 0.0;     ///< [-] longitudinal slip
  double alpha = 0.0;     ///< [rad] slip angle
  double gamma = 0.0;     ///< [rad] inclination
  double vx = 0.0;        ///< [m/s] forward speed of the wheel centre (rolling moment, LMUV)
};

struct MfOutput {
  double fx = 0.0, fy = 0.0;          ///< [N]
  double mx = 0.0, my = 0.0, mz = 0.0;  ///< [N m] overturning, rolling resistance, aligning
};

/// What to compute: the wheel-spin solve needs Fx alone, many times a step.
enum class MfOutputs { kAll, kFxOnly };

/// Fx of the combined-slip model as a function of the longitudinal slip alone, at one load, slip angle,
/// inclination, speed and pressure (the wheel-spin solve's many trials): mf_fx_curve computes once what does not
/// depend on kappa (load, camber and pressure terms, slip stiffness, curvatures, the slip angle's weighting
/// coefficients); mf_fx then gives magic_formula(p, in with that kappa).fx bit for bit, and its exact derivative.
struct MfFxCurve {
  bool zero = true;                  ///< no load: Fx = 0 whatever the slip
  double kpu_min = 0.0, kpu_max = 0.0;  ///< [-] the fit's slip range (equal: no limit)
  double fz = 0.0;                   ///< [N] load, limited to the fit's range
  double lmuv = 0.0, lmux0 = 0.0, v0 = 1.0, speed = 0.0, alpha_s = 0.0;  ///< LMUV's slip-speed terms (LMUV != 0)
  double mux0 = 0.0;                 ///< [-] peak friction coefficient before lambda*_mu
  double mux = 0.0, Dx = 0.0, Bx = 0.0, SVx = 0.0;  ///< [-], [N], [-], [N] at lambda*_mu of zero slip speed
  double Cx = 0.0, Kxk = 0.0, SHx = 0.0, sv0 = 0.0; ///< [-], [N], [-], [N]
  double ex[3] = {0.0, 0.0, 0.0};    ///< [-] curvature Ex for sgn(kappa + SHx) = -1, 0, +1
  double bxa0 = 0.0, rbx2 = 0.0, lxal = 0.0, Cxa = 0.0, Exa = 0.0;  ///< weighting G_xa's coefficients
  double xa1 = 0.0, xa2 = 0.0;       ///< [-] G_xa's arguments alpha* + SHxa and SHxa
};
/// The curve at in's load, slip angle, inclination and speed (in.kappa is not used).
MfFxCurve mf_fx_curve(const MagicFormulaParams& p, const MfInput& in);
/// magic_formula(p, in with slip kappa).fx [N] bit for bit; *dfx_dkappa [N] its derivative (0 where kappa is
/// outside the fit's range and held at its limit).
double mf_fx(const MfFxCurve& c, double kappa, double* dfx_dkappa = nullptr);

/// Combined-slip steady-state forces and moments (4.E1-4.E78). Pure function of its inputs.
MfOutput magic_formula(const MagicFormulaParams& p, const MfInput& in, MfOutputs what = MfOutputs::kAll);
/// Rolling resistance moment My [N m] alone (what the wheel-spin solve needs), with Fx [N] for its QSY2 term:
/// negative while rolling forward (it opposes the spin).
double mf_rolling_moment(const MagicFormulaParams& p, double fz, double vx, double gamma, double fx = 0.0);
/// Pure-slip forces (no combined-slip weighting): Fx0(kappa), Fy0(alpha) at the given camber.
double magic_formula_fx0(const MagicFormulaParams& p, double fz, double kappa, double gamma);
double magic_formula_fy0(const MagicFormulaParams& p, double fz, double alpha, double gamma);

/// Closed forms from the coefficients alone, for checks and diagnostics (pressure included, camber zero):
/// slip stiffness Kxk [N], cornering stiffness Kya [N/rad] (negative in ISO-W for a normal tyre), and the peak
/// friction coefficients Dx / Fz, Dy / Fz [-] at load fz [N].
double mf_slip_stiffness(const MagicFormulaParams& p, double fz);
double mf_cornering_stiffness(const MagicFormulaParams& p, double fz);
double mf_peak_mu_x(const MagicFormulaParams& p, double fz);
double mf_peak_mu_y(const MagicFormulaParams& p, double fz);
/// Relaxation lengths [m] at load fz (5.2 form from PTX/PTY when the file has them, else 6.1's Kxk / Cx and
/// Kya / Cy from the carcass stiffnesses; 0 when the file gives neither: no transient slip).
double mf_relaxation_length_x(const MagicFormulaParams& p, double fz);
double mf_relaxation_length_y(const MagicFormulaParams& p, double fz);

/// The load-only quantities a step needs of a tire, together: each bit for bit what the function of its name gives,
/// from one set of shared load terms (the tire's transient slip asks for all of them every step).
struct MfLoadTerms {
  double peak_mu_x = 0.0, peak_mu_y = 0.0;  ///< [-] mf_peak_mu_x, mf_peak_mu_y
  double slip_stiffness = 0.0;               ///< [N] mf_slip_stiffness
  double relaxation_length_x = 0.0;          ///< [m] mf_relaxation_length_x
  double relaxation_length_y = 0.0;          ///< [m] mf_relaxation_length_y
};
MfLoadTerms mf_load_terms(const MagicFormulaParams& p, double fz);

}  // namespace apex
