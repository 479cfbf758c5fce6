// The Magic Formula tyre (MF 6.1 / 5.2 from .tir files) on a single-tire rig: the model against closed forms
// computed here from the file's coefficients alone, against numbers published for the public sample tyre, the
// combined-slip envelope, left/right mirroring, [UNITS] conversion, MF 5.2 through the same code, the reader's
// errors and defaults, and transient slip. No ODE involved.
#include <gtest/gtest.h>

#include "error_of.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/units.h"
#include "io/tir_reader.h"
#include "io/tire_loader.h"
#include "vehicle/magic_formula.h"
#include "vehicle/tire.h"

namespace apex {
namespace {

using units::deg_to_rad;

std::string src(const std::string& rel) { return std::string(APEX_SOURCE_DIR) + "/" + rel; }
MagicFormulaParams sample() { return load_tir(src("tests/data/sample_mf61.tir")); }

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
std::string write_temp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("apex_mf_" + name);
  std::ofstream(p) << text;
  return p.string();
}
// Replaces the value of `key` in a .tir text (the whole "KEY = value" up to a comment or the line's end).
std::string set_key(std::string text, const std::string& key, const std::string& value) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex("(^|\n)" + key + "\\s*=\\s*([^$\n]*)"))) return text;
  const auto pos = m.position(2);
  return text.replace(static_cast<size_t>(pos), static_cast<size_t>(m.length(2)), value + " ");
}
using apex::test::error_of;

// Largest |f(x)| on [0, hi] by a scan refined twice around the best point.
double peak_abs(const std::function<double(double)>& f, double hi) {
  double best_x = 0.0, best = 0.0;
  double lo = 0.0, step = hi / 2000.0;
  for (int pass = 0; pass < 3; ++pass) {
    for (double x = lo; x <= lo + 2000.0 * step; x += step) {
      if (std::fabs(f(x)) > best) { best = std::fabs(f(x)); best_x = x; }
    }
    lo = std::max(0.0, best_x - step);
    step /= 1000.0;
  }
  return best;
}

// Closed forms written out from the coefficients, independently of the model code (Pacejka and Besselink 2012,
// 4.E13, 4.E15, 4.E23, 4.E25 at zero camber): slip stiffness BCD of Fx, cornering stiffness of Fy, peak mu.
struct Closed {
  double kxk, kya, mux, muy;
};
Closed closed_form(const MagicFormulaParams& p, double fz) {
  const double fz0 = p.FNOMIN * p.LFZO, dfz = (fz - fz0) / fz0;
  const double dpi = (p.INFLPRES - p.NOMPRES) / p.NOMPRES;
  Closed c;
  c.kxk = fz * (p.PKX1 + p.PKX2 * dfz) * std::exp(p.PKX3 * dfz) * (1 + p.PPX1 * dpi + p.PPX2 * dpi * dpi) * p.LKX;
  c.kya = p.PKY1 * fz0 * (1 + p.PPY1 * dpi) * std::sin(p.PKY4 * std::atan(fz / (p.PKY2 * (1 + p.PPY2 * dpi) * fz0))) *
          p.LKY;
  c.mux = (p.PDX1 + p.PDX2 * dfz) * (1 + p.PPX3 * dpi + p.PPX4 * dpi * dpi) * p.LMUX;
  c.muy = (p.PDY1 + p.PDY2 * dfz) * (1 + p.PPY3 * dpi + p.PPY4 * dpi * dpi) * p.LMUY;
  return c;
}

