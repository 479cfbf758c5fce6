// apex bench soak: long simulated driving at 1 kHz on the default circuit, laps by the driver model alternating
// with stretches of random inputs (the car reset where it last stood on its wheels when they take it off the
// track), watching for the slow faults a short test cannot see: a NaN, memory that grows, a step that gets slower.
// Issue 13's soak: one hour (`--duration-s 3600`), and a 2-minute version in CTest.
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <random>
#include <vector>

#include "app/commands.h"
#include "app/paths.h"
#include "app/sim_options.h"
#include "app/track_options.h"
#include "io/car_loader.h"
#include "sim/lap.h"
#include "sim/simulation.h"

namespace apex {
namespace {

struct SoakOptions {
  SimOptions sim;
  TrackOptions track;
  double duration = 3600.0;  // [s] simulated
  unsigned seed = 1;
};

double resident_mb() {
  std::ifstream f("/proc/self/statm");
  long pages = 0, resident = 0;
  f >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

struct Window {
  double t_end = 0, rss_mb = 0, p50_us = 0, p99_us = 0;
  long resets = 0;
};

int run(const SoakOptions& o) {
  const CarParams car = load_car(o.sim.car);
  TrackOptions to = o.track;
  if (to.file.empty()) to.file = default_track_path();
  const LoadedTrack t = to.load();
  Simulation sim(car, t.track.ground, o.sim.settings());
  const double window_s = std::clamp(o.duration / 12.0, 10.0, 300.0);
  std::vector<Window> windows;
  std::vector<double> step_us;
  long nan_steps = 0, resets = 0, laps = 0;
  auto last = std::chrono::steady_clock::now();
  double next_window = window_s;
  // After every step: its wall time, a NaN check, and the window's statistics when one is full.
  const auto observe = [&](const SimSnapshot& s) {
    const auto now = std::chrono::steady_clock::now();
    step_us.push_back(std::chrono::duration<double, std::micro>(now - last).count());
    last = now;
    const auto& c = s.chassis;
    if (!std::isfinite(c.position.squaredNorm() + c.velocity.squaredNorm() + c.angular_velocity.squaredNorm()))
      ++nan_steps;
    if (s.time >= next_window) {
      std::sort(step_us.begin(), step_us.end());
      Window w;
      w.t_end = s.time;
      w.rss_mb = resident_mb();
      w.p50_us = step_us[step_us.size() / 2];
      w.p99_us = step_us[step_us.size() * 99 / 100];
      w.resets = resets;
      windows.push_back(w);
      std::printf("  t = %7.0f s  rss %7.1f MB  step p50 %6.1f us  p99 %6.1f us  laps %ld  resets %ld\n", w.t_end,
                  w.rss_mb, w.p50_us, w.p99_us, laps, resets);
      std::fflush(stdout);
      step_us.clear();
      next_window += window_s;
    }
    return s.time < o.duration && nan_steps == 0;
  };
  std::printf("soak: %s on %s, %.0f Hz, %.0f s simulated, windows of %.0f s\n", car.name.c_str(),
              t.track.ground.name.c_str(), o.sim.hz, o.duration, window_s);
  // Driving stretches of at most half the run (60 s to 15 min): the 2-minute soak sees random inputs too.
  const double stretch = std::clamp(o.duration / 2.0, 60.0, 900.0);
  double stretch_end = 0.0;
  const auto drive = [&](const SimSnapshot& s) { return observe(s) && s.time < stretch_end; };
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  while (sim.snapshot().time < o.duration && nan_steps == 0) {
    // Laps by the driver model for a stretch.
    stretch_end = sim.snapshot().time + stretch;
    while (sim.snapshot().time < stretch_end && nan_steps == 0 && run_lap(sim, LapSettings{}, drive).completed) ++laps;
    // 20 s of random inputs, new every 0.5 s; the watchdog's reports reset the car.
    DriverInputs in;
    const long steps = std::lround(20.0 * o.sim.hz), hold = std::max(1L, std::lround(0.5 * o.sim.hz));
    for (long i = 0; i < steps && sim.snapshot().time < o.duration && nan_steps == 0; ++i) {
      if (i % hold == 0) {
        in.throttle = unit(rng) < 0.6 ? unit(rng) : 0.0;
        in.brake = in.throttle == 0.0 && unit(rng) < 0.5 ? unit(rng) : 0.0;
        in.steer_angle = (unit(rng) - 0.5) * 1.0;
        in.handbrake = unit(rng) < 0.05 ? 1.0 : 0.0;
      }
      const uint32_t status = sim.step(in);
      if (!observe(sim.snapshot())) break;
      if (status != kStepOk) {
        sim.reset_car(sim.last_valid_pose());
        ++resets;
      }
    }
    sim.reset_car(sim.last_valid_pose());  // back on the track for the next lap
    ++resets;
  }
  // Verdicts: no NaN; memory flat after the first window (warm-up); the step's p99 of the second half of the run
  // not above 1.5x that of the first half (medians over windows: a trend, not one noisy window).
  bool ok = nan_steps == 0 && windows.size() >= 2;
  const double growth = windows.size() >= 2 ? windows.back().rss_mb - windows.front().rss_mb : 0.0;
  std::vector<double> first, second;
  for (size_t i = 0; i < windows.size(); ++i) (i < windows.size() / 2 ? first : second).push_back(windows[i].p99_us);
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
  };
  const double p99_ratio = median(first) > 0 ? median(second) / median(first) : 0.0;
  const auto verdict = [](bool pass) { return pass ? "ok" : "FAIL"; };
  std::printf("NaN steps: %ld (must be 0): %s\n", nan_steps, verdict(nan_steps == 0));
  std::printf("memory growth after the first window: %.1f MB (must be <= 8): %s\n", growth, verdict(growth <= 8.0));
  std::printf("step p99, second half over first half: %.2f (must be <= 1.5): %s\n", p99_ratio,
              verdict(p99_ratio <= 1.5));
  std::printf("laps completed: %ld, resets: %ld\n", laps, resets);
  ok = ok && growth <= 8.0 && p99_ratio <= 1.5;
  std::printf("soak: %s\n", ok ? "PASS" : "FAIL");
  return ok ? 0 : 1;
}

}  // namespace

Command add_bench_soak_command(CLI::App& bench) {
  auto o = std::make_shared<SoakOptions>();
  CLI::App* cmd = bench.add_subcommand("soak", "long driving at 1 kHz: laps and random inputs; NaN, memory growth and "
                                                "step time p99 over the run");
  o->sim.hz = 1000.0;
  o->sim.add_to(*cmd);
  o->track.add_to(*cmd);
  cmd->add_option("--duration-s", o->duration, "simulated time [s] (3600: the one-hour soak)")
      ->capture_default_str()->check(CLI::Range(20.0, 1e6));
  cmd->add_option("--seed", o->seed, "random inputs' seed")->capture_default_str();
  return [o] { return run(*o); };
}

}  // namespace apex
