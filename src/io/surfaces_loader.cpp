#include "io/surfaces_loader.h"

#include <algorithm>
#include <cctype>

#include "core/text.h"
#include "io/toml_reader.h"

namespace apex {

int SurfaceTable::match(const std::string& name) const {
  const std::string n = lower(name);
  for (size_t i = 0; i < rules.size(); ++i)
    for (const std::string& p : rules[i].patterns)
      if (n.find(p) != std::string::npos) return static_cast<int>(i);
  return -1;
}

int SurfaceTable::find(const std::string& name) const {
  for (size_t i = 0; i < rules.size(); ++i)
    if (rules[i].surface.name == name) return static_cast<int>(i);
  return -1;
}

std::vector<Surface> SurfaceTable::surfaces() const {
  std::vector<Surface> out;
  for (const SurfaceRule& r : rules) out.push_back(r.surface);
  return out;
}

SurfaceTable load_surfaces(const std::string& path) {
  const TomlTable root = TomlTable::load(path);
  SurfaceTable t;
  const std::string def = root.string("default");
  const std::vector<TomlTable> list = root.table_array("surface");
  for (const TomlTable& s : list) {
    SurfaceRule r;
    r.surface.name = s.string("name");
    for (const std::string& p : s.string_array("patterns")) r.patterns.push_back(lower(p));
    r.surface.friction = s.number("friction_scale", Range::greater_than(0.0));
    r.surface.rolling_resistance = s.number("rolling_resistance_scale", Range::at_least(0.0));
    const std::string kind = s.string_enum("kind", {"road", "runoff", "barrier"});
    r.surface.kind = kind == "road" ? SurfaceKind::kRoad : kind == "runoff" ? SurfaceKind::kRunoff : SurfaceKind::kBarrier;
    if (s.has("color_srgb")) {
      const std::vector<double> c = s.number_array("color_srgb", Range::closed(0.0, 1.0), 3);
      if (c.size() != 3) s.fail("color_srgb", "expected [r, g, b], each 0 to 1");
      r.surface.color_srgb = {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])};
    }
    t.rules.push_back(std::move(r));
  }
  root.finish();
  for (size_t i = 0; i < t.rules.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (t.rules[j].surface.name == t.rules[i].surface.name) {
        list[i].fail("name", "surface \"" + t.rules[i].surface.name + "\" is defined twice");
      }
    }
    for (const std::string& p : t.rules[i].patterns) {
      if (p.empty()) list[i].fail("patterns", "a pattern must not be empty (it would match every name)");
    }
  }
  t.default_index = t.find(def);
  if (t.default_index < 0) root.fail("default", "no surface is called \"" + def + "\"");
  return t;
}

}  // namespace apex
