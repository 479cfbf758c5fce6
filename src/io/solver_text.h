// The solver as text: "quick:ITERATIONS" (ODE QuickStep) or "world" (dWorldStep), shared by the command line
// (--solver) and scenario files ([sim] solver).
#pragma once
#include <string>

#include "physics/world.h"

namespace apex {

/// Throws InputError naming `key` (an option or a file key; file and line are the caller's to add).
SolverSettings parse_solver(const std::string& text, const std::string& key = "--solver");

}  // namespace apex
