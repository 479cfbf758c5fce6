#include "app/weight_transfer_report.h"

#include "core/frame.h"
#include "core/units.h"

namespace apex {

void print_weight_transfer(std::FILE* f, const WeightTransferRecorder& rec) {
  const WeightTransferRecorder::Window w = rec.peak_window();
  if (!w.ok) { std::fprintf(f, "weight transfer: run too short to analyse\n"); return; }
  const double g = units::kStandardGravity;
  std::fprintf(f, "weight transfer, mean over t = %.2f..%.2f s (ax %.3f g, ay %.3f g, %.1f km/h), CG height %.3f m\n",
               w.t0, w.t1, w.ax / g, w.ay / g, units::m_per_s_to_kmh(w.vx), rec.model().cg_height());
  std::fprintf(f, "  %-5s %-10s %9s %9s %9s %9s %9s %9s %9s %9s\n", "wheel", "", "total", "static", "aero", "longit.",
               "lateral", "springs", "ARB", "geometric");
  for (int i = 0; i < kNumWheels; ++i) {
    for (int k = 0; k < 2; ++k) {
      const WheelLoadParts& p = k == 0 ? w.simulated[i] : w.closed[i];
      std::fprintf(f, "  %-5s %-10s %9.0f %9.0f %9.0f %9.0f %9.0f %9.0f %9.0f %9.0f\n", k == 0 ? kWheelSuffix[i] : "",
                   k == 0 ? "simulated" : "closed", p.total, p.static_load, p.aero, p.longitudinal, p.lateral, p.springs,
                   p.arb, p.geometric);
    }
  }
  std::fprintf(f, "  [N]; closed form: longitudinal m h ax / L, lateral by roll stiffness (docs/analysis.md)\n");
}

}  // namespace apex
