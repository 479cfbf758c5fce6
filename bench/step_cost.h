// Step-cost helpers shared by bench/bench_step.cpp and bench/bench_track.cpp (Google Benchmark).
#pragma once
#include <benchmark/benchmark.h>

#include <chrono>
#include <vector>

#include "physics/bare_ode_car.h"
#include "sim/simulation.h"

namespace apex::bench {

/// The benchmark ground: flat, 10,082 triangles (71 x 71 quads over 400 m).
inline GroundMesh bench_ground() { return make_flat_grid(400.0, 71); }

/// The apex car cruising at 20 m/s in 3rd at 1 kHz on `ground`, one step per benchmark iteration; reports the
/// real-time factor (simulated seconds per wall second).
inline void cruise_1khz(benchmark::State& state, const CarParams& car, const GroundMesh& ground) {
  SimSettings s;
  s.rate_hz = 1000.0;
  Simulation sim(car, ground, s);
  sim.set_initial_speed(20.0, 3);
  DriverInputs in;
  in.gear = 3;
  in.throttle = 0.3;
  for (auto _ : state) {
    sim.step(in);
    in.gear = kGearKeep;
  }
  state.counters["triangles"] = static_cast<double>(ground.triangle_count());
  state.counters["real_time_factor"] = benchmark::Counter(1e-3 * state.iterations(), benchmark::Counter::kIsRate);
}

}  // namespace apex::bench
