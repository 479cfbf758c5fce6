// A track as the simulator uses it: the collision ground plus what a sidecar TRACK.toml (or the loader's defaults)
// says about it: spawn, start/finish and sector gates, centreline, test areas. Plain data.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/math.h"
#include "track/ground.h"
#include "track/track_build.h"

namespace apex {

struct Gate {
  std::string name;
  Vec3 left{0, 0, 0};   ///< [m] world: the end on the left of the direction of travel
  Vec3 right{0, 0, 0};  ///< [m] world
};

/// A named test area of a track (skidpad, drag strip, slopes) for scenarios.
struct TestArea {
  std::string name;
  Vec3 position{0, 0, 0};  ///< [m] where the car starts
  double heading = 0.0;    ///< [rad] counter-clockwise from +x
  double length = 0.0;     ///< [m] strip or ramp length (0 if not applicable)
  double radius = 0.0;     ///< [m] skidpad circle radius (0 if not applicable)
  double grade = 0.0;      ///< [-] rise over run of a slope
};

/// How a mesh's names mapped to surfaces: one entry per deciding name (apex track info --surfaces).
struct SurfaceNameUse {
  std::string name;       ///< the name that matched; for "default", the part's texture, material, node or mesh name
  std::string source;     ///< "sidecar", "material", "texture", "node", "mesh", or "default" (nothing matched)
  int surface = 0;        ///< index into GroundMesh::surfaces
  size_t triangles = 0;   ///< triangles it decided, before the collision clean-up
};

struct Track {
  std::string name;
  std::string source;                ///< mesh file as given
  GroundMesh ground;                 ///< collision triangles, surfaces, spawn, centreline as ground.path
  bool has_start_finish = false;
  Gate start_finish;                 ///< on a point-to-point track (an open centreline) its start line
  std::optional<Gate> finish;        ///< a point-to-point track's finish line (track/stage.h)
  bool start_placed = false;         ///< the point-to-point start was placed by place_stage_gates, not read
  bool finish_placed = false;        ///< the point-to-point finish was placed by place_stage_gates, not read
  std::vector<Gate> sectors;
  std::vector<Vec3> centerline;      ///< [m] world, 3D (ground.path is its horizontal projection)
  double road_width = 0.0;           ///< [m] from the sidecar, or the extracted line's median; 0 if unknown
  bool centerline_extracted = false; ///< the centreline was found on the mesh (track/centerline.h), not read
  std::vector<double> centerline_widths;  ///< [m] road width at each point (extracted, or the sidecar's widths_m)
  bool start_finish_extracted = false;    ///< the gate lies across the extracted line's start, not from a sidecar
  std::vector<TestArea> areas;
  bool spawn_from_sidecar = false;   ///< false: chosen by choose_spawn
  GroundCleanReport clean;
  std::vector<SurfaceNameUse> surface_names;  ///< most triangles first
  /// The names nothing matched (they got the default surface), most triangles first.
  std::vector<SurfaceNameUse> unmatched() const {
    std::vector<SurfaceNameUse> u;
    for (const SurfaceNameUse& n : surface_names)
      if (n.source == "default") u.push_back(n);
    return u;
  }
  std::string up_axis;               ///< the mesh file's up axis used ("y", "z", ...)
  double scale = 1.0;                ///< [m per mesh unit]
};

}  // namespace apex