// The model reproduces the closed forms within 0.5 % at FNOMIN and 2 FNOMIN, for the sample tyre and for both C5
// tyres (resized with LFZO, run at 207 kPa against a 200 kPa nominal, so the pressure terms take part): the slope
// of the pure curves at their zero crossing is the stiffness, the peak of the offset-free part is D = mu Fz, and
// the load sensitivity mu(2 Fz0) / mu(Fz0) follows.
TEST(MagicFormula, StiffnessAndPeakFrictionMatchTheClosedForms) {
  std::vector<std::pair<std::string, MagicFormulaParams>> tyres = {{"sample", sample()}};
  for (const char* w : {"front", "rear"}) {
    tyres.emplace_back(w, load_tire(src(std::string("params/tires/c5_") + w + ".toml")).mf);
  }
  for (const auto& [name, p] : tyres) {
    const double fz0 = p.FNOMIN * p.LFZO;
    double mu_y[2] = {0, 0};
    for (int i = 0; i < 2; ++i) {
      const double fz = (i + 1) * fz0;
      const Closed c = closed_form(p, fz);
      // Fx: zero crossing at kappa = -SHx; Fy: at tan(alpha) = -SHy (shifts from the same coefficients).
      const double dfz = (fz - fz0) / fz0;
      const double shx = (p.PHX1 + p.PHX2 * dfz) * p.LHX;
      const double h = 1e-6;
      const double kxk = (magic_formula_fx0(p, fz, -shx + h, 0) - magic_formula_fx0(p, fz, -shx - h, 0)) / (2 * h);
      EXPECT_NEAR(kxk, c.kxk, 0.005 * std::fabs(c.kxk)) << name << " " << fz;
      const double svx = fz * (p.PVX1 + p.PVX2 * dfz) * p.LVX * p.LMUX;
      EXPECT_NEAR(peak_abs([&](double k) { return magic_formula_fx0(p, fz, k - shx, 0) - svx; }, 1.0), c.mux * fz,
                  0.005 * c.mux * fz)
          << name << " " << fz;
      // Lateral, with the ply-steer and conicity shifts removed so the curve passes through the origin.
      MagicFormulaParams q = p;
      q.PHY1 = q.PHY2 = q.PVY1 = q.PVY2 = 0.0;
      const double kya = (magic_formula_fy0(q, fz, h, 0) - magic_formula_fy0(q, fz, -h, 0)) / (2 * h);
      EXPECT_NEAR(kya, c.kya, 0.005 * std::fabs(c.kya)) << name << " " << fz;
      mu_y[i] = peak_abs([&](double a) { return magic_formula_fy0(q, fz, a, 0); }, 0.5) / fz;
      EXPECT_NEAR(mu_y[i], c.muy, 0.005 * c.muy) << name << " " << fz;
    }
    EXPECT_NEAR(mu_y[1] / mu_y[0], closed_form(p, 2 * fz0).muy / closed_form(p, fz0).muy, 0.005) << name;
  }
}

// Numbers computed for the public sample tyre by independent evaluators (ply-steer and conicity shifts dropped,
// pure slip): cornering stiffness (secant at 0.5 deg), peak lateral friction and its load sensitivity, the
// longitudinal slip stiffness and peak friction. Tolerances cover the evaluators' own rounding and grids.
TEST(MagicFormula, SampleTyreMatchesPublishedEvaluations) {
  MagicFormulaParams p = sample();
  p.PHY1 = p.PHY2 = p.PVY1 = p.PVY2 = p.PHX1 = p.PHX2 = p.PVX1 = p.PVX2 = 0.0;
  const double a05 = deg_to_rad(0.5);
  EXPECT_NEAR(-magic_formula_fy0(p, 2575, a05, 0) / a05, 40107, 0.005 * 40107);
  EXPECT_NEAR(peak_abs([&](double a) { return magic_formula_fy0(p, 2575, a, 0); }, 0.5) / 2575, 0.901, 0.003);
  EXPECT_NEAR(peak_abs([&](double a) { return magic_formula_fy0(p, 1288, a, 0); }, 0.5) / 1288, 0.922, 0.003);
  EXPECT_NEAR(peak_abs([&](double a) { return magic_formula_fy0(p, 5150, a, 0); }, 0.5) / 5150, 0.860, 0.003);
  EXPECT_NEAR(mf_slip_stiffness(p, 2575), 49.6e3, 0.02 * 49.6e3);
  EXPECT_NEAR(peak_abs([&](double k) { return magic_formula_fx0(p, 2575, k, 0); }, 1.0) / 2575, 1.07, 0.005);
  // And the whole-file figures: cornering stiffness at FNOMIN 931 N/deg.
  EXPECT_NEAR(-deg_to_rad(mf_cornering_stiffness(sample(), 4000)), 931, 2);
}

