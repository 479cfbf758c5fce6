// Tracks (issue 3): the cost of a step with the car on a 1M-triangle mesh against the flat 10k-triangle bench
// ground (target <= 1.3x), and the time to load a track file and make it collision-ready. Load time and peak
// memory for 100k / 1M / 5M triangles in separate processes: bench/track_load.sh. Results: bench/README.md.
#include <benchmark/benchmark.h>

#include <cmath>

#include "io/car_loader.h"
#include "physics/world.h"
#include "sim/simulation.h"
#include "step_cost.h"

namespace {

apex::CarParams car() { return apex::load_car(std::string(APEX_SOURCE_DIR) + "/params/cars/corvette_c5.toml"); }

// A 2 km square of about 1M triangles (708 x 708 quads, 2.8 m cells) with the same gentle undulation as
// bench/make_grid_mesh (+-2 m): a big track's collision tree, with the car touching non-flat triangles.
apex::GroundMesh mesh_1m() {
  apex::GroundMesh g = apex::make_flat_grid(2000.0, 708);
  for (size_t i = 0; i < g.vertices.size(); i += 3) {
    const double x = g.vertices[i], y = g.vertices[i + 1];
    g.vertices[i + 2] = 2.0 * std::sin(x / 97.0) * std::cos(-y / 131.0);
  }
  return g;
}

void BM_ApexStep_1kHz_Flat10k(benchmark::State& state) {
  apex::bench::cruise_1khz(state, car(), apex::bench::bench_ground());
}
BENCHMARK(BM_ApexStep_1kHz_Flat10k)->Unit(benchmark::kMicrosecond);

void BM_ApexStep_1kHz_Mesh1M(benchmark::State& state) {
  static const apex::GroundMesh g = mesh_1m();
  apex::bench::cruise_1khz(state, car(), g);
}
BENCHMARK(BM_ApexStep_1kHz_Mesh1M)->Unit(benchmark::kMicrosecond);

// ODE's collision build of the 1M-triangle ground (the larger part of a track's load time).
void BM_CollisionBuild_Mesh1M(benchmark::State& state) {
  static const apex::GroundMesh g = mesh_1m();
  for (auto _ : state) {
    apex::PhysicsWorld w(g, apex::SolverSettings{});
    benchmark::DoNotOptimize(&w);
  }
}
BENCHMARK(BM_CollisionBuild_Mesh1M)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
