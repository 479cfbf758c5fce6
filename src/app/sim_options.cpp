#include "app/sim_options.h"

#include <CLI/CLI.hpp>

#include "app/paths.h"
#include "core/error.h"

namespace apex {

void SimOptions::add_to(CLI::App& cmd) {
  car = default_car_path();
  cmd.add_option("--car", car, "car file (TOML)")->capture_default_str();
  cmd.add_option("--hz", hz, "physics step rate [Hz]")->default_str(std::to_string(static_cast<int>(hz)))->check(CLI::Range(1.0, 100000.0));
  cmd.add_option("--substeps", substeps, "ODE steps per physics step")->capture_default_str()->check(CLI::Range(1, 1000));
  cmd.add_option("--solver", solver, "quick:ITERATIONS (ODE QuickStep, PGS) or world (dWorldStep, direct)")
      ->capture_default_str();
}

SimSettings SimOptions::settings() const {
  SimSettings s;
  s.rate_hz = hz;
  s.substeps = substeps;
  s.solver = parse_solver(solver);
  return s;
}

}  // namespace apex