// Combined slip stays inside the pure-slip envelope: over a grid of slip ratio and slip angle, at three loads and
// two cambers, each combined force is at most its pure-slip value at the same slip (the weighting functions Gxa,
// <= 1, but Gyk's shift RHY lets it reach 1 / G(SHyk) at kappa = -SHyk: 2 % here), except for the kappa-induced side force SVyk (RVY1..6), which the formula adds on top by design;
// with those terms removed, |Fy| <= |Fy0| too. The resultant is the fitted tyre's, not an ellipse: it may pass the
// ellipse of the pure peaks by a few percent where both slips are moderate (4.5 % at most for this tyre; 10 % is
// the bound checked), and it reaches that ellipse (the peaks are the tyre's).
TEST(MagicFormula, CombinedSlipStaysInsideThePureSlipEnvelope) {
  TireParams t = load_tire(src("params/tires/c5_front.toml"));
  for (const bool with_svyk : {true, false}) {
    if (!with_svyk) t.mf.RVY1 = t.mf.RVY2 = t.mf.RVY3 = 0.0;
    const auto m = make_tire_model(t);
    for (double fz : {2000.0, 4000.0, 7000.0}) {
      // Gyk = G(kappa + SHyk) / G(SHyk) peaks at kappa = -SHyk at 1 / G(SHyk), smallest G for the largest Byk
      // (RBY1 LYKA): the bound of Fy / Fy0 from the coefficients (4.E60-4.E66).
      const MagicFormulaParams& q = t.mf;
      const double dfz = (fz - q.FNOMIN * q.LFZO) / (q.FNOMIN * q.LFZO), shyk = q.RHY1 + q.RHY2 * dfz;
      const double bx = q.RBY1 * q.LYKA * shyk, eyk = std::min(q.REY1 + q.REY2 * dfz, 1.0);
      const double gyk_max = 1.0 / std::cos(q.RCY1 * std::atan(bx - eyk * (bx - std::atan(bx)))) + 1e-9;
      for (double camber : {0.0, deg_to_rad(-2.0)}) {
        double worst = 0.0;
        for (double k = -1.0; k <= 1.0; k += 0.02) {
          for (double a = -15.0; a <= 15.0; a += 0.5) {
            const TireForces f = m->forces(fz, k, deg_to_rad(a), camber, false);
            worst = std::max(worst, std::hypot(f.fx / m->peak_fx(fz), f.fy / m->peak_fy(fz)));
            EXPECT_LE(std::fabs(f.fx), std::fabs(m->forces(fz, k, 0.0, camber, false).fx) + 1e-6) << fz << " " << k;
            if (!with_svyk) {
              EXPECT_LE(std::fabs(f.fy), gyk_max * std::fabs(m->forces(fz, 0.0, deg_to_rad(a), camber, false).fy))
                  << fz << " " << k << " " << a;
            }
          }
        }
        EXPECT_LT(worst, 1.10) << fz << " " << with_svyk;
        EXPECT_GT(worst, 0.95) << fz;
      }
    }
  }
}

// Left and right: a right-side mounting is the mirror image. Fy_R(alpha) = -Fy_L(-alpha), Mz and Mx alike, Fx
// and My equal, at the same outward camber; the two sides' ply-steer and conicity cancel at zero slip.
TEST(MagicFormula, RightSideIsTheMirrorImage) {
  const auto m = make_tire_model(load_tire(src("params/tires/c5_rear.toml")));
  for (double a : {-6.0, -1.0, 0.0, 2.0, 9.0}) {
    for (double k : {-0.1, 0.0, 0.05}) {
      const TireForces l = m->forces(TireSlip{4000, k, deg_to_rad(a), deg_to_rad(1.5), false, 20.0});
      const TireForces r = m->forces(TireSlip{4000, k, deg_to_rad(-a), deg_to_rad(1.5), true, 20.0});
      EXPECT_NEAR(l.fx, r.fx, 1e-9);
      EXPECT_NEAR(l.fy, -r.fy, 1e-9);
      EXPECT_NEAR(l.mz, -r.mz, 1e-9);
      EXPECT_NEAR(l.mx, -r.mx, 1e-9);
      EXPECT_NEAR(l.my, r.my, 1e-9);
    }
  }
  const double left = m->forces(4000, 0, 0, 0, false).fy, right = m->forces(4000, 0, 0, 0, true).fy;
  EXPECT_GT(std::fabs(left), 5.0);  // the single tyre does pull (PHY1, PVY1)
  EXPECT_NEAR(left + right, 0.0, 1e-9);
  // Outward camber pushes the tyre outward on both sides (camber thrust towards the lean).
  const double thrust_l = m->forces(4000, 0, 0, deg_to_rad(3), false).fy - left;
  const double thrust_r = m->forces(4000, 0, 0, deg_to_rad(3), true).fy - right;
  EXPECT_GT(thrust_l, 50.0);
  EXPECT_LT(thrust_r, -50.0);
  // A file that says TYRESIDE = 'Right' describes the right tyre: mounted right it is used as written.
  MagicFormulaParams p = sample();
  p.right_side = true;
  TireParams tp = load_tire(src("tests/data/sample_mf61.tir"));
  tp.mf = p;
  const auto mr = make_tire_model(tp);
  EXPECT_NEAR(mr->forces(TireSlip{4000, 0.02, 0.05, 0.01, true, 10}).fy,
              magic_formula(p, {4000, 0.02, 0.05, 0.01, 10}).fy, 1e-9);
}

