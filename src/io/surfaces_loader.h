// params/surfaces.toml: which ground surface a track's material or node name maps to, and each surface's friction
// and rolling-resistance scales.
#pragma once
#include <string>
#include <vector>

#include "track/ground.h"

namespace apex {

struct SurfaceRule {
  Surface surface;
  std::vector<std::string> patterns;  ///< lower case; a name matches when it contains one
};

struct SurfaceTable {
  std::vector<SurfaceRule> rules;     ///< in file order: the first matching rule wins
  int default_index = 0;              ///< surface for names no rule matches
  /// Index of the first rule whose pattern occurs in `name` (case-insensitive), or -1.
  int match(const std::string& name) const;
  /// Index of the surface called `name` exactly, or -1.
  int find(const std::string& name) const;
  std::vector<Surface> surfaces() const;
};

/// Loads a surfaces file strictly (unknown keys, duplicates and bad values are InputErrors with file:line: key).
SurfaceTable load_surfaces(const std::string& path);

}  // namespace apex
