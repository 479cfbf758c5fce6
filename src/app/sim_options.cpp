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

SolverSettings parse_solver(const std::string& text, const std::string& option) {
  SolverSettings s;
  if (text == "world") {
    s.solver = Solver::kWorldStep;
  } else if (text.rfind("quick:", 0) == 0) {
    s.solver = Solver::kQuickStep;
    try {
      s.iterations = std::stoi(text.substr(6));
    } catch (...) {
      s.iterations = 0;
    }
    if (s.iterations < 1) throw InputError(Error{"", 0, option, "iterations must be a positive integer"});
  } else {
    throw InputError(Error{"", 0, option, "expected quick:ITERATIONS or world, got \"" + text + "\""});
  }
  return s;
}

SimSettings SimOptions::settings() const {
  SimSettings s;
  s.rate_hz = hz;
  s.substeps = substeps;
  s.solver = parse_solver(solver);
  return s;
}

}  // namespace apex
