// apex: one binary, several verbs. Headless verbs link no SDL, GL or OpenAL.
#include <CLI/CLI.hpp>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "app/commands.h"
#include "app/progress.h"
#include "core/error.h"

namespace {

// Every number given on the command line must be finite: CLI11 reads "nan" and "inf" as doubles, and its Range
// checks let NaN through (every comparison with NaN is false). One check here covers every verb's options.
void require_finite_numbers(const CLI::App& app) {
  for (const CLI::Option* opt : app.get_options()) {
    if (opt->count() == 0 || opt->get_type_name().find("FLOAT") == std::string::npos) continue;
    for (const std::string& r : opt->results()) {
      char* end = nullptr;
      const double v = std::strtod(r.c_str(), &end);
      if (end != r.c_str() && !std::isfinite(v))
        throw apex::InputError(apex::Error{"", 0, opt->get_name(), "must be a finite number, got \"" + r + "\""});
    }
  }
  for (const CLI::App* sub : app.get_subcommands()) require_finite_numbers(*sub);
}

}  // namespace

int main(int argc, char** argv) {
  // Line by line even into a pipe or a file (`apex drive | tee`): a lap's line appears when the lap ends.
  std::setvbuf(stdout, nullptr, _IOLBF, 1 << 16);
  // Past a file size limit (ulimit -f) write(2) should fail with EFBIG, which the writers report, rather than the
  // default SIGXFSZ killing the process with a half-written file.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"apex: rigid-body car driving simulator (ODE multibody, Magic Formula and Pacejka '89 tires)"};
  app.require_subcommand(1);
  // A mistake on the command line is one line: CLI11's text without its "Run with --help" line.
  app.failure_message([](const CLI::App*, const CLI::Error& e) { return std::string(e.what()) + "\n"; });
  // --quiet anywhere on the line (`apex validate --quiet`): subcommands pass options they do not know up to here.
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "no progress line on long work (drawn only when stdout is a terminal anyway)");
  app.fallthrough();
  std::map<std::string, apex::Command> commands = {
      {"run", apex::add_run_command(app)},
      {"race", apex::add_race_command(app)},
      {"tire", apex::add_tire_command(app)},
      {"demo", apex::add_demo_command(app)},
      {"bench", apex::add_bench_command(app)},
      {"track", apex::add_track_command(app)},
      {"validate", apex::add_validate_command(app)},
      {"sweep", apex::add_sweep_command(app)},
      {"telemetry", apex::add_telemetry_command(app)},
      {"plot", apex::add_plot_command(app)},
      {"laps", apex::add_laps_command(app)},
      {"replay", apex::add_replay_command(app)},
  };
#ifdef APEX_HAVE_DRIVE
  commands["drive"] = apex::add_drive_command(app);
  commands["calibrate"] = apex::add_calibrate_command(app);
  commands["sound"] = apex::add_sound_command(app);
#endif
  // No command, or a first word that names none: say which there are.
  if (argc == 1 || (argv[1][0] != '-' && commands.count(argv[1]) == 0)) {
    std::string names;
    for (const auto& [name, command] : commands) names += (names.empty() ? "" : ", ") + name;
    if (argc == 1) std::fprintf(stderr, "apex: give a command: %s (apex --help)\n", names.c_str());
    else std::fprintf(stderr, "apex: %s: no such command (the commands: %s; apex --help)\n", argv[1], names.c_str());
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    require_finite_numbers(app);
    apex::Progress::set_quiet(quiet);
    for (auto* sub : app.get_subcommands())
      if (auto it = commands.find(sub->get_name()); it != commands.end()) return it->second();
  } catch (const apex::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const apex::PhysicsEngineError& e) {
    std::fprintf(stderr, "apex: internal error: %s (please report it with the command and files used)\n", e.what());
    return 3;
  }
  return 2;
}
