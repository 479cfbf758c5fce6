// apex tire: the single-tire rig. Forces of a tire file's model at one operating point, or a CSV sweep.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "core/units.h"
#include "io/car_loader.h"
#include "vehicle/tire.h"

namespace apex {
namespace {

struct TireOptions {
  std::string file, sweep, side = "left";
  double load = 4000.0, slip_ratio = 0.0, slip_angle_deg = 0.0, camber_deg = 0.0;
};

// Printed in the formula's own sign convention (shared/reference/pacejka89.md: Fy > 0 for alpha > 0), so a raw set
// with friction scale 1 on the left side prints exactly the formula's values. Internally apex uses ISO 8855,
// where Fy and Mz have the opposite sign (src/core/frame.h).
void print_point(const TireModel& m, double fz, double kappa, double alpha, double gamma, bool right, bool csv) {
  const TireForces f = m.forces(fz, kappa, alpha, gamma, right);
  if (csv) std::printf("%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", fz, kappa, units::rad_to_deg(alpha), f.fx, -f.fy, -f.mz);
  else std::printf("Fz %.1f N, slip ratio %.4g, slip angle %.4g deg, camber %.4g deg: Fx %.2f N, Fy %.2f N, Mz %.3f N m\n",
                   fz, kappa, units::rad_to_deg(alpha), units::rad_to_deg(gamma), f.fx, -f.fy, -f.mz);
}

int run(const TireOptions& o) {
  const TireParams p = load_tire(o.file);
  const auto model = make_tire_model(p);
  const bool right = o.side == "right";
  const double gamma = units::deg_to_rad(o.camber_deg);
  if (o.sweep.empty()) {
    print_point(*model, o.load, o.slip_ratio, units::deg_to_rad(o.slip_angle_deg), gamma, right, false);
    return 0;
  }
  std::printf("fz_N,slip_ratio,slip_angle_deg,fx_N,fy_N,mz_N_m\n");
  for (int i = -100; i <= 100; ++i) {
    if (o.sweep == "slip-ratio") print_point(*model, o.load, i * 0.01, units::deg_to_rad(o.slip_angle_deg), gamma, right, true);
    else print_point(*model, o.load, o.slip_ratio, units::deg_to_rad(i * 0.2), gamma, right, true);
  }
  return 0;
}

}  // namespace

Command add_tire_command(CLI::App& app) {
  auto o = std::make_shared<TireOptions>();
  CLI::App* cmd = app.add_subcommand(
      "tire", "single-tire rig: Fx, Fy, Mz of a tire file (formula sign convention: Fy > 0 for slip angle > 0)");
  cmd->add_option("FILE", o->file, "tire file (TOML)")->required();
  cmd->add_option("--load-N", o->load, "vertical load [N]")->capture_default_str()->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--slip-ratio", o->slip_ratio, "slip ratio [-]")->capture_default_str();
  cmd->add_option("--slip-angle-deg", o->slip_angle_deg, "slip angle [deg]")->capture_default_str();
  cmd->add_option("--camber-deg", o->camber_deg, "camber [deg]")->capture_default_str();
  cmd->add_option("--sweep", o->sweep, "print a CSV curve over slip-ratio (-1..1) or slip-angle (-20..20 deg)")
      ->check(CLI::IsMember({"slip-ratio", "slip-angle"}));
  cmd->add_option("--side", o->side, "left, or right (mirrored mounting)")->capture_default_str()
      ->check(CLI::IsMember({"left", "right"}));
  return [o] { return run(*o); };
}

}  // namespace apex
