// apex bench: cost of a step (placeholder replaced below when the bare-ODE baseline lands).
#include <CLI/CLI.hpp>

#include "app/commands.h"

namespace apex {
Command add_bench_command(CLI::App& app) {
  app.add_subcommand("bench", "benchmarks");
  return [] { return 0; };
}
}  // namespace apex
