// apex bench step: microseconds per physics step of the full car against bare ODE with the same bodies, in one
// run (the ratio is what matters; absolute times depend on the machine), with collision and solver time split
// out. The same measurement as bench/bench_step.cpp (Google Benchmark); results are recorded in bench/README.md.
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

namespace apex {
namespace {

struct BenchOptions {
  SimOptions sim;
  TrackOptions track;
  int steps = 20000;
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
  sim.set_initial_speed(20.0, 3);
  DriverInputs in;
  in.gear = 3;
  in.throttle = 0.3;
  const auto ours = time_steps([&] { sim.step(in); in.gear = kGearKeep; }, [&] { return sim.physics().timing(); },
                               [&] { sim.physics().reset_timing(); }, o.steps);
  BareOdeCar bare(ground, sim.chassis_build(), sim.wheel_builds(), car.front.spring_rate, car.front.damper_bump,
                  s.solver);
  const double h = 1.0 / s.rate_hz;
  bare.set_rolling_speed(20.0);
  const auto base = time_steps(
      [&] {
        for (int k = 0; k < s.substeps; ++k) bare.step(h / s.substeps, 20.0 / car.rear_tire.radius);
      },
      [&] { return bare.timing(); }, [&] { bare.reset_timing(); }, o.steps);
  std::printf("step cost at %.0f Hz x %d substeps on %s (%zu triangles), %s, cruising at 20 m/s (%d steps each)\n",
              s.rate_hz, s.substeps, ground.name.c_str(), ground.triangle_count(), o.sim.solver.c_str(), o.steps);
  print_cost("apex car", ours, h);
  print_cost("bare ODE", base, h);
  std::printf("  ratio apex / bare ODE: %.2f (target <= 1.5)\n", ours.total.median / base.total.median);
}

int run(const BenchOptions& o) {
  const CarParams car = load_car(o.sim.car);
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
  const Command stability = add_bench_stability_command(*bench);
  const Command soak = add_bench_soak_command(*bench);
  const CLI::App* soak_cmd = bench->get_subcommand("soak");
  return [o, step, stability, soak, soak_cmd] {
    if (step->parsed()) return run(*o);
    return soak_cmd->parsed() ? soak() : stability();
  };
}

}  // namespace apex
