// apex bench stability: the stability battery (sim/stability.h) for every (rate, solver, substeps) combination on
// the apex car and the bare-ODE baseline, one table with pass/fail against bench/stability_thresholds.toml, the
// verdict (lowest stable rate) per car, solver and substeps, and CSV files in --out.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/interrupt.h"
#include "app/progress.h"
#include "app/paths.h"
#include "app/sim_options.h"
#include "app/track_options.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/car_loader.h"
#include "io/stability_thresholds.h"

namespace apex {
namespace {

struct StabilityOptions {
  std::string car, thresholds, track, out;
  std::vector<double> rates{30, 60, 120, 240, 500, 1000};
  std::vector<std::string> solvers{"quick:20", "quick:50", "world"};
  std::vector<int> substeps{1, 4};
  bool quick = false;
  bool bare = true;
};

struct Row {
  BatteryResult result;
  std::vector<Criterion> criteria;
  bool stable = false;
};

// Short column headers and the display scale of each criterion (value x scale, in the header's unit).
struct Column {
  const char* criterion;
  const char* header;
  double scale;
};
const Column kColumns[] = {
    {"rest_max_speed_m_per_s", "v_rest mm/s", 1e3}, {"rest_jitter_m", "jitter mm", 1e3},
    {"rest_drift_m", "drift mm", 1e3},               {"slope_creep_m", "creep mm", 1e3},
    {"straight_deviation_m", "line dev m", 1.0},     {"straight_yaw_rad", "yaw deg", 180.0 / 3.14159265358979},
    {"circle_yaw_rate_error", "circ r %", 100.0},    {"circle_lateral_accel_error", "circ ay %", 100.0},
    {"step_yaw_rate_error", "step r %", 100.0},      {"step_lateral_accel_error", "step ay %", 100.0},
    {"lap_time_error", "lap t %", 100.0},            {"lap_deviation_error_m", "lap dev m", 1.0},
    {"joint_error_rad", "joint deg", 180.0 / 3.14159265358979}, {"penetration_m", "pen mm", 1e3},
    {"energy_injected_J", "dE J", 1.0},
};

const Criterion* find(const std::vector<Criterion>& c, const std::string& name) {
  for (const auto& x : c)
    if (x.name == name) return &x;
  return nullptr;
}

void print_table(const std::vector<Row>& rows) {
  std::printf("%-8s %-8s %3s %5s", "car", "solver", "sub", "Hz");
  for (const Column& col : kColumns) std::printf(" %11s", col.header);
  std::printf("  verdict\n");
  for (const Row& r : rows) {
    std::printf("%-8s %-8s %3d %5.0f", study_car_name(r.result.car), r.result.config.solver_name.c_str(),
                r.result.config.substeps, r.result.config.rate_hz);
    for (const Column& col : kColumns) {
      const Criterion* c = find(r.criteria, col.criterion);
      if (!c) { std::printf(" %11s", "-"); continue; }
      std::printf(" %10.3g%c", c->value * col.scale, c->pass ? ' ' : '!');
    }
    std::string why;
    for (const auto& c : r.criteria)
      if (!c.pass) why += (why.empty() ? "" : ",") + c.name;
    if (!r.result.exploded_in.empty()) why += " (exploded in " + r.result.exploded_in + ")";
    std::printf("  %s%s\n", r.stable ? "STABLE" : "FAIL: ", r.stable ? "" : why.c_str());
  }
  std::printf("('!' marks a value over its limit in the thresholds file)\n");
}

void write_csv(const std::string& dir, const std::vector<Row>& rows,
               const std::map<std::string, std::optional<double>>& verdicts, const std::string& command) {
  if (const std::string why = make_folder(dir); !why.empty())
    throw InputError(Error{"", 0, "--out", dir + ": cannot make the folder: " + why});
  std::ofstream f(dir + "/stability.csv");
  if (!f) throw InputError(Error{dir + "/stability.csv", 0, "--out", "cannot write file"});
  f << "car,solver,substeps,rate_hz";
  for (const auto& c : rows.front().criteria) f << "," << c.name << "," << c.name << "_limit," << c.name << "_pass";
  f << ",stable\n";
  for (const Row& r : rows) {
    f << study_car_name(r.result.car) << "," << r.result.config.solver_name << "," << r.result.config.substeps << ","
      << r.result.config.rate_hz;
    for (const auto& name : rows.front().criteria) {
      const Criterion* c = find(r.criteria, name.name);
      if (c) f << "," << c->value << "," << c->limit << "," << (c->pass ? 1 : 0);
      else f << ",,,";
    }
    f << "," << (r.stable ? 1 : 0) << "\n";
  }
  std::ofstream v(dir + "/stability_verdict.csv");
  v << "car,solver,substeps,lowest_stable_rate_hz\n";
  for (const auto& [key, rate] : verdicts) v << key << "," << (rate ? std::to_string(*rate) : "none") << "\n";
  std::ofstream m(dir + "/stability_command.txt");
  m << command << "\n";
}

int run(const StabilityOptions& o, const std::string& command) {
  const CarParams car = load_car(o.car);
  const StabilityThresholds th = load_stability_thresholds(o.thresholds);
  std::vector<std::pair<std::string, SolverSettings>> solvers;
  for (const auto& s : o.solvers) solvers.emplace_back(s, parse_solver(s, "--solvers"));
  std::vector<double> rates = o.rates;
  std::sort(rates.begin(), rates.end());
  const BatteryDurations d = o.quick ? BatteryDurations::quick() : BatteryDurations{};
  // The lap: the default circuit (or --track) with its closed centreline.
  TrackOptions to;
  to.file = o.track.empty() ? default_track_path() : o.track;
  const LoadedTrack loaded = to.load();
  const GroundMesh* track = &loaded.track.ground;
  if (track->path.size() < 3 || !track->path_closed) {
    throw InputError(Error{to.file, 0, "centerline", "the lap needs a closed centreline in the track's sidecar"});
  }
  std::printf("lap: %s (%s)\n", loaded.track.name.c_str(), to.file.c_str());

  std::vector<StudyCarKind> cars{StudyCarKind::kApex};
  if (o.bare) cars.push_back(StudyCarKind::kBareOde);
  // The progress line weighs a battery by its steps: simulated time x rate x substeps.
  const double ref_weight = d.simulated(false, track) * reference_config().rate_hz;
  const double full = d.simulated(true, track);
  double substeps = 0.0, hz_sum = 0.0, done = 0.0;
  for (int sub : o.substeps) substeps += sub;
  for (double hz : rates) hz_sum += hz;
  const double total =
      static_cast<double>(cars.size()) * (ref_weight + static_cast<double>(solvers.size()) * substeps * hz_sum * full);
  Progress progress("bench stability", total);
  const InterruptScope interrupt;
  std::string what;
  const BatteryPoll poll = [&] {
    progress.update(done, what);
    return InterruptScope::requested();
  };
  auto starting = [&](std::string text) {  // a log line where there is no progress line
    what = std::move(text);
    if (!progress.shown()) std::fprintf(stderr, "%s\n", what.c_str());
  };
  std::vector<Row> rows;
  std::map<std::string, std::optional<double>> verdicts;
  for (StudyCarKind kind : cars) {
    if (InterruptScope::requested()) break;
    starting(std::string(study_car_name(kind)) + ": reference run (1 kHz, dWorldStep)");
    const BatteryResult ref = run_battery(kind, car, reference_config(), d, track, Battery::kManeuversOnly, poll);
    if (ref.interrupted) break;
    done += ref_weight;
    progress.clear();
    std::printf("%s reference (1 kHz, world): circle yaw rate %.4f rad/s, ay %.3f m/s^2; step steer yaw rate "
                "%.4f rad/s, ay %.3f m/s^2%s\n",
                study_car_name(kind), ref.circle.yaw_rate, ref.circle.lateral_accel, ref.step_steer.yaw_rate,
                ref.step_steer.lateral_accel, ref.status ? " (watchdog tripped in the reference)" : "");
    std::fflush(stdout);
    for (const auto& [name, solver] : solvers)
      for (int sub : o.substeps) {
        if (InterruptScope::requested()) break;
        std::vector<std::pair<double, bool>> pass;
        for (double hz : rates) {
          StabilityConfig c;
          c.rate_hz = hz;
          c.substeps = sub;
          c.solver_name = name;
          c.solver = solver;
          char b[128];
          std::snprintf(b, sizeof b, "%s %s x%d %.0f Hz", study_car_name(kind), name.c_str(), sub, hz);
          starting(b);
          Row r;
          r.result = run_battery(kind, car, c, d, track, Battery::kFull, poll);
          if (r.result.interrupted) break;
          done += hz * sub * full;
          r.criteria = judge(r.result, ref, th);
          r.stable = all_pass(r.criteria);
          pass.emplace_back(hz, r.stable);
          rows.push_back(std::move(r));
        }
        // A verdict needs every rate of the set (an interrupted set has none).
        if (pass.size() == rates.size())
          verdicts[std::string(study_car_name(kind)) + "," + name + "," + std::to_string(sub)] =
              lowest_stable_rate(pass);
      }
  }
  progress.clear();
  if (InterruptScope::requested()) {
    std::printf("interrupted (%s): %zu batter%s finished%s\n", InterruptScope::signal_name(), rows.size(),
                rows.size() == 1 ? "y" : "ies", rows.empty() ? "" : "; the table has those rows only");
    if (rows.empty()) return InterruptScope::exit_code();
  }
  print_table(rows);
  std::printf("verdict: lowest rate from which every listed rate is stable by all criteria\n");
  for (const auto& [key, rate] : verdicts) {
    std::printf("  %-28s %s\n", key.c_str(), rate ? (std::to_string(static_cast<int>(*rate)) + " Hz").c_str() : "none");
  }
  if (!o.out.empty()) {
    write_csv(o.out, rows, verdicts, command);
    std::printf("CSV: %s/stability.csv, %s/stability_verdict.csv\n", o.out.c_str(), o.out.c_str());
  }
  return InterruptScope::exit_code();
}

}  // namespace

Command add_bench_stability_command(CLI::App& bench) {
  auto o = std::make_shared<StabilityOptions>();
  auto command = std::make_shared<std::string>();
  CLI::App* cmd = bench.add_subcommand("stability", "solver stability battery vs rate, solver and substeps");
  o->car = default_car_path();
  o->thresholds = data_path("bench/stability_thresholds.toml");
  cmd->add_option("--car", o->car, "car file (TOML)")->capture_default_str();
  cmd->add_option("--thresholds", o->thresholds, "pass limits (TOML)")->capture_default_str();
  cmd->add_option("--rates", o->rates, "step rates [Hz], comma separated")
      ->delimiter(',')->capture_default_str()->check(CLI::Range(1.0, 100000.0));
  cmd->add_option("--solvers", o->solvers, "quick:ITERATIONS or world, comma separated")
      ->delimiter(',')->capture_default_str();
  cmd->add_option("--substeps", o->substeps, "ODE steps per physics step, comma separated")
      ->delimiter(',')->capture_default_str()->check(CLI::Range(1, 1000));
  cmd->add_option("--track", o->track, "track mesh for the lap (default tracks/apex_park; needs a closed centreline)");
  cmd->add_option("--out", o->out, "directory for the CSV files");
  cmd->add_flag("--quick", o->quick, "short durations (the CTest battery)");
  cmd->add_flag("!--no-bare", o->bare, "leave out the bare-ODE baseline");
  cmd->final_callback([cmd, command] {
    *command = "apex bench stability";
    for (const CLI::Option* opt : cmd->get_options())
      if (opt->count() > 0 && opt->get_name() != "--help") {
        *command += " " + opt->get_name();
        for (const auto& r : opt->results()) *command += " " + r;
      }
  });
  return [o, command] { return run(*o, *command); };
}

}  // namespace apex
