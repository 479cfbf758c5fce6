#include "app/weight_transfer_report.h"

#include <cmath>

#include "core/frame.h"
#include "core/units.h"

namespace apex {
namespace {

// A value that rounds to zero at the table's precision prints as 0, not -0 (a -0.3 N lateral share on a straight).
double unsigned_zero(double x, double precision) { return std::fabs(x) < 0.5 * precision ? 0.0 : x; }

}  // namespace

void print_weight_transfer(std::FILE* f, const WeightTransferRecorder& rec) {
  const WeightTransferRecorder::Window w = rec.peak_window();
  if (!w.ok) { std::fprintf(f, "weight transfer: run too short to analyse\n"); return; }
  const double g = units::kStandardGravity;
  std::fprintf(f, "weight transfer, mean over t = %.2f..%.2f s (ax %.3f g, ay %.3f g, %.1f km/h), CG height %.3f m\n",
               w.t0, w.t1, unsigned_zero(w.ax / g, 1e-3), unsigned_zero(w.ay / g, 1e-3), units::m_per_s_to_kmh(w.vx),
               rec.model().cg_height());
  std::fprintf(f, "  %-5s %-10s %9s %9s %9s %9s %9s %9s %9s %9s\n", "wheel", "", "total", "static", "aero", "longit.",
               "lateral", "springs", "ARB", "geometric");
  for (int i = 0; i < kNumWheels; ++i) {
    for (int k = 0; k < 2; ++k) {
      const WheelLoadParts& p = k == 0 ? w.simulated[i] : w.closed[i];
      std::fprintf(f, "  %-5s %-10s %9.0f %9.0f %9.0f %9.0f %9.0f %9.0f %9.0f %9.0f\n", k == 0 ? kWheelSuffix[i] : "",
                   k == 0 ? "simulated" : "closed", unsigned_zero(p.total, 1), unsigned_zero(p.static_load, 1),
                   unsigned_zero(p.aero, 1), unsigned_zero(p.longitudinal, 1), unsigned_zero(p.lateral, 1),
                   unsigned_zero(p.springs, 1), unsigned_zero(p.arb, 1), unsigned_zero(p.geometric, 1));
    }
  }
  std::fprintf(f, "  [N]; closed form: longitudinal m h ax / L, lateral by roll stiffness (docs/analysis.md)\n");
}

}  // namespace apex
