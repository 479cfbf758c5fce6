// apex run: a headless run of the car on a built-in ground or a mesh track with timed or constant inputs,
// writing telemetry.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <cstdio>
#include <memory>
#include <sstream>

#include "app/commands.h"
#include "app/interrupt.h"
#include "app/plot.h"
#include "app/scenario_run.h"
#include "app/weight_transfer_report.h"
#include "app/sim_options.h"
#include "app/track_options.h"
#include "core/error.h"
#include "core/units.h"
#include "io/car_loader.h"
#include "io/inputs_loader.h"
#include "io/telemetry_csv.h"
#include "sim/watchdog.h"

namespace apex {
namespace {

struct RunOptions {
  std::string scenario, analyze;
  SimOptions sim;
  TrackOptions track;
  std::string ground = "flat";
  std::string inputs, out, gear = "1";
  double duration = 10.0, throttle = 0.0, brake = 0.0, steer_deg = 0.0, speed_kmh = 0.0;
  bool handbrake = false, manual = false;
  TelemetrySelection telemetry;
};

int parse_gear(const std::string& g) {
  if (g == "R") return kGearReverse;
  if (g == "N") return kGearNeutral;
  try {
    const int n = std::stoi(g);
    if (n >= 1 && n <= 9 && std::to_string(n) == g) return n;
  } catch (...) {
  }
  throw InputError(Error{"", 0, "--gear", "expected N, R or 1..9, got \"" + g + "\""});
}

// `apex run SCENARIO.toml`: the scenario's maneuver, its headline results and telemetry.
int run_scenario_file(const RunOptions& o) {
  Scenario sc = load_scenario(o.scenario);
  if (!o.telemetry.channels.empty()) sc.channels = o.telemetry.channels;  // the command line wins
  if (o.telemetry.rate_hz > 0.0) sc.telemetry_rate = o.telemetry.rate_hz;
  const CarParams car = load_car(scenario_car_path(sc));
  sc.inputs.check_gears(static_cast<int>(car.driveline.gear_ratios.size()));
  const std::string csv = !o.out.empty()                ? o.out
                          : !sc.telemetry_csv.empty() ? sc.telemetry_csv
                                                      : std::filesystem::path(o.scenario).stem().string() + ".csv";
  WeightTransferRecorder wt(car);
  StepObserver extra;
  if (o.analyze == "weight-transfer") extra = [&wt](const SimSnapshot& s) { wt.record(s); };
  const InterruptScope interrupt;
  const ScenarioRun r = run_scenario(sc, car, csv, [] { return InterruptScope::requested(); }, extra);
  std::printf("%s: %s, car %s on %s, %.0f Hz x %d substeps, %s\n", sc.name.c_str(),
              maneuver_name(sc.maneuver.kind), car.name.c_str(), r.where.c_str(), sc.settings.rate_hz,
              sc.settings.substeps, sc.solver_text.c_str());
  print_metrics(stdout, r.result);
  if (extra) print_weight_transfer(stdout, wt);
  std::printf("telemetry: %s (%zu rows)\n", csv.c_str(), r.telemetry_rows);
  // The plots the scenario asks for, next to the telemetry.
  const std::filesystem::path stem = std::filesystem::path(csv).replace_extension();
  for (const std::string& k : sc.plots) {
    const bool time = k.rfind("time:", 0) == 0;
    std::vector<std::string> channels;
    if (time) {
      std::stringstream ss(k.substr(5));
      for (std::string c; std::getline(ss, c, ',');) channels.push_back(c);
    }
    const std::string kind = time ? "time" : k;
    const std::string png = stem.string() + "_" + (time ? "time" : k) + ".png";
    draw_plot(csv, kind, channels, png, sc.name);
    std::printf("plot: %s\n", png.c_str());
  }
  if (!r.telemetry_error.empty()) {
    std::fprintf(stderr, "apex run: telemetry: %s\n", r.telemetry_error.c_str());
    return 1;
  }
  if (InterruptScope::requested()) {
    std::fprintf(stderr, "interrupted (%s); telemetry closed after %zu complete rows\n", InterruptScope::signal_name(),
                 r.telemetry_rows);
    return InterruptScope::exit_code();
  }
  if (!r.result.ok) {
    std::fprintf(stderr, "apex run: %s: %s\n", sc.name.c_str(), r.result.message.c_str());
    return 1;
  }
  return 0;
}

int run(const RunOptions& o) {
  if (!o.scenario.empty()) return run_scenario_file(o);
  const CarParams car = load_car(o.sim.car);
  GroundMesh ground;
  if (o.track.file.empty()) {
    // A built-in ground: --spawn applies to it; the mesh options need a mesh.
    if (!o.track.area.empty()) throw InputError(Error{"", 0, "--area", "needs --track (a track's sidecar names its areas)"});
    if (!o.track.up.empty() || o.track.scale != 0.0 || !o.track.surfaces.empty())
      throw InputError(Error{"", 0, !o.track.up.empty() ? "--up" : o.track.scale != 0.0 ? "--scale" : "--surfaces-file",
                             "needs --track (it applies to a mesh)"});
    ground = make_ground(o.ground);
    o.track.apply_spawn(ground, {});
  } else {
    ground = o.track.load().track.ground;
  }
  const std::string where = o.track.file.empty() ? o.ground : ground.name;
  InputSchedule schedule;
  DriverInputs constant;
  if (!o.inputs.empty()) {
    schedule = InputSchedule::load(o.inputs);
  } else {
    constant.throttle = o.throttle;
    constant.brake = o.brake;
    constant.steer_angle = units::deg_to_rad(o.steer_deg);
    constant.handbrake = o.handbrake ? 1.0 : 0.0;
    constant.automatic = !o.manual;
    schedule = InputSchedule::constant(constant);
  }
  const int start_gear = parse_gear(o.gear);
  const int forward_gears = static_cast<int>(car.driveline.gear_ratios.size());
  if (start_gear > forward_gears)
    throw InputError(Error{"", 0, "--gear", "gear " + o.gear + ", but " + o.sim.car + " has " +
                                                std::to_string(forward_gears) + " forward gears"});
  schedule.check_gears(forward_gears);
  Simulation sim(car, ground, o.sim.settings());
  if (o.speed_kmh != 0.0) sim.set_initial_speed(units::kmh_to_m_per_s(o.speed_kmh), start_gear);
  std::unique_ptr<TelemetryWriter> csv;
  if (!o.out.empty()) csv = open_telemetry(o.out, o.telemetry);

  const InterruptScope interrupt;
  const long steps = static_cast<long>(o.duration * o.sim.hz + 0.5);
  int rc = 0;
  double peak_ax = 0.0, min_ax = 0.0, peak_ay = 0.0, max_speed = 0.0;
  for (long i = 0; i < steps; ++i) {
    if (InterruptScope::requested()) {
      rc = InterruptScope::exit_code();
      break;
    }
    DriverInputs in = schedule.at(sim.snapshot().time);
    if (i == 0 && in.gear == kGearKeep) in.gear = start_gear;
    const uint32_t status = sim.step(in);
    const SimSnapshot& s = sim.snapshot();
    if (csv) {
      csv->write(s);
      if (csv->failed()) break;
    }
    peak_ax = std::max(peak_ax, s.accel_body.x());
    min_ax = std::min(min_ax, s.accel_body.x());
    peak_ay = std::max(peak_ay, std::fabs(s.accel_body.y()));
    max_speed = std::max(max_speed, s.speed);
    if (status != kStepOk) {
      std::fprintf(stderr, "apex run: watchdog stopped the run: %s\n", describe_status(status, s).c_str());
      rc = 1;
      break;
    }
  }
  if (csv) csv->close();
  const SimSnapshot& s = sim.snapshot();
  std::printf("car %s on %s, %.0f Hz x %d substeps, %s\n", car.name.c_str(), where.c_str(), o.sim.hz,
              o.sim.substeps, o.sim.solver.c_str());
  std::printf("t = %.2f s: position (%.2f, %.2f, %.3f) m, speed %.2f km/h (max %.2f), gear %d, engine %.0f rpm\n",
              s.time, s.chassis.position.x(), s.chassis.position.y(), s.chassis.position.z(),
              units::m_per_s_to_kmh(s.speed), units::m_per_s_to_kmh(max_speed), s.gear,
              units::rad_per_s_to_rpm(s.engine_speed));
  std::printf("peak accel %.2f g, peak decel %.2f g, peak lateral %.2f g\n", peak_ax / units::kStandardGravity,
              -min_ax / units::kStandardGravity, peak_ay / units::kStandardGravity);
  if (csv) std::printf("telemetry: %s (%zu rows)\n", o.out.c_str(), csv->rows());
  if (rc != 0 && InterruptScope::requested())
    std::fprintf(stderr, "interrupted (%s) at t = %.3f s; telemetry closed after %zu complete rows\n",
                 InterruptScope::signal_name(), s.time, csv ? csv->rows() : size_t{0});
  if (csv && csv->failed()) {
    std::fprintf(stderr, "apex run: telemetry: %s\n", csv->error().c_str());
    return 1;
  }
  return rc;
}

}  // namespace

Command add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "headless run on a built-in ground or a mesh track, writing telemetry CSV");
  cmd->add_option("scenario", o->scenario,
                  "scenario file (TOML, scenarios/; docs/scenarios.md): car, ground, rate, maneuver, telemetry");
  cmd->add_option("--analyze", o->analyze,
                  "with a scenario: weight-transfer (per-wheel load decomposition vs the closed form)")
      ->check(CLI::IsMember({"weight-transfer"}));
  o->sim.add_to(*cmd);
  cmd->add_option("--ground", o->ground, "built-in ground: flat, slope5, slope15, skidpad or dragstrip")
      ->capture_default_str();
  o->track.add_to(*cmd);
  cmd->add_option("--inputs", o->inputs, "timed driver inputs (TOML [[keyframe]] list, docs/params.md)");
  cmd->add_option("--duration", o->duration, "simulated time [s]")->capture_default_str()->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--out", o->out, "telemetry to write: CSV, or HDF5 when the name ends in .h5");
  cmd->add_option("--channels", o->telemetry.channels,
                  "telemetry channels or prefixes (fz, speed, slip_angle, ...; default all; time_s always)")
      ->delimiter(',');
  cmd->add_option("--telemetry-hz", o->telemetry.rate_hz, "telemetry rows per second (default every step)")
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--throttle", o->throttle, "constant throttle 0..1 (without --inputs)")->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--brake", o->brake, "constant brake 0..1")->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--steer-deg", o->steer_deg, "constant road-wheel steer angle [deg], positive left")
      ->check(CLI::Range(-90.0, 90.0));
  cmd->add_option("--gear", o->gear, "starting gear: N, R or 1..6")->capture_default_str();
  cmd->add_flag("--handbrake", o->handbrake, "handbrake on");
  cmd->add_flag("--manual", o->manual, "no automatic shifting");
  cmd->add_option("--speed-kmh", o->speed_kmh,
                 "start rolling at this speed [km/h], wheels spinning to match, in --gear with the clutch closed")
      ->check(CLI::Range(-150.0, 600.0));
  return [o, cmd] {
    // A scenario carries its own car, ground, rate and inputs: the flags that set those would be silently ignored.
    if (!o->scenario.empty())
      for (const char* f : {"--car", "--hz", "--substeps", "--solver", "--ground", "--track", "--inputs", "--duration",
                            "--throttle", "--brake", "--steer-deg", "--gear", "--handbrake", "--manual", "--speed-kmh",
                            "--area", "--spawn", "--up", "--scale", "--surfaces-file"})
        if (cmd->get_option_no_throw(f) && cmd->count(f) > 0)
          throw InputError(Error{"", 0, f, "not used with a scenario file (set it in the scenario: docs/scenarios.md)"});
    if (o->scenario.empty() && !o->analyze.empty())
      throw InputError(Error{"", 0, "--analyze", "needs a scenario file"});
    return run(*o);
  };
}

}  // namespace apex
