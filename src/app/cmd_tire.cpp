// apex tire: the single-tire rig. Forces of a tire file's model (tire TOML or .tir) at one operating point, a CSV
// sweep over slip ratio or slip angle, a combined-slip envelope, or (--info) what the .tir reader made of a file.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "core/error.h"
#include "core/units.h"
#include "io/tire_loader.h"
#include "vehicle/tire.h"

namespace apex {
namespace {

struct TireOptions {
  std::string file, sweep, side = "left";
  double load = 4000.0, slip_ratio = 0.0, slip_angle_deg = 0.0, camber_deg = 0.0, speed_kmh = 60.0;
  double pressure_kPa = 0.0;  // 0 = the file's
  bool combined = false, info = false;
};

// Printed in the model's own sign convention, so a raw coefficient set prints exactly its formula's values:
// Pacejka '89 as the formula (Fy > 0 for slip angle > 0, shared with the report), the Magic Formula in ISO-W as
// the .tir (Fy < 0 for slip angle > 0, as MF-Tyre and MFeval print it). apex's patch frame is ISO-W's (tire.h).
struct Printer {
  const TireModel& m;
  bool right, csv, mf;
  double vx;
  void point(double fz, double kappa, double alpha, double gamma) const {
    const TireForces f = m.forces(TireSlip{fz, kappa, alpha, gamma, right, vx});
    const double s = mf ? 1.0 : -1.0;
    if (csv) {
      std::printf("%.6g,%.6g,%.6g,%.6g,%.6g,%.6g", fz, kappa, units::rad_to_deg(alpha), f.fx, s * f.fy, s * f.mz);
      if (mf) std::printf(",%.6g,%.6g", f.my, f.mx);
      std::printf("\n");
      return;
    }
    std::printf("Fz %.1f N, slip ratio %.4g, slip angle %.4g deg, camber %.4g deg: Fx %.2f N, Fy %.2f N, Mz %.3f N m",
                fz, kappa, units::rad_to_deg(alpha), units::rad_to_deg(gamma), f.fx, s * f.fy, s * f.mz);
    if (mf) std::printf(", My %.3f N m, Mx %.3f N m", f.my, f.mx);
    std::printf("\n");
  }
  void header() const {
    std::printf("fz_N,slip_ratio,slip_angle_deg,fx_N,fy_N,mz_N_m%s\n", mf ? ",my_N_m,mx_N_m" : "");
  }
};

// The .tir's fit ranges that an operating point leaves, as notes: the Magic Formula holds each input at its range's
// end (MF-Tyre's convention), so the forces printed are those of the limit, not of the value asked for.
std::vector<std::string> outside_fit(const TireParams& p, bool right, double fz, double kappa, double alpha,
                                     double gamma) {
  std::vector<std::string> notes;
  if (p.model != TireModelKind::kMagicFormula) return notes;
  const MagicFormulaParams& m = p.mf;
  // What the file sees (MagicFormulaTire's input): slip angle mirrored for the other side, outward camber as ISO-W.
  const double a = (right != m.right_side) ? -alpha : alpha, g = m.right_side ? gamma : -gamma;
  char buf[160];
  const auto check = [&](const char* what, double v, double lo, double hi, double scale, const char* unit) {
    if (!(hi > lo) || (v >= lo && v <= hi)) return;
    std::snprintf(buf, sizeof buf, "%s %g%s is outside the file's fit range [%g, %g]%s: the forces are those at %g%s",
                  what, v * scale, unit, lo * scale, hi * scale, unit, std::clamp(v, lo, hi) * scale, unit);
    notes.emplace_back(buf);
  };
  if (m.FZMAX > 0.0) check("load", fz, 0.0, m.FZMAX, 1.0, " N");
  check("slip ratio", kappa, m.KPUMIN, m.KPUMAX, 1.0, "");
  check("slip angle (the file's side)", a, m.ALPMIN, m.ALPMAX, 180.0 / M_PI, " deg");
  check("inclination (the file's ISO-W)", g, m.CAMMIN, m.CAMMAX, 180.0 / M_PI, " deg");
  return notes;
}

void print_info(const TireParams& p, const TirReport& r) {
  if (p.model != TireModelKind::kMagicFormula) {
    std::printf("model: Pacejka '89 (tire TOML), radius %.4g m, width %.4g m, friction scale %.4g\n", p.radius, p.width,
                p.friction_scale);
    return;
  }
  const MagicFormulaParams& m = p.mf;
  const char* version = m.is_mf52() ? "MF 5.2" : (m.fittyp == 62 ? "MF 6.2 (steady state as 6.1)" : "MF 6.1");
  std::printf("file: %s\nmodel: %s (FITTYP %d), tyre side %s\n", p.tir_file.c_str(), version, m.fittyp,
              m.right_side ? "right" : "left");
  std::printf("size: unloaded radius %.4f m, width %.4f m; vertical stiffness %.0f N/m, damping %.0f N s/m\n",
              m.UNLOADED_RADIUS, m.WIDTH, m.VERTICAL_STIFFNESS, m.VERTICAL_DAMPING);
  std::printf("nominal load FNOMIN %.0f N x LFZO %.4g; pressure %.1f kPa (nominal %.1f kPa)\n", m.FNOMIN, m.LFZO,
              m.INFLPRES / 1000.0, m.NOMPRES / 1000.0);
  const auto tire = make_tire_model(p);
  for (const double k : {1.0, 2.0}) {
    const double fz = k * m.FNOMIN * m.LFZO;
    std::printf(
        "at %.0f N: slip stiffness %.0f N, cornering stiffness %.0f N/rad (%.1f N/deg), peak mu x %.4f, mu y %.4f, "
        "relaxation lengths %.3f m (x), %.3f m (y)\n",
        fz, mf_slip_stiffness(m, fz), mf_cornering_stiffness(m, fz), units::deg_to_rad(mf_cornering_stiffness(m, fz)),
        mf_peak_mu_x(m, fz), mf_peak_mu_y(m, fz), tire->relaxation_length_x(fz), tire->relaxation_length_y(fz));
  }
  std::printf("rolling resistance My / (R0 Fz) at FNOMIN: %.5f at rest, %.5f at LONGVL, %.5f at 200 km/h\n",
              tire->rolling_resistance_moment(m.FNOMIN, 0.0, 0.0) / (m.UNLOADED_RADIUS * m.FNOMIN),
              tire->rolling_resistance_moment(m.FNOMIN, m.LONGVL, 0.0) / (m.UNLOADED_RADIUS * m.FNOMIN),
              tire->rolling_resistance_moment(m.FNOMIN, 200 / 3.6, 0.0) / (m.UNLOADED_RADIUS * m.FNOMIN));
  const auto range = [](double lo, double hi, double scale) {
    char b[64];
    if (hi > lo) std::snprintf(b, sizeof b, "%g to %g", lo * scale, hi * scale);
    else std::snprintf(b, sizeof b, "any");
    return std::string(b);
  };
  std::printf("fit ranges (inputs beyond are held at the limit): load %s N, slip ratio %s, slip angle %s deg, "
              "inclination %s deg, pressure %s kPa\n",
              m.FZMAX > 0.0 ? range(0.0, m.FZMAX, 1.0).c_str() : "any", range(m.KPUMIN, m.KPUMAX, 1.0).c_str(),
              range(m.ALPMIN, m.ALPMAX, 180.0 / M_PI).c_str(), range(m.CAMMIN, m.CAMMAX, 180.0 / M_PI).c_str(),
              range(m.PRESMIN, m.PRESMAX, 1e-3).c_str());
  std::printf("defaulted (not in the file; the format's default): %zu\n", r.defaulted.size());
  for (const auto& d : r.defaulted) std::printf("  %s\n", d.c_str());
  std::printf("ignored (not used by apex): %zu\n", r.ignored.size());
  for (const auto& d : r.ignored) std::printf("  %s\n", d.c_str());
  for (const auto& n : r.notes) std::printf("note: %s\n", n.c_str());
}

int run(const TireOptions& o) {
  TirReport report;
  TireParams p = load_tire(o.file, &report);
  if (o.pressure_kPa > 0.0) {
    if (p.model != TireModelKind::kMagicFormula) {
      throw apex::InputError(apex::Error{"", 0, "--pressure-kPa", "needs a Magic Formula tire (a .tir has pressure terms)"});
    }
    p.mf.INFLPRES = o.pressure_kPa * 1000.0;
    if (p.mf.PRESMAX > p.mf.PRESMIN && (p.mf.INFLPRES < p.mf.PRESMIN || p.mf.INFLPRES > p.mf.PRESMAX)) {
      char range[96];
      std::snprintf(range, sizeof range, "outside the .tir's valid range [%g, %g] kPa", p.mf.PRESMIN / 1000.0,
                    p.mf.PRESMAX / 1000.0);
      throw apex::InputError(apex::Error{"", 0, "--pressure-kPa", range});
    }
  }
  if (o.info) {
    print_info(p, report);
    return 0;
  }
  const auto model = make_tire_model(p);
  const bool mf = p.model == TireModelKind::kMagicFormula;
  const double gamma = units::deg_to_rad(o.camber_deg);
  const Printer pr{*model, o.side == "right", !o.sweep.empty() || o.combined, mf, units::kmh_to_m_per_s(o.speed_kmh)};
  if (o.combined) {
    // The Fx-Fy envelope: slip ratio -1..1 at fixed slip angles.
    pr.header();
    for (const double a : {0.0, 1.0, 2.0, 4.0, 6.0, 8.0, 12.0}) {
      for (int i = -100; i <= 100; ++i) pr.point(o.load, i * 0.01, units::deg_to_rad(a), gamma);
    }
    return 0;
  }
  if (o.sweep.empty()) {
    pr.point(o.load, o.slip_ratio, units::deg_to_rad(o.slip_angle_deg), gamma);
    for (const std::string& n :
         outside_fit(p, pr.right, o.load, o.slip_ratio, units::deg_to_rad(o.slip_angle_deg), gamma))
      std::printf("note: %s\n", n.c_str());
    return 0;
  }
  // A sweep's fixed inputs outside the fit: said on stderr, the CSV stays a table.
  const double swept_kappa = o.sweep == "slip-ratio" ? 0.0 : o.slip_ratio;
  const double swept_alpha = o.sweep == "slip-angle" ? 0.0 : units::deg_to_rad(o.slip_angle_deg);
  for (const std::string& n : outside_fit(p, pr.right, o.load, swept_kappa, swept_alpha, gamma))
    std::fprintf(stderr, "note: %s\n", n.c_str());
  pr.header();
  for (int i = -100; i <= 100; ++i) {
    if (o.sweep == "slip-ratio") pr.point(o.load, i * 0.01, units::deg_to_rad(o.slip_angle_deg), gamma);
    else pr.point(o.load, o.slip_ratio, units::deg_to_rad(i * 0.2), gamma);
  }
  return 0;
}

}  // namespace

Command add_tire_command(CLI::App& app) {
  auto o = std::make_shared<TireOptions>();
  CLI::App* cmd = app.add_subcommand(
      "tire", "single-tire rig: Fx, Fy, Mz (and My, Mx for a .tir) of a tire file at one point, or a CSV sweep; signs "
              "as the model's own formula ('89: Fy > 0 for slip angle > 0; Magic Formula: ISO-W, Fy < 0)");
  cmd->add_option("FILE", o->file, "tire file: tire TOML or .tir tyre property file")->required();
  cmd->add_option("--load-N", o->load, "vertical load [N]")->capture_default_str()->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--slip-ratio", o->slip_ratio, "slip ratio [-]")->capture_default_str()->check(CLI::Range(-10.0, 10.0));
  cmd->add_option("--slip-angle-deg", o->slip_angle_deg, "slip angle [deg]")->capture_default_str()
      ->check(CLI::Range(-90.0, 90.0));
  cmd->add_option("--camber-deg", o->camber_deg, "camber [deg], positive leaning outward")->capture_default_str()
      ->check(CLI::Range(-45.0, 45.0));
  cmd->add_option("--speed-kmh", o->speed_kmh, "forward speed [km/h] (the Magic Formula's rolling resistance)")
      ->capture_default_str()->check(CLI::Range(-500.0, 500.0));
  cmd->add_option("--pressure-kPa", o->pressure_kPa, "inflation pressure [kPa] (Magic Formula; default the file's)")
      ->check(CLI::Range(1.0, 1e4));
  CLI::Option* sweep =
      cmd->add_option("--sweep", o->sweep, "print a CSV curve over slip-ratio (-1..1) or slip-angle (-20..20 deg)")
          ->check(CLI::IsMember({"slip-ratio", "slip-angle"}));
  CLI::Option* combined =
      cmd->add_flag("--combined", o->combined,
                    "print the combined-slip envelope: CSV of slip ratio -1..1 at slip angles 0, 1, 2, 4, 6, 8, 12 deg")
          ->excludes(sweep);
  cmd->add_flag("--info", o->info, "what the file holds: version, size, stiffnesses, peak friction, defaulted keys")
      ->excludes(sweep)->excludes(combined);
  cmd->add_option("--side", o->side, "left, or right (mirrored mounting)")->capture_default_str()
      ->check(CLI::IsMember({"left", "right"}));
  return [o] { return run(*o); };
}

}  // namespace apex
