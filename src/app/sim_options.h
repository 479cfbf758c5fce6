// Options every simulating verb shares: car file, step rate, substeps, solver.
#pragma once
#include <string>

#include "io/solver_text.h"  // parse_solver
#include "sim/simulation.h"

namespace CLI {
class App;
}

namespace apex {

struct SimOptions {
  std::string car;
  double hz = 250.0;
  int substeps = 1;
  std::string solver = "world";

  void add_to(CLI::App& cmd);
  /// Parsed settings; throws InputError for a bad --solver.
  SimSettings settings() const;
};

}  // namespace apex
