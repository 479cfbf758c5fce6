// Cost of one physics step at 1 kHz on a flat 10k-triangle ground: the full apex car (Magic Formula tires, implicit
// driveline, suspension, aero) against bare ODE with the same five bodies, joints and contacts (ODE friction), and
// against the same car on Pacejka '89 tires. Targets: ours <= 1.5 x bare ODE, real-time factor >= 30 at 1 kHz on
// one core (issue 2); MF 6.1 tires <= 1.2 x '89 tires (issue 12). Results: bench/README.md.
#include <benchmark/benchmark.h>

#include "io/car_loader.h"
#include "sim/simulation.h"
#include "step_cost.h"

namespace {

apex::CarParams car() { return apex::load_car(std::string(APEX_SOURCE_DIR) + "/params/cars/corvette_c5.toml"); }

void BM_ApexStep_1kHz_Cruise(benchmark::State& state) { apex::bench::cruise_1khz(state, car(), apex::bench::bench_ground()); }
BENCHMARK(BM_ApexStep_1kHz_Cruise)->Unit(benchmark::kMicrosecond);

// The same car on Pacejka '89 tires: the report's coefficient set with the slip-vector combined slip, scaled to
// the C5's grip as its tires were before the Magic Formula (friction scale 0.62), on the C5's wheel geometry.
void BM_ApexStep_1kHz_Cruise_Pacejka89Tires(benchmark::State& state) {
  apex::CarParams c = car();
  for (apex::TireParams* t : {&c.front_tire, &c.rear_tire}) {
    apex::TireParams p = apex::load_tire(std::string(APEX_SOURCE_DIR) + "/params/tires/report_2010.toml");
    p.combined_slip = apex::CombinedSlip::kSlipVector;
    p.friction_scale = 0.62;
    p.radius = t->radius;
    p.width = t->width;
    p.mass = t->mass;
    p.spin_inertia = t->spin_inertia;
    p.vertical_stiffness = t->vertical_stiffness;
    p.vertical_damping = t->vertical_damping;
    *t = p;
  }
  apex::bench::cruise_1khz(state, c, apex::bench::bench_ground());
}
BENCHMARK(BM_ApexStep_1kHz_Cruise_Pacejka89Tires)->Unit(benchmark::kMicrosecond);

void BM_BareOdeStep_1kHz(benchmark::State& state) {
  const apex::CarParams c = car();
  apex::SimSettings s;
  s.rate_hz = 1000.0;
  apex::Simulation ref(c, apex::bench::bench_ground(), s);  // only to get the same bodies
  apex::BareOdeCar bare(apex::bench::bench_ground(), ref.chassis_build(), ref.wheel_builds(), c.front.spring_rate,
                        c.front.damper_bump, s.solver);
  for (auto _ : state) bare.step(1e-3, 20.0 / c.rear_tire.radius);
  state.counters["real_time_factor"] =
      benchmark::Counter(1e-3 * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BareOdeStep_1kHz)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