// [UNITS]: the same tyre written in millimetres, kilonewtons and degrees gives the same forces and moments.
TEST(MagicFormula, UnitsSectionConvertsToSi) {
  const MagicFormulaParams si = sample();
  std::string t = read_text(src("tests/data/sample_mf61.tir"));
  t = std::regex_replace(t, std::regex("LENGTH\\s*=\\s*'meter'"), "LENGTH = 'mm'");
  t = std::regex_replace(t, std::regex("FORCE\\s*=\\s*'Newton'"), "FORCE = 'kN'");
  t = std::regex_replace(t, std::regex("ANGLE\\s*=\\s*'radians'"), "ANGLE = 'deg'");
  t = set_key(t, "UNLOADED_RADIUS", "313.5");
  t = set_key(t, "WIDTH", "205");
  t = set_key(t, "RIM_RADIUS", "190.5");
  t = set_key(t, "LONGVL", "16700");            // mm/s
  t = set_key(t, "FNOMIN", "4");                // kN
  t = set_key(t, "VERTICAL_STIFFNESS", "0.209651");  // kN/mm
  t = set_key(t, "INFLPRES", "0.0002");         // kN/mm^2
  t = set_key(t, "NOMPRES", "0.0002");
  t = set_key(t, "PRESMIN", "0.00017");
  t = set_key(t, "PRESMAX", "0.00023");
  t = set_key(t, "FZMIN", "0.1");
  t = set_key(t, "FZMAX", "10");
  t = set_key(t, "ALPMIN", "-28.64788975654116");
  t = set_key(t, "ALPMAX", "28.64788975654116");
  t = set_key(t, "CAMMIN", "-11.459155902616464");
  t = set_key(t, "CAMMAX", "11.459155902616464");
  const MagicFormulaParams mm = load_tir(write_temp("units.tir", t));
  EXPECT_NEAR(mm.UNLOADED_RADIUS, si.UNLOADED_RADIUS, 1e-12);
  EXPECT_NEAR(mm.VERTICAL_STIFFNESS, si.VERTICAL_STIFFNESS, 1e-6);
  EXPECT_NEAR(mm.INFLPRES, si.INFLPRES, 1e-6);
  EXPECT_NEAR(mm.ALPMAX, si.ALPMAX, 1e-12);
  for (double a : {-0.6, -0.1, 0.03, 0.2}) {
    for (double k : {-0.3, 0.0, 0.08}) {
      const MfOutput x = magic_formula(si, {3500, k, a, 0.02, 25}), y = magic_formula(mm, {3500, k, a, 0.02, 25});
      EXPECT_NEAR(x.fx, y.fx, 1e-6 * (1 + std::fabs(x.fx)));
      EXPECT_NEAR(x.fy, y.fy, 1e-6 * (1 + std::fabs(x.fy)));
      EXPECT_NEAR(x.mz, y.mz, 1e-6 * (1 + std::fabs(x.mz)));
      EXPECT_NEAR(x.my, y.my, 1e-6 * (1 + std::fabs(x.my)));
      EXPECT_NEAR(x.mx, y.mx, 1e-6 * (1 + std::fabs(x.mx)));
    }
  }
}

