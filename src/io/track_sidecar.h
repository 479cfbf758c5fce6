// The optional sidecar of a mesh track: MESH.toml next to MESH.gltf (same stem). Schema in docs/tracks.md.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/terrain_sidecar.h"
#include "track/centerline.h"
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
  Gate start_finish;                       ///< on a point-to-point track ([centerline] closed = false): the start
  std::optional<Gate> finish;              ///< [finish]: a point-to-point track's finish line
  std::vector<Gate> sectors;
  bool centerline_closed = false;
  double road_width = 0.0;                 ///< [m]
  std::vector<Vec3> centerline;            ///< [m] world
  std::vector<double> centerline_widths;   ///< [m] road width at each point (widths_m), or empty
  std::vector<std::pair<std::string, std::string>> surface_overrides;  ///< material/node name -> surface name
  std::vector<int> surface_override_lines;  ///< source line of each override (for error messages)
  std::vector<TestArea> areas;
  /// [track] mesh: the road mesh of a sidecar given as the track itself (--track NAME.toml), as a path from the
  /// working directory; "" when none.
  std::string mesh;
  int mesh_line = 0;
  std::optional<TerrainSpec> terrain;      ///< [terrain]: a height map under the mesh (or alone)
};

/// The sidecar path for a mesh: same folder and stem, extension .toml.
std::string sidecar_path(const std::string& mesh_path);

/// Reads a sidecar strictly. Throws InputError (file:line: key: message).
TrackSidecar load_track_sidecar(const std::string& path);

/// The sidecar tables for a centreline (track/centerline.h): [centerline] with its points, median width and width
/// at each point, and, when `with_gate`, a [start_finish] gate across its first point. `comment` heads the
/// centreline table.
std::string centerline_sidecar_text(const Centerline& c, bool with_gate, const std::string& comment);

/// Writes those tables into the sidecar at `path`: appended to it when it exists (everything already there is
/// kept; a start/finish gate only when it has none), a new file otherwise. Throws InputError when it already has
/// a [centerline] (the sidecar's wins, so the extracted one would be ignored), or cannot be read or written.
/// Returns whether it wrote a start/finish gate.
bool write_centerline_to_sidecar(const std::string& path, const Centerline& c, const std::string& comment);

}  // namespace apex
