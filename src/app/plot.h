// Plots of telemetry files drawn by gnuplot (`apex plot`, and the plots a scenario asks for).
#pragma once
#include <string>
#include <vector>

#include "vehicle/car_params.h"

namespace apex {

/// For kind "tire": the car whose tire curve is drawn under one wheel's operating points.
struct TirePlot {
  const CarParams* car = nullptr;
  std::string wheel = "fl";
};

/// Draws `kind` ("time": `channels` against time; "gg": longitudinal vs lateral g; "wheel-load": the four Fz
/// against time; "understeer": mean front road-wheel steer vs lateral g; "tire": a wheel's (slip angle, Fy)
/// points over its Pacejka curve) from a telemetry file to `out` (.png or .svg). Throws InputError for unknown
/// kinds or channels, a bad extension, or a gnuplot failure.
void draw_plot(const std::string& telemetry, const std::string& kind, const std::vector<std::string>& channels,
               const std::string& out, const std::string& title = "", const TirePlot& tire = {});

}  // namespace apex