// An MF 5.2 file runs through the same equations with the 6.1-only terms absent: at zero camber and nominal
// pressure the two versions' Fx and Fy equations coincide, so a 5.2 copy of the sample (the 6.1-only lines
// removed) gives the same forces; its camber acts through the 5.2 terms (PHY3 here) instead.
TEST(MagicFormula, Mf52FileUsesTheSameCode) {
  std::string t = read_text(src("tests/data/sample_mf61.tir"));
  t = set_key(t, "FITTYP", "52");
  for (const char* k : {"PKY4", "PKY5", "PKY6", "PKY7", "PEY5", "PPX1", "PPX2", "PPX3", "PPX4", "PPY1", "PPY2", "PPY3",
                        "PPY4", "PPY5", "PPZ1", "PPZ2", "QDZ10", "QDZ11", "RBX3", "RBY4", "INFLPRES", "NOMPRES"}) {
    t = std::regex_replace(t, std::regex(std::string("(^|\n)") + k + "\\s*=[^\n]*"), "$1");
  }
  t = std::regex_replace(t, std::regex("(\nPHY2[^\n]*)"), "$1\nPHY3 = 0.05");
  TirReport report;
  const MagicFormulaParams p52 = load_tir(write_temp("mf52.tir", t), &report);
  MagicFormulaParams p61 = sample();
  p61.PKY4 = 2.0;  // the sample's 2.0005 is a 6.1 refinement the 5.2 copy does not carry
  EXPECT_TRUE(p52.is_mf52());
  EXPECT_EQ(p52.PKY4, 2.0);  // the format's default keeps 5.2's sin(2 atan(...))
  for (double a : {-0.2, -0.05, 0.0, 0.1}) {
    for (double k : {-0.2, 0.0, 0.1}) {
      EXPECT_NEAR(magic_formula(p52, {4500, k, a, 0, 10}).fx, magic_formula(p61, {4500, k, a, 0, 10}).fx, 1e-6);
      EXPECT_NEAR(magic_formula(p52, {4500, k, a, 0, 10}).fy, magic_formula(p61, {4500, k, a, 0, 10}).fy, 1e-6);
    }
  }
  // 5.2 camber: the shift PHY3 gamma moves the curve sideways; near zero slip that changes Fy by Kya PHY3 gamma.
  MagicFormulaParams no_phy3 = p52;
  no_phy3.PHY3 = 0.0;
  const double g = 0.02;
  const double dfy = magic_formula_fy0(p52, 4000, 0, g) - magic_formula_fy0(no_phy3, 4000, 0, g);
  const double expect = mf_cornering_stiffness(p52, 4000) * (1 - p52.PKY3 * g) * 0.05 * g;
  EXPECT_NEAR(dfy, expect, 0.05 * std::fabs(expect));
  const auto listed = [&](const std::string& s) {
    return std::find(report.defaulted.begin(), report.defaulted.end(), s) != report.defaulted.end();
  };
  EXPECT_TRUE(listed("PKY4 = 2"));
  EXPECT_TRUE(listed("PPY1 = 0"));
}

