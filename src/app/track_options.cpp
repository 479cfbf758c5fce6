#include "app/track_options.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "app/paths.h"
#include "app/progress.h"
#include "core/error.h"
#include "core/units.h"
#include "track/ground_query.h"

namespace apex {

void TrackOptions::add_to(CLI::App& cmd, bool positional) {
  if (positional) {
    cmd.add_option("file", file, "track mesh (glTF, OBJ, FBX, DAE, AC3D, 3DS, ...), or a terrain's sidecar NAME.toml")
        ->required();
  } else {
    cmd.add_option("--track", file,
                   "track mesh (glTF, OBJ, FBX, DAE, AC3D, 3DS, ...; sidecar MESH.toml if present), or a terrain's "
                   "sidecar NAME.toml ([terrain] height map, optional [track] mesh)");
  }
  cmd.add_option("--up", up, "the mesh's up axis, overriding sidecar and format: x, y, z, -x, -y, -z")
      ->check(CLI::IsMember({"x", "y", "z", "-x", "-y", "-z"}));
  cmd.add_option("--scale", scale, "metres per mesh unit, overriding sidecar and file")->check(CLI::Range(1e-6, 1e6));
  cmd.add_option("--surfaces-file", surfaces, "surface patterns and friction (default params/surfaces.toml)");
  cmd.add_option("--spawn", spawn, "start here instead: x,y,z,heading_deg (world frame, z up, metres)");
  cmd.add_option("--area", area, "start in this test area of the track's sidecar (e.g. skidpad, dragstrip)");
}

void TrackOptions::apply_spawn(GroundMesh& g, const std::vector<TestArea>& areas) const {
  if (!spawn.empty()) {
    std::vector<double> v;
    std::stringstream ss(spawn);
    std::string item;
    while (std::getline(ss, item, ',')) {
      try {
        size_t used = 0;
        v.push_back(std::stod(item, &used));
        if (used != item.size()) v.push_back(NAN);
      } catch (...) {
        v.push_back(NAN);
      }
    }
    if (v.size() != 4 || !std::isfinite(v[0] + v[1] + v[2] + v[3])) {
      throw InputError(Error{"", 0, "--spawn", "expected x,y,z,heading_deg (four numbers), got \"" + spawn + "\""});
    }
    g.spawn_position = {v[0], v[1], v[2]};
    g.spawn_heading = units::deg_to_rad(v[3]);
    g.spawn_at_height = true;  // the z asked for is used: above the ground the car drops from there
  } else if (!area.empty()) {
    const auto it = std::find_if(areas.begin(), areas.end(), [&](const TestArea& a) { return a.name == area; });
    if (it == areas.end()) {
      std::string names;
      for (const TestArea& a : areas) names += (names.empty() ? "" : ", ") + a.name;
      throw InputError(Error{"", 0, "--area", "track " + file + " has no area \"" + area + "\" (" +
                                                  (names.empty() ? "it has none" : "it has " + names) + ")"});
    }
    g.spawn_position = it->position;
    g.spawn_heading = it->heading;
  }
  if (!spawn.empty() || !area.empty()) {
    const GroundIndex index(g);
    const Vec3& p = g.spawn_position;
    if (!index.below(p.x(), p.y(), p.z() + 2.0)) {
      throw InputError(Error{"", 0, spawn.empty() ? "--area" : "--spawn", "no ground under that point"});
    }
  }
}

LoadedTrack TrackOptions::load(bool render_data) const {
  TrackLoadOptions o;
  o.up_axis = up;
  o.scale = scale;
  o.surfaces_file = surfaces.empty() ? default_surfaces_path() : surfaces;
  o.render_data = render_data;
  Progress progress("track " + std::filesystem::path(file).filename().string(), TrackLoadOptions::kLoadPhases);
  o.on_phase = [&](int i, const char* name) { progress.update(i, name); };
  LoadedTrack t = load_track(file, o);
  progress.clear();
  const std::vector<SurfaceNameUse> unmatched = t.track.unmatched();
  if (!unmatched.empty()) {
    std::string names;
    for (size_t k = 0; k < std::min<size_t>(5, unmatched.size()); ++k)
      names += (k ? ", \"" : "\"") + unmatched[k].name + "\" (" + std::to_string(unmatched[k].triangles) + ")";
    const std::string& def = t.track.ground.surfaces[unmatched[0].surface].name;
    std::fprintf(stderr,
                 "apex: warning: %s: %zu name%s no surface pattern of %s and use%s the default, %s; most "
                 "triangles: %s%s (apex track info %s --surfaces lists them all)\n",
                 file.c_str(), unmatched.size(), unmatched.size() == 1 ? " matches" : "s match", o.surfaces_file.c_str(),
                 unmatched.size() == 1 ? "s" : "",
                 def.c_str(), names.c_str(), unmatched.size() > 5 ? ", ..." : "", file.c_str());
  }
  const std::vector<std::string>& missing = t.mesh.missing_textures;
  if (!missing.empty()) {
    std::string names;
    for (size_t k = 0; k < std::min<size_t>(4, missing.size()); ++k) names += (k ? ", " : "") + missing[k];
    std::fprintf(stderr, "apex: warning: %s: %zu texture%s cannot be found or read; drawn in the material's colour "
                 "(a white one in its surface's): %s%s\n", file.c_str(), missing.size(), missing.size() == 1 ? "" : "s",
                 names.c_str(), missing.size() > 4 ? ", ..." : "");
  }
  apply_spawn(t.track.ground, t.track.areas);
  return t;
}

}  // namespace apex
