#include "app/scenario_run.h"

#include <memory>

#include "app/paths.h"
#include "app/track_options.h"
#include "io/car_loader.h"
#include "io/telemetry_csv.h"

namespace apex {

std::string scenario_car_path(const Scenario& sc) { return sc.car.empty() ? default_car_path() : sc.car; }

GroundMesh scenario_ground(const Scenario& sc, std::string& where) {
  const ManeuverKind k = sc.maneuver.kind;
  std::string track = sc.track;
  if (track.empty() && sc.ground.empty() && k == ManeuverKind::kFlyingLap) track = default_track_path();
  if (!track.empty()) {
    TrackOptions t;
    t.file = track;
    t.area = sc.area;
    GroundMesh g = t.load().track.ground;
    where = g.name;
    return g;
  }
  std::string name = sc.ground.empty() ? default_ground_for(k) : sc.ground;
  if (name.empty()) name = "flat";
  GroundMesh g = make_ground(name);
  place_for_maneuver(k, g);
  where = name;
  return g;
}

ScenarioRun run_scenario(const Scenario& sc, const CarParams& car, const std::string& csv_path,
                         const StopRequest& stop, const StepObserver& extra) {
  ScenarioRun out;
  try {
    check_maneuver(car, sc.maneuver);  // before a telemetry file is opened
  } catch (const InputError& e) {
    Error named = e.error();
    named.file = sc.file;
    named.line = sc.maneuver.steer_line;
    throw InputError(named);
  }
  const GroundMesh ground = scenario_ground(sc, out.where);
  Simulation sim(car, ground, sc.settings);
  std::unique_ptr<TelemetryWriter> csv;
  if (!csv_path.empty()) {
    TelemetrySelection sel;
    sel.channels = sc.channels;
    sel.rate_hz = sc.telemetry_rate;
    sel.origin = sc.channels_origin.empty() ? sc.file + ": telemetry.channels" : sc.channels_origin;
    csv = open_telemetry(csv_path, sel);
  }
  const StepObserver observe = [&](const SimSnapshot& s) {
    if (csv) csv->write(s);
    if (extra) extra(s);
  };
  const StopRequest stop_or_failed = [&] { return (stop && stop()) || (csv && csv->failed()); };
  out.result = run_maneuver(sim, sc.maneuver, observe, stop_or_failed);
  if (csv) {
    csv->close();
    out.telemetry_rows = csv->rows();
    out.telemetry_error = csv->error();
  }
  return out;
}

void print_metrics(std::FILE* f, const ManeuverResult& r) {
  for (const Metric& m : r.metrics) {
    std::string dots(std::max<int>(2, 52 - static_cast<int>(m.name.size())), '.');
    std::fprintf(f, "  %s %s %10.4g %s\n", m.name.c_str(), dots.c_str(), m.value, m.unit.c_str());
  }
}

}  // namespace apex