// The reader's contract: bad input is "file:line: SECTION.KEY: message", never a silent value.
TEST(TirReader, ErrorsNameFileLineAndKey) {
  const std::string base = read_text(src("tests/data/sample_mf61.tir"));
  const auto line_of = [&](const std::string& text, const std::string& key) {
    const auto pos = text.find("\n" + key);
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos + 1, '\n'));
  };
  {
    const std::string t = set_key(base, "PDY1", "0.8x");
    const std::string f = write_temp("bad_number.tir", t);
    EXPECT_EQ(error_of([&] { load_tir(f); }),
              f + ":" + std::to_string(line_of(t, "PDY1")) + ": LATERAL_COEFFICIENTS.PDY1: must be a number, got \"0.8x\"");
  }
  {
    const std::string t = std::regex_replace(base, std::regex("\nPDY2"), "\nPDY1 = 0.9\nPDY2");
    const std::string f = write_temp("duplicate.tir", t);
    EXPECT_NE(error_of([&] { load_tir(f); }).find("LATERAL_COEFFICIENTS.PDY1: duplicate key (first at line"),
              std::string::npos);
  }
  {
    const std::string t = std::regex_replace(base, std::regex("\nPDY2"), "\nPDYY2 = 0.1\nPDY2");
    const std::string f = write_temp("typo.tir", t);
    EXPECT_EQ(error_of([&] { load_tir(f); }),
              f + ":" + std::to_string(line_of(t, "PDYY2")) +
                  ": LATERAL_COEFFICIENTS.PDYY2: unknown coefficient (a typo? docs/tires.md lists what apex reads)");
  }
  {
    const std::string t = set_key(base, "FITTYP", "5");
    const std::string f = write_temp("fittyp.tir", t);
    EXPECT_NE(error_of([&] { load_tir(f); }).find(":" + std::to_string(line_of(t, "FITTYP")) +
                                                  ": MODEL.FITTYP: unsupported Magic Formula version 5"),
              std::string::npos);
  }
  {
    const std::string t = std::regex_replace(base, std::regex("\nPCX1[^\n]*"), "");
    const std::string f = write_temp("missing.tir", t);
    EXPECT_EQ(error_of([&] { load_tir(f); }), f + ": PCX1: missing (apex needs it: docs/tires.md)");
  }
  {
    const std::string t = std::regex_replace(base, std::regex("'meter'"), "'furlong'");
    const std::string f = write_temp("unit.tir", t);
    EXPECT_NE(error_of([&] { load_tir(f); }).find("UNITS.LENGTH: unknown unit 'furlong'"), std::string::npos);
  }
  {
    const std::string t = set_key(base, "FNOMIN", "-4000");
    const std::string f = write_temp("fnomin.tir", t);
    EXPECT_NE(error_of([&] { load_tir(f); }).find(": VERTICAL.FNOMIN: must be > 0"), std::string::npos);
  }
  // A scaling factor apex does not know is another tool's (MF-Swift has more) and is listed, unless it is one edit
  // from one apex reads that the file leaves out: LMUYY for LMUY would leave the lateral friction at 1 silently.
  {
    std::string t = std::regex_replace(base, std::regex("\nLMUY( +=)"), "\nLMUYY$1");
    const std::string f = write_temp("scaling_typo.tir", t);
    ASSERT_GT(line_of(t, "LMUYY"), 0);
    EXPECT_EQ(error_of([&] { load_tir(f); }),
              f + ":" + std::to_string(line_of(t, "LMUYY")) +
                  ": SCALING_COEFFICIENTS.LMUYY: unknown scaling factor; LMUY, which this file does not give, is one "
                  "apex reads (a typo? it would stay 1)");
    t = std::regex_replace(base, std::regex("\nLMUY( +=)"), "\nLCZ = 1.0\nLMUY$1");  // MF-Swift's, beside LCX
    TirReport r;
    EXPECT_NO_THROW(load_tir(write_temp("swift.tir", t), &r));
    EXPECT_NE(std::find(r.ignored.begin(), r.ignored.end(), "SCALING_COEFFICIENTS.LCZ"), r.ignored.end());
  }
  // Numbers in other units than [UNITS] declares: a radius in metres read as millimetres is a 0.3 mm tyre, a slip
  // range in radians read as degrees half a degree wide; both are refused with the unit they were read in.
  {
    const std::string t = std::regex_replace(base, std::regex("LENGTH\\s*=\\s*'meter'"), "LENGTH = 'mm'");
    const std::string f = write_temp("mm_on_metres.tir", t);
    EXPECT_EQ(error_of([&] { load_tir(f); }),
              f + ":" + std::to_string(line_of(t, "UNLOADED_RADIUS")) +
                  ": DIMENSION.UNLOADED_RADIUS: is 0.0003135 m (read with [UNITS] LENGTH = 'mm'): must be in [0.1, 2] m "
                  "(a road vehicle's tyre)");
  }
  {
    const std::string t = std::regex_replace(base, std::regex("ANGLE\\s*=\\s*'radians'"), "ANGLE = 'degree'");
    const std::string f = write_temp("deg_on_radians.tir", t);
    EXPECT_NE(error_of([&] { load_tir(f); })
                  .find(": SLIP_ANGLE_RANGE.ALPMAX: the slip-angle range [-0.00872665, 0.00872665] rad (read with "
                        "[UNITS] ANGLE = 'degree') spans less than 2 deg"),
              std::string::npos);
  }
  for (const auto& [key, value] : {std::pair{"FNOMIN", "4"}, {"VERTICAL_STIFFNESS", "209"}, {"LONGVL", "0.0167"},
                                   {"INFLPRES", "220"}}) {
    const std::string f = write_temp("range.tir", set_key(base, key, value));
    EXPECT_NE(error_of([&] { load_tir(f); }).find(std::string(key) + ": is " + value), std::string::npos) << key;
  }
  // A misspelt section would be skipped whole, its coefficients left at their defaults (no rolling resistance).
  {
    const std::string t = std::regex_replace(base, std::regex("\\[ROLLING_COEFFICIENTS\\]"), "[ROLLING_COEFFICIENT]");
    const std::string f = write_temp("section_typo.tir", t);
    EXPECT_EQ(error_of([&] { load_tir(f); }),
              f + ":" + std::to_string(line_of(t, "[ROLLING_COEFFICIENT]")) +
                  ": [ROLLING_COEFFICIENT]: unknown section: a typo of [ROLLING_COEFFICIENTS]?");
  }
  // Sections of other tools are read past and listed, not refused: a contact-patch section with odd keys.
  {
    const std::string t = base + "\n[CONTACT_PATCH]\nQ_RA1 = 0.5\n[SHAPE]\n{radial width}\n 1.0 0.0\n";
    TirReport r;
    EXPECT_NO_THROW(load_tir(write_temp("extra.tir", t), &r));
    EXPECT_NE(std::find(r.ignored.begin(), r.ignored.end(), "[CONTACT_PATCH]"), r.ignored.end());
    EXPECT_NE(std::find(r.ignored.begin(), r.ignored.end(), "[SHAPE]"), r.ignored.end());
  }
}

