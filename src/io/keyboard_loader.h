// params/input/keyboard.toml: key bindings (SDL key names, validated by the window against SDL's list) and the
// keyboard steering's rates. Strict like every apex file.
#pragma once
#include <string>

#include "sim/keyboard_driver.h"

namespace apex {

KeyBindings load_key_bindings(const std::string& path);

}  // namespace apex
