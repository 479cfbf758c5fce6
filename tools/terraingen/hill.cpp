#include "hill.h"

#include <cmath>

namespace terraingen {
namespace {

// Integer hash to [0, 1): deterministic on every platform (no library random engine, whose distributions differ
// between standard libraries).
double hash01(int i, int j, int octave) {
  std::uint32_t h = static_cast<std::uint32_t>(i) * 0x8da6b343u ^ static_cast<std::uint32_t>(j) * 0xd8163841u ^
                    static_cast<std::uint32_t>(octave) * 0xcb1ab31fu;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return (h & 0xffffffu) / 16777216.0;
}

// Value noise in [-1, 1] with a C1 (smoothstep) blend between lattice points one unit apart.
double value_noise(double x, double y, int octave) {
  const double fx = std::floor(x), fy = std::floor(y);
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  const double u = x - fx, v = y - fy;
  const double su = u * u * (3 - 2 * u), sv = v * v * (3 - 2 * v);
  const double a = hash01(i, j, octave), b = hash01(i + 1, j, octave), c = hash01(i, j + 1, octave),
               d = hash01(i + 1, j + 1, octave);
  return 2.0 * (a + (b - a) * su + (c - a) * sv + (a - b - c + d) * su * sv) - 1.0;
}

}  // namespace

double natural_height(double x, double y) {
  constexpr double kHill = 200.0, kSigma = 300.0;  // [m] height and spread of the hill
  const double r2 = x * x + y * y;
  double z = 15.0 + kHill * std::exp(-r2 / (2 * kSigma * kSigma));
  // Five octaves of noise from a 320 m wavelength, amplitude halving each time: 25 m of undulation in all.
  double amp = 12.0, wave = 320.0;
  for (int o = 0; o < 5; ++o, amp *= 0.5, wave *= 0.5) z += amp * value_noise(x / wave, y / wave, o);
  return z;
}

Grid sample_natural(int samples, double cell) {
  Grid g;
  g.samples = samples;
  g.cell = cell;
  g.z.resize(static_cast<std::size_t>(samples) * samples);
  for (int r = 0; r < samples; ++r)
    for (int c = 0; c < samples; ++c) g.at(c, r) = natural_height(g.x(c), g.y(r));
  return g;
}

}  // namespace terraingen
