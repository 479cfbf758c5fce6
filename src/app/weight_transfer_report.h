// `apex run SCENARIO.toml --analyze weight-transfer`: prints the load decomposition recorded by
// WeightTransferRecorder (sim/weight_transfer), per wheel, averaged over the 0.5 s at the run's peak acceleration,
// next to the steady-state closed form at the same mean accelerations.
#pragma once
#include <cstdio>

#include "sim/weight_transfer.h"

namespace apex {

void print_weight_transfer(std::FILE* f, const WeightTransferRecorder& rec);

}  // namespace apex
