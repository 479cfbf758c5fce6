// Scenario files for `apex run SCENARIO.toml` (scenarios/, docs/scenarios.md): the car, the ground (a built-in
// one or a mesh track), the physics rate and solver, one maneuver (sim/maneuver.h) with its settings, and where
// the telemetry goes. Paths in the file are relative to the file. Strict: unknown keys, missing keys, bad values
// are InputError "file:line: key: message".
#pragma once
#include <string>
#include <vector>

#include "io/inputs_loader.h"
#include "sim/maneuver.h"
#include "sim/simulation.h"

namespace apex {

struct Scenario {
  std::string file;           ///< the scenario file as given
  std::string name;           ///< its `name`, or the file's stem
  std::string car;            ///< car file path ("" = the default car)
  std::string ground;         ///< built-in ground name ("" = the maneuver's default, or the track)
  std::string track;          ///< mesh track path ("" = none)
  std::string area;           ///< track sidecar test area ("" = the track's spawn)
  SimSettings settings;
  std::string solver_text = "world";  ///< as written (for printing)
  ManeuverSpec maneuver;
  std::string inputs_file;    ///< kInputs: the [[keyframe]] file (resolved)
  InputSchedule inputs;       ///< kInputs: its schedule (maneuver.inputs reads it; check_gears once the car is known)
  std::string telemetry_csv;  ///< "" = SCENARIO_STEM.csv in the current directory
  double telemetry_rate = 0;  ///< [Hz] 0 = every step
  std::vector<std::string> channels;  ///< telemetry channel selection (column names or prefixes); empty = all
  std::string channels_origin;        ///< what errors about `channels` name: "FILE:LINE: telemetry.channels"
  /// Plots drawn after the run next to the telemetry (STEM_KIND.png): "gg", "wheel-load", "understeer",
  /// "time:CHANNEL,..." (app/plot.h).
  std::vector<std::string> plots;
};

/// Loads and validates a scenario file (the inputs file of a kInputs scenario too). Throws InputError.
Scenario load_scenario(const std::string& path);

}  // namespace apex
