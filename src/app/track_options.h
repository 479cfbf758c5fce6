// Options every verb that loads a mesh track shares: the file, its up axis and scale, the surfaces file, and a
// spawn override (a point, or a named test area of the track's sidecar).
#pragma once
#include <string>
#include <vector>

#include "assets/track_loader.h"

namespace CLI {
class App;
}

namespace apex {

struct TrackOptions {
  std::string file;      ///< mesh file; "" = none (verbs decide: built-in ground or the default track)
  std::string up;        ///< --up override
  double scale = 0.0;    ///< --scale override [m per unit]
  std::string surfaces;  ///< --surfaces-file; "" = params/surfaces.toml
  std::string spawn;     ///< --spawn "x,y,z,heading_deg"
  std::string area;      ///< --area NAME

  /// Registers --track (unless `positional`, then FILE is the first positional argument) and the others.
  void add_to(CLI::App& cmd, bool positional = false);
  /// Loads `file` and applies --spawn / --area. Throws InputError.
  LoadedTrack load(bool render_data = false) const;
  /// Applies --spawn (x, y and z: above the ground the car starts there and drops) or --area (one of `areas`) to
  /// a ground, a track's or a built-in one. Throws InputError for a malformed point, an unknown area or no ground
  /// under the point.
  void apply_spawn(GroundMesh& g, const std::vector<TestArea>& areas) const;
};

}  // namespace apex
