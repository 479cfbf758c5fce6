#include "io/keyboard_loader.h"

#include "core/units.h"
#include "io/toml_reader.h"

namespace apex {

KeyBindings load_key_bindings(const std::string& path) {
  const TomlTable root = TomlTable::load(path);
  KeyBindings b;
  b.file = path;
  const TomlTable keys = root.sub("keys");
  for (int a = 0; a < kNumKeyActions; ++a) {
    // Each action: one key name or a list of them.
    if (!keys.has(kKeyActionNames[a])) {
      if (a >= kFirstOptionalKeyAction) {  // a file from before the optional keys: their defaults
        b.keys[a].push_back(kDefaultOptionalKeys[a - kFirstOptionalKeyAction]);
        b.lines[a].push_back(0);
        continue;
      }
      keys.string(kKeyActionNames[a]);  // records the missing key for finish()
      continue;
    }
    const std::string k = kKeyActionNames[a];
    std::vector<std::string> names;
    try {
      names = {keys.string(k)};
    } catch (const InputError&) {
      names = keys.string_array(k);
    }
    for (const std::string& n : names) {
      if (n.empty()) keys.fail(k, "a key name must not be empty");
      b.keys[a].push_back(n);
      b.lines[a].push_back(keys.line_of(k));
    }
  }
  const TomlTable s = root.sub("steering");
  b.steering.rate_standstill = units::deg_to_rad(s.number("rate_at_rest_deg_per_s", Range::greater_than(0.0)));
  b.steering.rate_half_speed = s.number("rate_half_speed_m_per_s", Range::greater_than(0.0));
  b.steering.return_rate = s.number("return_rate", Range::greater_than(0.0));
  b.steering.lock = units::deg_to_rad(s.number("lock_deg", Range::closed(30.0, 1800.0)));
  b.steering.pedal_rate = s.number("pedal_rate_per_s", Range::greater_than(0.0));
  root.finish();
  return b;
}

}  // namespace apex
