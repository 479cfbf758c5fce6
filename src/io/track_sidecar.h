// The optional sidecar of a mesh track: MESH.toml next to MESH.gltf (same stem). Schema in docs/tracks.md.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "track/track.h"

namespace apex {

struct TrackSidecar {
  std::string file;                        ///< path of the sidecar that was read
  std::string name;
  std::optional<std::string> up_axis;      ///< "x", "y", "z", "-x", "-y", "-z"
  std::optional<double> scale;             ///< [m per mesh unit]
  std::vector<std::string> texture_paths;  ///< folders searched for textures after the mesh's, as paths from here
  bool has_spawn = false;
  Vec3 spawn_position{0, 0, 0};            ///< [m] world
  double spawn_heading = 0.0;              ///< [rad]
  bool has_start_finish = false;
  Gate start_finish;
  std::vector<Gate> sectors;
  bool centerline_closed = false;
  double road_width = 0.0;                 ///< [m]
  std::vector<Vec3> centerline;            ///< [m] world
  std::vector<std::pair<std::string, std::string>> surface_overrides;  ///< material/node name -> surface name
  std::vector<int> surface_override_lines;  ///< source line of each override (for error messages)
  std::vector<TestArea> areas;
};

/// The sidecar path for a mesh: same folder and stem, extension .toml.
std::string sidecar_path(const std::string& mesh_path);

/// Reads a sidecar strictly. Throws InputError (file:line: key: message).
TrackSidecar load_track_sidecar(const std::string& path);

}  // namespace apex
