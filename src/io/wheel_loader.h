// params/input/wheel.toml: devices, axes, buttons and force feedback of a steering wheel set (schema in
// docs/input.md). Strict: unknown keys, wrong types and out-of-range values are file:line: key: message errors.
#pragma once
#include <string>

#include "sim/wheel_mapping.h"

namespace apex {

WheelMapping load_wheel_mapping(const std::string& path);
/// Writes a mapping in the same schema (load_wheel_mapping reads back the same values). Throws InputError when the
/// file cannot be written.
void save_wheel_mapping(const WheelMapping& m, const std::string& path);

}  // namespace apex
