// Shared helpers for the simulation tests: the shipped default car and a few measurements on a running sim.
#pragma once
#include <string>

#include "core/units.h"
#include "io/car_loader.h"
#include "sim/demo.h"
#include "sim/simulation.h"

namespace apex::test {

inline std::string source_path(const std::string& rel) { return std::string(APEX_SOURCE_DIR) + "/" + rel; }
inline CarParams c5() { return load_car(source_path("params/cars/corvette_c5.toml")); }
inline SimSettings at_rate(double hz, int substeps = 1) {
  SimSettings s;
  s.rate_hz = hz;
  s.substeps = substeps;
  return s;
}
inline constexpr double g0 = units::kStandardGravity;

/// Mean over `t` seconds of a per-step quantity while stepping with fixed inputs.
template <class F>
double mean_over(Simulation& sim, const DriverInputs& in, double t, F f) {
  const long n = std::lround(t / sim.dt());
  double sum = 0.0;
  for (long i = 0; i < n; ++i) {
    sim.step(in);
    sum += f(sim.snapshot());
  }
  return sum / n;
}

}  // namespace apex::test
