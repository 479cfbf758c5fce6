// apex sweep SCENARIO.toml --set KEY=V1,V2,... [--set ...]: the scenario once per combination of car-file values
// (the cartesian product), the cases in parallel processes on all cores, one table of the headline results and
// the load transfer at each run's peak acceleration (sim/weight_transfer).
//
// Processes, not threads: ODE's QuickStep reorders constraints with one process-wide random generator, so cases
// on threads would interleave its draws and no case would be reproducible alone. A forked child has its own copy,
// and each case gives exactly what `apex run` gives for it.
#include <CLI/CLI.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include "app/commands.h"
#include "app/scenario_run.h"
#include "core/error.h"
#include "core/units.h"
#include "io/car_loader.h"
#include "sim/weight_transfer.h"

namespace apex {
namespace {

struct SweepOptions {
  std::string scenario, out = "sweep.csv";
  std::vector<std::string> sets;
  int jobs = 0;
};

struct Param {
  std::string key;
  std::vector<std::string> values;
};

Param parse_set(const std::string& s) {
  const size_t eq = s.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == s.size())
    throw InputError(Error{"--set", 0, s, "expected KEY=V1,V2,..."});
  Param p{s.substr(0, eq), {}};
  std::stringstream ss(s.substr(eq + 1));
  for (std::string v; std::getline(ss, v, ',');) {
    if (v.empty()) throw InputError(Error{"--set", 0, p.key, "empty value in \"" + s + "\""});
    p.values.push_back(v);
  }
  return p;
}

/// One case's results as "name<TAB>value<TAB>unit" lines (the child's output file).
std::string run_case(const Scenario& sc, const CarParams& car) {
  WeightTransferRecorder rec(car);
  const ScenarioRun r = run_scenario(sc, car, "", {}, [&rec](const SimSnapshot& s) { rec.record(s); });
  std::ostringstream o;
  o.precision(10);
  o << "ok\t" << (r.result.ok ? 1 : 0) << "\t\n";
  for (const Metric& m : r.result.metrics) o << m.name << "\t" << m.value << "\t" << m.unit << "\n";
  const auto w = rec.peak_window();
  if (w.ok) {
    const double g = units::kStandardGravity;
    o << "peak window ax\t" << w.ax / g << "\tg\n" << "peak window ay\t" << w.ay / g << "\tg\n";
    o << "longitudinal transfer to the front axle\t"
      << w.simulated[kFrontLeft].longitudinal + w.simulated[kFrontRight].longitudinal << "\tN\n";
    o << "longitudinal transfer, closed form\t" << w.closed[kFrontLeft].longitudinal + w.closed[kFrontRight].longitudinal << "\tN\n";
    o << "front lateral transfer per wheel\t" << std::fabs(w.simulated[kFrontRight].lateral) << "\tN\n";
    o << "front lateral transfer, closed form\t" << std::fabs(w.closed[kFrontRight].lateral) << "\tN\n";
    o << "rear lateral transfer per wheel\t" << std::fabs(w.simulated[kRearRight].lateral) << "\tN\n";
    o << "rear lateral transfer, closed form\t" << std::fabs(w.closed[kRearRight].lateral) << "\tN\n";
  }
  return o.str();
}

struct Column {
  std::string name, unit;
};

int sweep(const SweepOptions& o) {
  const Scenario sc = load_scenario(o.scenario);
  std::vector<Param> params;
  for (const std::string& s : o.sets) params.push_back(parse_set(s));
  // The cartesian product, first --set slowest.
  std::vector<std::vector<TomlOverride>> cases(1);
  for (const Param& p : params) {
    std::vector<std::vector<TomlOverride>> next;
    for (const auto& c : cases)
      for (const std::string& v : p.values) {
        auto n = c;
        n.push_back({p.key, v, "--set"});
        next.push_back(n);
      }
    cases = next;
  }
  // Every case's car loads here first, so a bad key or value is exit code 2 before anything runs.
  const std::string car_path = scenario_car_path(sc);
  std::vector<CarParams> cars;
  for (const auto& c : cases) cars.push_back(load_car(car_path, c));
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::string> files(cases.size()), results(cases.size());
  std::map<pid_t, size_t> running;
  std::fflush(stdout);
  auto reap = [&] {
    int status = 0;
    const pid_t pid = wait(&status);
    if (pid <= 0) return;
    const size_t i = running.at(pid);
    running.erase(pid);
    std::ifstream f(files[i]);
    std::stringstream ss;
    ss << f.rdbuf();
    results[i] = ss.str();
    std::remove(files[i].c_str());
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    while (static_cast<int>(running.size()) >= jobs) reap();
    char tmpl[] = "/tmp/apex_sweep_XXXXXX";
    const int fd = mkstemp(tmpl);
    if (fd < 0) throw InputError(Error{"/tmp", 0, "", "cannot create a temporary file"});
    close(fd);
    files[i] = tmpl;
    const pid_t pid = fork();
    if (pid == 0) {
      int rc = 1;
      try {
        std::ofstream(files[i]) << run_case(sc, cars[i]);
        rc = 0;
      } catch (...) {
      }
      std::fflush(nullptr);
      _exit(rc);
    }
    if (pid < 0) throw InputError(Error{"", 0, "", "fork failed"});
    running[pid] = i;
  }
  while (!running.empty()) reap();

  // One table: the --set keys, then every result in the first case's order.
  std::vector<Column> cols;
  std::vector<std::map<std::string, double>> values(cases.size());
  for (size_t i = 0; i < cases.size(); ++i) {
    std::stringstream ss(results[i]);
    for (std::string line; std::getline(ss, line);) {
      const size_t a = line.find('\t'), b = line.find('\t', a + 1);
      if (a == std::string::npos || b == std::string::npos) continue;
      const std::string name = line.substr(0, a), unit = line.substr(b + 1), key = name + "\t" + unit;
      if (!values[i].count(key) && i == 0) cols.push_back({name, unit});
      values[i][key] = std::atof(line.substr(a + 1, b - a - 1).c_str());
    }
  }
  std::ofstream csv(o.out);
  if (!csv) throw InputError(Error{o.out, 0, "", "cannot open for writing"});
  std::printf("%s: %s, %zu cases on %d processes\n", sc.name.c_str(), maneuver_name(sc.maneuver.kind), cases.size(),
              jobs);
  std::string header;
  for (const Param& p : params) header += (header.empty() ? "" : ",") + p.key;
  for (const Column& c : cols) {
    std::string n = c.name;
    for (char& ch : n) if (ch == ' ' || ch == ',') ch = '_';
    header += "," + n + (c.unit.empty() ? "" : "_" + c.unit);
  }
  csv << header << "\n";
  for (const Param& p : params) std::printf("%14s", p.key.substr(p.key.rfind('.') + 1).c_str());
  for (const Column& c : cols) std::printf(" | %s [%s]", c.name.c_str(), c.unit.c_str());
  std::printf("\n");
  int failed = 0;
  for (size_t i = 0; i < cases.size(); ++i) {
    std::string row;
    for (const TomlOverride& v : cases[i]) {
      std::printf("%14s", v.value.c_str());
      row += (row.empty() ? "" : ",") + v.value;
    }
    for (const Column& c : cols) {
      const auto it = values[i].find(c.name + "\t" + c.unit);
      const double v = it == values[i].end() ? std::nan("") : it->second;
      std::printf(" | %*.5g", static_cast<int>(c.name.size() + c.unit.size() + 3), v);
      char b[32];
      std::snprintf(b, sizeof b, "%.9g", v);
      row += std::string(",") + b;
    }
    std::printf("\n");
    csv << row << "\n";
    if (values[i]["ok\t"] != 1.0) ++failed;
  }
  std::printf("table: %s\n", o.out.c_str());
  if (failed) std::fprintf(stderr, "apex sweep: %d case(s) did not finish their maneuver\n", failed);
  return failed ? 1 : 0;
}

}  // namespace

Command add_sweep_command(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "a scenario over car-parameter values (--set KEY=V1,V2 ...), cases on all cores, one table");
  cmd->add_option("scenario", o->scenario, "scenario file (TOML)")->required();
  cmd->add_option("--set", o->sets, "car-file key and its values, e.g. chassis.cg_height_m=0.40,0.45,0.50; repeat "
                                    "for more parameters (all combinations run)")
      ->required();
  cmd->add_option("--out", o->out, "CSV table to write")->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "parallel processes (default: all cores)")->check(CLI::Range(0, 1024));
  return [o] { return sweep(*o); };
}

}  // namespace apex
