#include "io/solver_text.h"

#include "core/error.h"

namespace apex {

SolverSettings parse_solver(const std::string& text, const std::string& key) {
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
    if (s.iterations < 1) throw InputError(Error{"", 0, key, "iterations must be a positive integer"});
  } else {
    throw InputError(Error{"", 0, key, "expected quick:ITERATIONS or world, got \"" + text + "\""});
  }
  return s;
}

}  // namespace apex
