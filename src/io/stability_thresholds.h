// Loads the pass limits of `apex bench stability` (bench/stability_thresholds.toml) strictly: unknown keys,
// missing keys and out-of-range values are InputError "file:line: key: message".
#pragma once
#include <string>

#include "sim/stability.h"

namespace apex {

StabilityThresholds load_stability_thresholds(const std::string& path);

}  // namespace apex
