#include "sim/race_start.h"

#include <algorithm>
#include <cmath>

namespace apex {

double StartLights::draw_hold(uint64_t seed, double min, double max) {
  // A 64-bit LCG (Knuth's MMIX constants, as make_field) on its own stream (the seed mixed with a constant), so
  // the hold does not repeat the field's first skill draw; its top 53 bits as a uniform in [0, 1).
  uint64_t x = (seed ^ 0x9e3779b97f4a7c15ull) * 6364136223846793005ull + 1442695040888963407ull;
  x = x * 6364136223846793005ull + 1442695040888963407ull;
  const double u = static_cast<double>(x >> 11) / 9007199254740992.0;
  return min + u * (max - min);
}

int StartLights::lit(double t) const {
  if (out(t)) return 0;
  return std::clamp(static_cast<int>(std::floor(t / kInterval + 1e-9)), 0, kLights);
}

}  // namespace apex
