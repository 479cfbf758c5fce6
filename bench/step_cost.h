// Step-cost measurement shared by bench/bench_step.cpp and `apex bench step`: ours vs bare ODE, same bodies.
#pragma once
#include <chrono>
#include <vector>

#include "physics/bare_ode_car.h"
#include "sim/simulation.h"

namespace apex::bench {

/// The benchmark ground: flat, 10,082 triangles (71 x 71 quads over 400 m).
inline GroundMesh bench_ground() { return make_flat_grid(400.0, 71); }

}  // namespace apex::bench