// Rolling resistance: the file's My with its speed terms (the C5's top speed depends on it), opposing the spin,
// proportional to the polynomial of 4.E70 written out here.
TEST(MagicFormula, RollingResistanceMomentIsTheFilesSpeedDependentMy) {
  const MagicFormulaParams p = sample();
  for (double v : {0.0, 16.7, 40.0, 75.0}) {
    const double vr = v / p.LONGVL;
    const double expect = p.UNLOADED_RADIUS * p.FNOMIN *
                          (p.QSY1 + p.QSY3 * vr + p.QSY4 * vr * vr * vr * vr) * std::pow(3000.0 / p.FNOMIN, p.QSY7);
    EXPECT_NEAR(mf_rolling_moment(p, 3000, v, 0.0), -expect, 1e-9 * expect) << v;
  }
  EXPECT_GT(mf_rolling_moment(p, 3000, -10, 0.0), 0.0);  // reversing: the moment turns with the spin
}

// Transient slip: a step in slip angle at constant speed builds up over the relaxation length,
// alpha' = alpha (1 - exp(-x / sigma)), the same at 60 Hz and 1 kHz: the lag is the tyre's, not the step's.
TEST(MagicFormula, SlipAngleRelaxesOverTheRelaxationLength) {
  const TireParams t = load_tire(src("params/tires/c5_front.toml"));
  const auto m = make_tire_model(t);
  const double fz = 3500, v = 20.0, sigma = m->relaxation_length_y(fz);
  ASSERT_GT(sigma, 0.2);
  ASSERT_LT(sigma, 1.0);
  const double alpha = deg_to_rad(2.0);
  for (double hz : {60.0, 1000.0}) {
    PatchKinematics k;
    k.fz = fz;
    k.vx = v;
    k.vy = v * std::tan(alpha);
    k.corner_mass = fz / 9.81;
    k.dt = 1.0 / hz;
    set_relaxation(*m, TireState{}, k);
    TireState s;
    double x = 0.0, at_sigma = 0.0;
    while (x < 3.0 * sigma) {
      const TireOutput o = tire_patch_forces(*m, s, k, v / t.radius);
      s = o.next;
      x += v * k.dt;
      if (x <= sigma + 1e-9) at_sigma = o.slip_angle;
    }
    // At the last step before sigma the exact response is 1 - exp(-x/sigma) for that x.
    const double x_sigma = std::floor(sigma / (v * k.dt) + 1e-9) * v * k.dt;
    EXPECT_NEAR(at_sigma / std::atan(std::tan(alpha)), 1.0 - std::exp(-x_sigma / sigma), 1e-3) << hz;
    EXPECT_NEAR(s.slip_angle, alpha, 0.06 * alpha) << hz;  // three lengths on: within 5 % of the kinematic slip
  }
}

// Transient slip, longitudinal: a small step in slip ratio (linear range) at constant speed builds up over the
// relaxation length sigma_kappa, kappa' = kappa (1 - exp(-x / sigma)), the same at 60 Hz and 1 kHz. Past the
// peak the patch slides and the force is the steady state's at once (the tangent relaxation length is 0): a
// sliding tire does not keep its force for metres after the wheel spin changed.
TEST(MagicFormula, SlipRatioRelaxesOverTheTangentRelaxationLength) {
  const TireParams t = load_tire(src("params/tires/c5_rear.toml"));
  const auto m = make_tire_model(t);
  const double fz = 3500, v = 20.0, sigma = m->relaxation_length_x(fz);
  ASSERT_GT(sigma, 0.2);
  ASSERT_LT(sigma, 1.5);
  const double kappa = 0.002;
  for (double hz : {60.0, 1000.0}) {
    PatchKinematics k;
    k.fz = fz;
    k.vx = v;
    k.corner_mass = fz / 9.81;
    k.dt = 1.0 / hz;
    TireState s;
    double x = 0.0, at_sigma = 0.0;
    while (x < 3.0 * sigma) {
      set_relaxation(*m, s, k);
      const TireOutput o = tire_patch_forces(*m, s, k, v * (1.0 + kappa) / t.radius);
      s = o.next;
      x += v * k.dt;
      if (x <= sigma + 1e-9) at_sigma = o.slip_ratio;
    }
    const double x_sigma = std::floor(sigma / (v * k.dt) + 1e-9) * v * k.dt;
    EXPECT_NEAR(at_sigma / kappa, 1.0 - std::exp(-x_sigma / sigma), 0.01) << hz;
    EXPECT_NEAR(s.slip_ratio, kappa, 0.06 * kappa) << hz;
    // Sliding (slip ratio 0.5, far past the peak near 0.1): a new spin gives the steady-state slip in one step.
    s.slip_ratio = 0.5;
    set_relaxation(*m, s, k);
    const TireOutput o = tire_patch_forces(*m, s, k, v * 1.4 / t.radius);
    EXPECT_NEAR(o.slip_ratio, 0.4, 1e-9) << hz;
  }
}

}  // namespace
}  // namespace apex

