// apex bench step: microseconds per physics step of the full car against bare ODE with the same bodies, in one
// run (the ratio is what matters; absolute times depend on the machine). The same measurement as
// bench/bench_step.cpp (Google Benchmark); results are recorded in bench/README.md.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

#include "app/commands.h"
#include "app/sim_options.h"
#include "io/car_loader.h"
#include "physics/bare_ode_car.h"

namespace apex {
namespace {

struct BenchOptions {
  SimOptions sim;
  int steps = 20000;
};

template <class F>
std::pair<double, double> time_steps(F step, int n) {  // median and p95 [us] over batches of 100 steps
  std::vector<double> us;
  for (int b = 0; b < n / 100; ++b) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < 100; ++i) step();
    const auto t1 = std::chrono::steady_clock::now();
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() / 100.0);
  }
  std::sort(us.begin(), us.end());
  return {us[us.size() / 2], us[us.size() * 95 / 100]};
}

int run(const BenchOptions& o) {
  const CarParams car = load_car(o.sim.car);
  const SimSettings s = o.sim.settings();
  const GroundMesh ground = make_flat_grid(400.0, 71);
  Simulation sim(car, ground, s);
  sim.set_initial_speed(20.0, 3);
  DriverInputs in;
  in.gear = 3;
  in.throttle = 0.3;
  const auto ours = time_steps([&] { sim.step(in); in.gear = kGearKeep; }, o.steps);
  BareOdeCar bare(ground, sim.chassis_build(), sim.wheel_builds(), car.front.spring_rate, car.front.damper_bump,
                  s.solver);
  const double h = 1.0 / s.rate_hz;
  const auto base = time_steps([&] { bare.step(h, 20.0 / car.rear_tire.radius); }, o.steps);
  std::printf("step cost at %.0f Hz on a flat %zu-triangle ground, %s (%d steps each)\n", s.rate_hz,
              ground.triangle_count(), o.sim.solver.c_str(), o.steps);
  std::printf("  apex car : median %.2f us, p95 %.2f us, real-time factor %.0fx\n", ours.first, ours.second,
              1e6 * h / ours.first);
  std::printf("  bare ODE : median %.2f us, p95 %.2f us, real-time factor %.0fx\n", base.first, base.second,
              1e6 * h / base.first);
  std::printf("  ratio apex / bare ODE: %.2f (target <= 1.5)\n", ours.first / base.first);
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
  step->add_option("--steps", o->steps, "steps to time for each car")->capture_default_str()->check(CLI::Range(100, 10000000));
  return [o] { return run(*o); };
}

}  // namespace apex
