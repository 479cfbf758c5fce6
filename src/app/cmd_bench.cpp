// apex bench step: microseconds per physics step of the full car against bare ODE with the same bodies (with the
// same solver, and with QuickStep(20), the usual ODE car), in one run (the ratio is what matters; absolute times
// depend on the machine), with collision and solver time split out; --cars N: the cost with N AI cars racing. The same measurement as bench/bench_step.cpp (Google Benchmark); results are recorded in bench/README.md.
// apex bench stability: see cmd_bench_stability.cpp.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

#include "app/commands.h"
#include "app/paths.h"
#include "app/sim_options.h"
#include "app/track_options.h"
#include "io/car_loader.h"
#include "physics/bare_ode_car.h"
#include "sim/race.h"

namespace apex {
namespace {

struct BenchOptions {
  SimOptions sim;
  TrackOptions track;
  int steps = 20000;
  std::vector<int> cars;  ///< --cars: fields to time racing on the track instead
};

struct Percentiles {
  double median = 0.0, p95 = 0.0;  ///< [us]
};
Percentiles percentiles(std::vector<double> us) {
  std::sort(us.begin(), us.end());
  return {us[us.size() / 2], us[us.size() * 95 / 100]};
}

struct StepCost {
  Percentiles total, collide, solve;  ///< [us] per step
};

// Times every step on its own; collide and solve come from the car's PhysicsTiming accumulators (reset per step).
template <class Step, class Timing, class Reset>
StepCost time_steps(Step step, Timing timing, Reset reset, int n) {
  for (int i = 0; i < std::min(n / 10, 1000); ++i) step();  // warm-up: settle, caches
  std::vector<double> total, collide, solve;
  for (int i = 0; i < n; ++i) {
    reset();
    const auto t0 = std::chrono::steady_clock::now();
    step();
    const auto t1 = std::chrono::steady_clock::now();
    total.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    collide.push_back(1e6 * timing().collide);
    solve.push_back(1e6 * timing().solve);
  }
  return {percentiles(total), percentiles(collide), percentiles(solve)};
}

void print_cost(const char* who, const StepCost& c, double h) {
  std::printf("  %-9s: median %6.2f us (p95 %6.2f), collide %6.2f us (p95 %6.2f), solver %6.2f us (p95 %6.2f), "
              "other %6.2f us; real-time factor %.0fx\n",
              who, c.total.median, c.total.p95, c.collide.median, c.collide.p95, c.solve.median, c.solve.p95,
              c.total.median - c.collide.median - c.solve.median, 1e6 * h / c.total.median);
}

void bench_ground(const BenchOptions& o, const CarParams& car, const GroundMesh& ground) {
  const SimSettings s = o.sim.settings();
  Simulation sim(car, ground, s);
  sim.physics().finish_ground();  // the whole collision mesh before timing: no tile built on the step's thread or
                                  // beside it by the background worker while steps are timed
  sim.set_initial_speed(20.0, 3);
  DriverInputs in;
  in.gear = 3;
  in.throttle = 0.3;
  const auto ours = time_steps([&] { sim.step(in); in.gear = kGearKeep; }, [&] { return sim.physics().timing(); },
                               [&] { sim.physics().reset_timing(); }, o.steps);
  const double h = 1.0 / s.rate_hz;
  // The same five bodies in bare ODE (linear spring-damper joints, ODE's friction at the contacts), with apex's
  // solver and with QuickStep(20), the usual setup of an ODE car.
  auto bare_cost = [&](const SolverSettings& solver) {
    BareOdeCar bare(ground, sim.chassis_build(), sim.wheel_builds(), car.front.spring_rate, car.front.damper_bump,
                    solver);
    bare.set_rolling_speed(20.0);
    return time_steps(
        [&] {
          for (int k = 0; k < s.substeps; ++k) bare.step(h / s.substeps, 20.0 / car.rear_tire.radius);
        },
        [&] { return bare.timing(); }, [&] { bare.reset_timing(); }, o.steps);
  };
  const auto same = bare_cost(s.solver);
  SolverSettings quick20 = s.solver;
  quick20.solver = Solver::kQuickStep;
  quick20.iterations = 20;
  const auto q20 = bare_cost(quick20);
  std::printf("step cost at %.0f Hz x %d substeps on %s (%zu triangles), %s, cruising at 20 m/s (%d steps each)\n",
              s.rate_hz, s.substeps, ground.name.c_str(), ground.triangle_count(), o.sim.solver.c_str(), o.steps);
  print_cost("apex car", ours, h);
  print_cost(("bare ODE " + o.sim.solver).c_str(), same, h);
  print_cost("bare ODE quick:20", q20, h);
  std::printf("  ratio apex / bare ODE %s: %.2f (target <= 1.5); apex / bare ODE quick:20: %.2f (target <= 1.0)\n",
              o.sim.solver.c_str(), ours.total.median / same.total.median, ours.total.median / q20.total.median);
}

// N AI cars racing from the grid: the cost of a whole step (drivers, every car's forces, one world step), timed from
// 10 s after the lights go out (the field strung out, racing) for `steps` steps. (Until 2026-12-18 the clock
// started 10 s after the countdown began, 2-4 s into the race, while the back of a long grid was still launching.)
void bench_race(const BenchOptions& o, const CarParams& car, const LoadedTrack& t, int cars) {
  const SimSettings s = o.sim.settings();
  const double margin = racing_line_margin(car);
  auto line = std::make_shared<const RacingLine>(minimum_curvature_line(track_corridor(t.track), margin));
  RaceSettings rs;
  rs.laps = 1000;
  Race race(std::make_shared<const GroundMesh>(t.track.ground), nullptr, t.track, line, s,
            make_field(car, "car", cars, 1, GridOrder::kFastestFirst), rs);
  while (!race.started() || race.race_time() < 10.0) race.step();
  PhysicsWorld& w = race.world().physics();
  w.finish_ground();
  const auto c = time_steps([&] { race.step(); }, [&] { return w.timing(); }, [&] { w.reset_timing(); }, o.steps);
  const double other = c.total.median - c.collide.median - c.solve.median;
  std::printf("  %2d car%s: median %8.2f us a step (p95 %8.2f), %6.2f us a car-step: collide %6.2f, solver %6.2f, "
              "drivers and cars' forces %6.2f; real-time factor %.0fx\n",
              cars, cars == 1 ? " " : "s", c.total.median, c.total.p95, c.total.median / cars, c.collide.median / cars,
              c.solve.median / cars, other / cars, 1e6 / s.rate_hz / c.total.median);
}

int run(const BenchOptions& o) {
  const CarParams car = load_car(o.sim.car);
  if (!o.cars.empty()) {
    TrackOptions to = o.track;
    if (to.file.empty()) to.file = default_track_path();
    const LoadedTrack t = to.load();
    std::printf("step cost at %.0f Hz x %d substeps, %s, AI cars racing on %s from 10 s after the lights go out (%d steps "
                "each)\n", o.sim.hz, o.sim.substeps, o.sim.solver.c_str(), t.track.ground.name.c_str(), o.steps);
    for (int n : o.cars) bench_race(o, car, t, n);
    return 0;
  }
  GroundMesh flat = make_flat_grid(400.0, 71);
  flat.name = "flat 400 m grid";
  bench_ground(o, car, flat);
  TrackOptions to = o.track;
  if (to.file.empty()) to.file = default_track_path();
  const LoadedTrack t = to.load();
  bench_ground(o, car, t.track.ground);
  return 0;
}

}  // namespace

Command add_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* bench = app.add_subcommand("bench", "benchmarks");
  bench->require_subcommand(1);
  CLI::App* step = bench->add_subcommand("step", "microseconds per step: apex car vs bare ODE with the same bodies");
  o->sim.hz = 1000.0;  // before add_to, so --help shows this default
  o->sim.add_to(*step);
  o->track.add_to(*step);
  step->add_option("--steps", o->steps, "steps to time for each car")->capture_default_str()->check(CLI::Range(100, 10000000));
  step->add_option("--cars", o->cars, "time fields of N AI cars racing on the track instead, e.g. 1,2,5,10,20")
      ->delimiter(',')->check(CLI::Range(1, 40));
  const Command stability = add_bench_stability_command(*bench);
  const Command soak = add_bench_soak_command(*bench);
  const CLI::App* soak_cmd = bench->get_subcommand("soak");
  return [o, step, stability, soak, soak_cmd] {
    if (step->parsed()) return run(*o);
    return soak_cmd->parsed() ? soak() : stability();
  };
}

}  // namespace apex