namespace apex {
namespace {

// The wheel-spin solve's split evaluation (mf_fx_curve once a step, mf_fx per trial slip) is the combined-slip
// model's Fx to the last bit, over slip, slip angle, load, camber, speed and both C5 tyres, with the slip-speed
// friction decay (LMUV) and the fit's slip limits in play; its derivative matches central differences (step
// 1e-6: truncation and rounding below 1e-6 relative of the slip stiffness).
TEST(MagicFormula, SplitLongitudinalForceEqualsTheFullModelAndItsSlope) {
  std::vector<MagicFormulaParams> tyres = {sample(), load_tir(src("params/tires/c5_front.tir")),
                                           load_tir(src("params/tires/c5_rear.tir"))};
  MagicFormulaParams lmuv = tyres[1];
  lmuv.LMUV = 0.3;
  tyres.push_back(lmuv);
  MagicFormulaParams wide = tyres[2];
  wide.KPUMIN = wide.KPUMAX = 0.0;  // no slip limit
  tyres.push_back(wide);
  for (const MagicFormulaParams& p : tyres)
    for (double fz : {0.0, 800.0, 3500.0, 7000.0, 12000.0})
      for (double alpha : {-0.3, -0.02, 0.0, 0.07, 0.6})
        for (double gamma : {-0.05, 0.0, 0.03})
          for (double vx : {-5.0, 0.0, 25.0}) {
            const MfFxCurve curve = mf_fx_curve(p, {fz, 0.0, alpha, gamma, vx});
            for (double kappa : {-1.5, -0.3, -0.02, 0.0, 1e-4, 0.05, 0.12, 0.4, 2.0}) {
              double slope = 0.0;
              const double fx = magic_formula(p, {fz, kappa, alpha, gamma, vx}).fx;
              ASSERT_EQ(mf_fx(curve, kappa), fx) << "fz " << fz << " alpha " << alpha << " kappa " << kappa;
              ASSERT_EQ(mf_fx(curve, kappa, &slope), fx);
              const double h = 1e-6;
              const double fd = (magic_formula(p, {fz, kappa + h, alpha, gamma, vx}).fx -
                                 magic_formula(p, {fz, kappa - h, alpha, gamma, vx}).fx) / (2.0 * h);
              const bool at_limit = p.KPUMAX > p.KPUMIN && (kappa < p.KPUMIN || kappa > p.KPUMAX);
              EXPECT_NEAR(slope, at_limit ? 0.0 : fd, 1e-6 * (std::fabs(mf_slip_stiffness(p, fz)) + 1.0))
                  << "fz " << fz << " alpha " << alpha << " gamma " << gamma << " kappa " << kappa;
            }
          }
}

}  // namespace
// Contract: mf_load_terms gives, for every load, each of the load-only functions' values bit for bit (it only
// shares their load terms), including below the peaks' 1 N floor and at no load; for the C5 tyres (6.1, PTX form)
// and the sample 6.1 file (Kxk / LONGITUDINAL_STIFFNESS form where it has no PTX).
TEST(MagicFormula, LoadTermsAreEachFunctionsValue) {
  std::vector<MagicFormulaParams> tyres = {sample(), load_tire(src("params/tires/c5_front.toml")).mf,
                                           load_tire(src("params/tires/c5_rear.toml")).mf};
  for (const MagicFormulaParams& p : tyres) {
    for (double fz : {0.0, 0.5, 1.0, 250.0, 2000.0, 4000.0, 6500.0, 12000.0}) {
      const MfLoadTerms t = mf_load_terms(p, fz);
      EXPECT_EQ(t.peak_mu_x, mf_peak_mu_x(p, fz)) << fz;
      EXPECT_EQ(t.peak_mu_y, mf_peak_mu_y(p, fz)) << fz;
      EXPECT_EQ(t.slip_stiffness, mf_slip_stiffness(p, fz)) << fz;
      EXPECT_EQ(t.relaxation_length_x, mf_relaxation_length_x(p, fz)) << fz;
      EXPECT_EQ(t.relaxation_length_y, mf_relaxation_length_y(p, fz)) << fz;
    }
  }
}

}  // namespace apex
