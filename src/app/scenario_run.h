// Running a scenario file: the ground it names (or the maneuver's default, or the default circuit for a flying
// lap), the car, the maneuver, telemetry to CSV, and the headline results printed as a table. Shared by
// `apex run SCENARIO.toml`, `apex validate` and `apex sweep`.
#pragma once
#include <cstdio>
#include <string>

#include "io/scenario_loader.h"
#include "sim/maneuver.h"

namespace apex {

/// The ground a scenario drives on, placed for its maneuver; `where` gets its name for printing.
GroundMesh scenario_ground(const Scenario& sc, std::string& where);

struct ScenarioRun {
  ManeuverResult result;
  std::string where;      ///< ground or track name
  size_t telemetry_rows = 0;  ///< complete rows in the telemetry file
  std::string telemetry_error;  ///< the writer's failure ("" = none): the run stopped there
};

/// Runs `sc` with `car` (the scenario's car, possibly changed by a sweep). Telemetry goes to csv_path unless it
/// is empty. `stop` is polled before every step (Ctrl-C); a telemetry write failure stops the run too.
ScenarioRun run_scenario(const Scenario& sc, const CarParams& car, const std::string& csv_path,
                         const StopRequest& stop = {}, const StepObserver& extra = {});

/// The car file a scenario uses (its `car`, or the default car).
std::string scenario_car_path(const Scenario& sc);

/// "  name ..... value unit" lines.
void print_metrics(std::FILE* f, const ManeuverResult& r);

}  // namespace apex
