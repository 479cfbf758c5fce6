// apex run: a headless run of the car on a built-in ground or a mesh track with timed or constant inputs,
// writing telemetry.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <memory>
#include <sstream>

#include "app/commands.h"
#include "app/interrupt.h"
#include "app/drive_ghost.h"
#include "app/lap_recorder.h"
#include "app/live_options.h"
#include "app/plot.h"
#include "app/scenario_run.h"
#include "app/session_options.h"
#include "app/weight_transfer_report.h"
#include "app/sim_options.h"
#include "app/track_options.h"
#include "core/error.h"
#include "core/units.h"
#include "io/car_loader.h"
#include "io/inputs_loader.h"
#include "io/telemetry_csv.h"
#include "sim/lap.h"
#include "sim/watchdog.h"

namespace apex {
namespace {

struct RunOptions {
  std::string scenario, analyze;
  SimOptions sim;
  TrackOptions track;
  std::string ground = "flat";
  std::string inputs, out, gear = "1";
  std::string driver, target_speed = "auto";
  int laps = 1;
  double duration = 10.0, throttle = 0.0, brake = 0.0, steer_deg = 0.0, speed_kmh = 0.0;
  bool handbrake = false, manual = false;
  TelemetrySelection telemetry;
  LiveOptions live;
  DatabaseOptions database;  ///< with --driver lap: where each timed lap is recorded
  SessionOptions session;  ///< --driver lap: a time trial unless --session says otherwise
};

// --gear: N, R or one of the car's forward gears.
int parse_gear(const std::string& g, int forward_gears, const std::string& car_file) {
  if (g == "R") return kGearReverse;
  if (g == "N") return kGearNeutral;
  int n = 0;
  try {
    n = std::stoi(g);
  } catch (...) {
  }
  if (std::to_string(n) != g || n < 1)
    throw InputError(Error{"", 0, "--gear", "expected N, R or 1.." + std::to_string(forward_gears) + ", got \"" + g + "\""});
  if (n > forward_gears)
    throw InputError(Error{"", 0, "--gear", "gear " + g + ", but " + car_file + " has " +
                                                std::to_string(forward_gears) + " forward gears"});
  return n;
}

// `apex run SCENARIO.toml`: the scenario's maneuver, its headline results and telemetry.
int run_scenario_file(const RunOptions& o) {
  Scenario sc = load_scenario(o.scenario);
  if (!o.telemetry.channels.empty()) {  // the command line wins
    sc.channels = o.telemetry.channels;
    sc.channels_origin = "--channels";
  }
  if (o.telemetry.rate_hz > 0.0) sc.telemetry_rate = o.telemetry.rate_hz;
  const CarParams car = load_car(scenario_car_path(sc));
  sc.inputs.check_gears(static_cast<int>(car.driveline.gear_ratios.size()));
  const std::string csv = !o.out.empty()                ? o.out
                          : !sc.telemetry_csv.empty() ? sc.telemetry_csv
                                                      : std::filesystem::path(o.scenario).stem().string() + ".csv";
  WeightTransferRecorder wt(car);
  const bool analyze = o.analyze == "weight-transfer";
  const std::unique_ptr<LiveTelemetry> live = o.live.open(car, "apex run");
  RealtimePacer pacer(o.live.realtime);
  StepObserver extra;
  if (analyze || live || o.live.realtime)
    extra = [&](const SimSnapshot& s) {
      if (analyze) wt.record(s);
      if (live) live->on_step(s);
      pacer.wait(s.time);
    };
  const InterruptScope interrupt;
  const ScenarioRun r = run_scenario(sc, car, csv, [] { return InterruptScope::requested(); }, extra);
  std::printf("%s: %s, car %s on %s, %.0f Hz x %d substeps, %s\n", sc.name.c_str(),
              maneuver_name(sc.maneuver.kind), car.name.c_str(), r.where.c_str(), sc.settings.rate_hz,
              sc.settings.substeps, sc.solver_text.c_str());
  print_metrics(stdout, r.result);
  if (analyze) print_weight_transfer(stdout, wt);
  std::printf("telemetry: %s (%zu rows)\n", csv.c_str(), r.telemetry_rows);
  if (live) std::printf("%s", live->summary().c_str());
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
    if (!o.telemetry.channels.empty()) {  // the command line chose the channels: a plot they leave out is skipped
      try {
        draw_plot(csv, kind, channels, png, sc.name);
      } catch (const InputError& e) {
        const Error& why = e.error();
        std::printf("plot: %s skipped (--channels leaves out what it needs: %s%s%s)\n", k.c_str(), why.key.c_str(),
                    why.key.empty() ? "" : ": ", why.message.c_str());
        continue;
      }
    } else {
      draw_plot(csv, kind, channels, png, sc.name);
    }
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

/// --target-speed: "auto" (the car's own grip), "road" (the demo's fixed 0.55 g pace) or a top speed in km/h with
/// the car's grip.
LapSettings lap_settings(const std::string& target, const CarParams& car) {
  LapSettings set;
  if (target == "road") return set;
  set.limits = car_accel_limits(car);
  if (target == "auto") return set;
  double kmh = 0.0;
  size_t used = 0;
  try {
    kmh = std::stod(target, &used);
  } catch (...) {
    used = 0;
  }
  if (used != target.size() || !std::isfinite(kmh) || kmh < 10.0 || kmh > 500.0)
    throw InputError(Error{"", 0, "--target-speed", "expected auto, road or a top speed of 10..500 km/h, got \"" +
                                                        target + "\""});
  set.limits.v_max = std::min(set.limits.v_max, units::kmh_to_m_per_s(kmh));
  return set;
}

/// The ground to drive and, from a track, its gates.
struct RunGround {
  std::shared_ptr<const GroundMesh> ground;  ///< one copy, shared with the simulation
  std::unique_ptr<GroundIndex> index;        ///< the loader's height index of it, for the simulation
  std::string where;
  Track track;  ///< gates and centreline (its ground moved into `ground`); empty for a built-in ground
};

RunGround run_ground(const RunOptions& o) {
  RunGround r;
  GroundMesh ground;
  if (o.track.file.empty()) {
    // A built-in ground: --spawn applies to it; the mesh options need a mesh.
    if (!o.track.area.empty()) throw InputError(Error{"", 0, "--area", "needs --track (a track's sidecar names its areas)"});
    if (!o.track.up.empty() || o.track.scale != 0.0 || !o.track.surfaces.empty())
      throw InputError(Error{"", 0, !o.track.up.empty() ? "--up" : o.track.scale != 0.0 ? "--scale" : "--surfaces-file",
                             "needs --track (it applies to a mesh)"});
    ground = make_ground(o.ground);
    o.track.apply_spawn(ground, {});
    r.where = o.ground;
  } else {
    LoadedTrack lt = o.track.load();
    r.track = std::move(lt.track);
    r.index = std::move(lt.index);
    ground = std::move(r.track.ground);
    r.where = ground.name;
  }
  r.ground = std::make_shared<const GroundMesh>(std::move(ground));
  return r;
}

/// `apex run --driver lap`: the driver model laps the track's centreline, timed at its start/finish gate (or, where
/// it has none, a gate across the centreline at the point nearest the spawn), one line per lap. On an open
/// centreline (a point-to-point road: a hill climb) each run goes from the start line to the finish line, and the
/// next one from the car's start again.
int run_laps(const RunOptions& o, const CarParams& car, RunGround& rg) {
  const GroundMesh& g = *rg.ground;
  if (g.path.size() < 3)
    throw InputError(Error{"", 0, "--driver", "lap needs a centreline, and " + rg.where + " has none" +
                                                  (o.track.file.empty() ? " (try --ground skidpad or --track)" : "")});
  const bool stage = !g.path_closed;
  if (stage && !rg.track.finish)
    throw InputError(Error{"", 0, "--driver", "lap on " + rg.where + "'s open centreline times a run to a finish "
                                                  "line, and the line is too short to place one"});
  const char* gate_from = nullptr;
  const Gate gate = start_finish_gate(rg.track, g, &gate_from);
  if (stage) gate_from = rg.track.start_placed ? "1 m past the spawn" : "from the sidecar";
  std::vector<Gate> sectors = rg.track.has_start_finish ? rg.track.sectors : std::vector<Gate>{};
  const LapSettings set = lap_settings(o.target_speed, car);
  const SessionType session_type = o.session.type(SessionType::kTimeTrial);
  const SessionRules rules = o.session.load(SessionType::kTimeTrial);
  Simulation sim(car, rg.ground, o.sim.settings(), std::move(rg.index));
  std::unique_ptr<TelemetryWriter> csv;
  if (!o.out.empty()) csv = open_telemetry(o.out, o.telemetry);
  const std::unique_ptr<LiveTelemetry> live = o.live.open(car, "apex run");
  RealtimePacer pacer(o.live.realtime);
  const char* lap = stage ? "run" : "lap";
  std::printf("car %s on %s, %.0f Hz x %d substeps, %s: %d %s%s, %s %s%s, target speed %s "
              "(cornering %.2f g at 100 km/h, top %.0f km/h)\n",
              car.name.c_str(), rg.where.c_str(), o.sim.hz, o.sim.substeps, o.sim.solver.c_str(), o.laps,
              stage ? "point-to-point run" : "lap", o.laps == 1 ? "" : "s", stage ? "start line" : "start/finish gate",
              gate_from,
              stage ? (rg.track.finish_placed ? ", finish line 10 m before the centreline's end"
                                              : ", finish line from the sidecar")
                    : "",
              o.target_speed.c_str(),
              set.limits.lateral(units::kmh_to_m_per_s(100.0)) / units::kStandardGravity,
              units::m_per_s_to_kmh(set.limits.v_max));
  std::printf("track limits: %s rules, a %s is invalid with %d wheel%s off the track%s%s\n",
              session_type_name(session_type), lap, rules.wheels_off_to_invalidate,
              rules.wheels_off_to_invalidate == 1 ? "" : "s", rules.invalidate_on_track_limits ? "" : " (off)",
              rules.invalidate_on_wall_contact ? " or a wall touched" : "");
  std::fflush(stdout);
  // Each timed lap goes into the lap database as it completes; a database that cannot be written warns once.
  LapRecorder recorder(o.database, session_record("run", o.sim), TrackSource{o.track.file, rg.where});
  const int car_id = recorder.car(car);
  const InterruptScope interrupt;
  LapSession session(gate, sectors, rules, g.path, rg.track.finish);
  // Each lap sampled for the ghost (app/drive_ghost.h): a valid lap faster than the one kept is what apex drive
  // shows next on this car and track. The timer has seen a step when the next one is observed, so the ghost
  // follows one step behind, and takes the last step after the run.
  DriveGhost ghost(&recorder, car_id);
  SimSnapshot seen[2] = {sim.snapshot(), sim.snapshot()};
  int64_t lap_id = 0;
  bool new_ghost = false;  // said once at the end: the lap lines stay one a lap, back to back
  const auto ghost_step = [&] {
    new_ghost = ghost.after_step(seen[0], seen[1], session.timer(), lap_id) || new_ghost;
    lap_id = 0;
  };
  const TimedLaps r = run_timed_laps(
      sim, session, o.laps, set,
      [&](const SimSnapshot& s) {
        if (s.time > seen[1].time) ghost_step(), seen[0] = seen[1], seen[1] = s;
        if (csv) csv->write(s);
        if (live) live->on_step(s);
        pacer.wait(s.time);
        return !InterruptScope::requested() && !(csv && csv->failed());
      },
      [&](const LapTime& lap) {
        std::fputs(lap_line(lap, stage).c_str(), stdout);
        std::fflush(stdout);
        lap_id = recorder.lap(car_id, "lap driver", lap);
      });
  ghost_step();
  const LapTimer& timer = session.timer();
  if (csv) csv->close();
  if (const LapTime* b = timer.best_lap()) {
    std::printf("best %s %d: %.3f s", lap, b->number, b->time);
    if (b->sectors.size() > 1)
      for (size_t i = 0; i < b->sectors.size(); ++i) std::printf("%s S%zu %.3f", i ? "," : " (sectors", i + 1, b->sectors[i]);
    std::printf("%s; path deviation max %.2f m, %ld steps with a tire off the road\n",
                b->sectors.size() > 1 ? " s)" : "", r.max_deviation, r.off_road_steps);
  } else if (!r.laps.empty()) {
    std::printf("no valid %s (%s rules of %s)\n", lap, session_type_name(session_type),
                o.session.rules.empty() ? "params/rules/default.toml" : o.session.rules.c_str());
  }
  if (new_ghost) std::printf("%s\n", ghost.label().c_str());
  if (csv) std::printf("telemetry: %s (%zu rows)\n", o.out.c_str(), csv->rows());
  if (live) std::printf("%s", live->summary().c_str());
  if (csv && csv->failed()) {
    std::fprintf(stderr, "apex run: telemetry: %s\n", csv->error().c_str());
    return 1;
  }
  if (InterruptScope::requested()) {
    std::fprintf(stderr, "interrupted (%s) at t = %.3f s after %zu %s%s; telemetry closed after %zu complete rows\n",
                 InterruptScope::signal_name(), sim.snapshot().time, r.laps.size(), lap, r.laps.size() == 1 ? "" : "s",
                 csv ? csv->rows() : size_t{0});
    return InterruptScope::exit_code();
  }
  if (!r.completed) {
    std::fprintf(stderr, "apex run: %s %zu not completed: %s\n", lap, r.laps.size() + 1, r.message.c_str());
    return 1;
  }
  return 0;
}

int run(const RunOptions& o) {
  if (!o.scenario.empty()) return run_scenario_file(o);
  const CarParams car = load_car(o.sim.car);
  RunGround rg = run_ground(o);
  if (!o.driver.empty()) return run_laps(o, car, rg);
  const std::string& where = rg.where;
  InputSchedule schedule;
  DriverInputs constant;
  if (!o.inputs.empty()) {
    schedule = InputSchedule::load(o.inputs);
  } else {
    constant.throttle = o.throttle;
    constant.brake = o.brake;
    constant.steer_angle = units::deg_to_rad(o.steer_deg);
    if (std::fabs(constant.steer_angle) > car.steering.max_steer) {
      char b[160];
      std::snprintf(b, sizeof b, "%g deg is beyond the steering lock of %s (max_steer_deg = %g)", o.steer_deg,
                    o.sim.car.c_str(), units::rad_to_deg(car.steering.max_steer));
      throw InputError(Error{"", 0, "--steer-deg", b});
    }
    constant.handbrake = o.handbrake ? 1.0 : 0.0;
    constant.automatic = !o.manual;
    schedule = InputSchedule::constant(constant);
  }
  const int forward_gears = static_cast<int>(car.driveline.gear_ratios.size());
  const int start_gear = parse_gear(o.gear, forward_gears, o.sim.car);
  schedule.check_gears(forward_gears);
  Simulation sim(car, rg.ground, o.sim.settings(), std::move(rg.index));
  if (o.speed_kmh != 0.0) sim.set_initial_speed(units::kmh_to_m_per_s(o.speed_kmh), start_gear);
  std::unique_ptr<TelemetryWriter> csv;
  if (!o.out.empty()) csv = open_telemetry(o.out, o.telemetry);
  const std::unique_ptr<LiveTelemetry> live = o.live.open(car, "apex run");
  RealtimePacer pacer(o.live.realtime);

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
    if (live) live->on_step(s);
    pacer.wait(s.time);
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
  if (live) std::printf("%s", live->summary().c_str());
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
      ->capture_default_str()
      ->check([](const std::string& g) {
        const std::vector<std::string> names = ground_names();
        if (std::find(names.begin(), names.end(), g) != names.end()) return std::string();
        std::string list;
        for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
        return "unknown ground \"" + g + "\" (one of " + list + ")";
      });
  o->track.add_to(*cmd);
  cmd->add_option("--inputs", o->inputs, "timed driver inputs (TOML [[keyframe]] list, docs/params.md)");
  cmd->add_option("--duration", o->duration, "simulated time [s]")->capture_default_str()->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--out", o->out, "telemetry to write: CSV (.csv or no extension) or HDF5 (.h5, .hdf5)");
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
      ->check(CLI::Range(-150.0, 500.0));  // below the watchdog's runaway speed (540 km/h)
  cmd->add_option("--driver", o->driver,
                  "lap: the driver model laps the track's centreline (sidecar or extracted), timed at its "
                  "start/finish gate; an open centreline (a hill climb) is driven once, start to end")
      ->check(CLI::IsMember({"lap"}));
  cmd->add_option("--laps", o->laps, "with --driver lap: timed laps to drive (runs, on a point-to-point road: each from the start)")->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--target-speed", o->target_speed,
                  "with --driver lap: auto (a speed profile from the car's grip, power and the curvature), road (a "
                  "fixed 0.55 g pace) or a top speed in km/h")
      ->capture_default_str();
  o->session.add_to(*cmd, "--driver lap (default time_trial)");
  o->live.add_to(*cmd, true);
  o->database.add_to(*cmd);
  return [o, cmd] {
    const auto given = [cmd](const char* f) { return cmd->get_option_no_throw(f) && cmd->count(f) > 0; };
    if (o->driver.empty())
      for (const char* f : {"--laps", "--target-speed", "--database", "--session", "--rules"})
        if (given(f)) throw InputError(Error{"", 0, f, "needs --driver lap"});
    if (!o->driver.empty())  // the driver model sets the pedals, steering and gear, and the laps set the time
      for (const char* f : {"--inputs", "--duration", "--throttle", "--brake", "--steer-deg", "--gear", "--handbrake",
                            "--manual", "--speed-kmh", "--analyze"})
        if (given(f)) throw InputError(Error{"", 0, f, "not used with --driver lap"});
    // A scenario carries its own car, ground, rate and inputs: the flags that set those would be silently ignored.
    if (!o->scenario.empty())
      for (const char* f : {"--car", "--hz", "--substeps", "--solver", "--ground", "--track", "--inputs", "--duration",
                            "--throttle", "--brake", "--steer-deg", "--gear", "--handbrake", "--manual", "--speed-kmh",
                            "--area", "--spawn", "--up", "--scale", "--surfaces-file", "--driver"})
        if (given(f))
          throw InputError(Error{"", 0, f, "not used with a scenario file (set it in the scenario: docs/scenarios.md)"});
    if (o->scenario.empty() && !o->analyze.empty())
      throw InputError(Error{"", 0, "--analyze", "needs a scenario file"});
    return run(*o);
  };
}

}  // namespace apex
