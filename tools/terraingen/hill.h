// The natural ground of the example terrain: a hill (a Gaussian, 200 m high) with fractal value noise on it, and
// the sampled height grid that becomes the height map.
#pragma once

#include <cstdint>
#include <vector>

namespace terraingen {

// [m] natural ground height at (x, y) [m]; the summit is at the origin.
double natural_height(double x, double y);

// Heights on a square grid of `samples` x `samples`, `cell` [m] apart, centred on the origin, in the height map's
// order: row 0 is the northern edge (largest y), column 0 the western (smallest x).
struct Grid {
  int samples = 0;
  double cell = 0;
  std::vector<double> z;  // [m]
  double x(int column) const { return (column - 0.5 * (samples - 1)) * cell; }
  double y(int row) const { return (0.5 * (samples - 1) - row) * cell; }
  double& at(int column, int row) { return z[static_cast<std::size_t>(row) * samples + column]; }
};

Grid sample_natural(int samples, double cell);

}  // namespace terraingen
