// Loads one tire: a tire TOML (params/tires/*.toml) with the Pacejka '89 set or naming a .tir file for the Magic
// Formula, or a .tir file directly (the wheel assembly's mass and spin inertia are then the tyre's [INERTIA] ones).
// Keys and units: docs/params.md and docs/tires.md. Errors are apex::InputError "file:line: key: message".
#pragma once
#include <string>

#include "io/tir_reader.h"
#include "vehicle/tire_params.h"

namespace apex {

/// Loads a tire file (.toml, or .tir by its extension); `report` receives what the .tir reader defaulted.
TireParams load_tire(const std::string& path, TirReport* report = nullptr);

/// Throws InputError unless the tire can be mounted on a car (a .tir named directly must give its mass and IYY).
void check_tire_for_a_car(const TireParams& p);

}  // namespace apex
