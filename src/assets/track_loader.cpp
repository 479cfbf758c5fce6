#include "assets/track_loader.h"

#include <chrono>
#include <cmath>
#include <filesystem>

#include "assets/mesh_import.h"
#include "core/error.h"
#include "io/surfaces_loader.h"
#include "io/track_sidecar.h"
#include "track/ground_query.h"
#include "track/track_build.h"

namespace apex {

std::vector<uint16_t> assign_surfaces(const MeshData& mesh, const SurfaceTable& table, const TrackSidecar* sidecar,
                                      std::vector<std::string>& unmatched) {
  std::vector<uint16_t> tri(mesh.triangle_count(), static_cast<uint16_t>(table.default_index));
  for (const MeshPart& p : mesh.parts) {
    const std::string& mat = mesh.materials[std::min<size_t>(p.material, mesh.materials.size() - 1)].name;
    int s = -1;
    if (sidecar) {  // an explicit mapping wins over the patterns
      for (size_t k = 0; k < sidecar->surface_overrides.size() && s < 0; ++k) {
        const auto& [name, surface] = sidecar->surface_overrides[k];
        if (name != mat && name != p.node_name && name != p.mesh_name) continue;
        s = table.find(surface);
        if (s < 0) {
          throw InputError(Error{sidecar->file, sidecar->surface_override_lines[k], "surfaces." + name,
                                 "no surface is called \"" + surface + "\" in the surfaces file"});
        }
      }
    }
    if (s < 0) s = table.match(mat);
    if (s < 0) s = table.match(p.node_name);
    if (s < 0) s = table.match(p.mesh_name);
    if (s < 0) {
      s = table.default_index;
      const std::string name = !mat.empty() ? mat : !p.node_name.empty() ? p.node_name : p.mesh_name;
      if (std::find(unmatched.begin(), unmatched.end(), name) == unmatched.end()) unmatched.push_back(name);
    }
    std::fill(tri.begin() + p.first_index / 3, tri.begin() + (p.first_index + p.index_count) / 3,
              static_cast<uint16_t>(s));
  }
  return tri;
}

LoadedTrack load_track(const std::string& mesh_path, const TrackLoadOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  LoadedTrack out;
  Track& track = out.track;
  track.source = mesh_path;

  TrackSidecar sidecar;
  bool has_sidecar = false;
  const std::string side = options.sidecar_file.empty() ? sidecar_path(mesh_path) : options.sidecar_file;
  std::error_code ec;
  if (!options.sidecar_file.empty() || std::filesystem::is_regular_file(side, ec)) {
    if (side == mesh_path) throw InputError(Error{mesh_path, 0, "", "a .toml file is a sidecar, not a mesh"});
    sidecar = load_track_sidecar(side);
    has_sidecar = true;
  }
  const SurfaceTable surfaces = load_surfaces(options.surfaces_file);

  MeshImportOptions imp;
  imp.up_axis = !options.up_axis.empty() ? options.up_axis : sidecar.up_axis.value_or("");
  imp.scale = options.scale > 0.0 ? options.scale : sidecar.scale.value_or(0.0);
  imp.render_data = options.render_data;
  out.mesh = import_mesh(mesh_path, imp);
  track.up_axis = out.mesh.up_axis;
  track.scale = out.mesh.scale;

  RawTriangles raw;
  raw.positions.assign(out.mesh.positions.begin(), out.mesh.positions.end());
  raw.indices = out.mesh.indices;
  raw.triangle_surface = assign_surfaces(out.mesh, surfaces, has_sidecar ? &sidecar : nullptr, track.unmatched_names);
  raw.surfaces = surfaces.surfaces();
  track.ground = build_ground(std::move(raw), mesh_path, &track.clean);
  if (!options.render_data) {  // the ground holds the collision copy; free the import's
    out.mesh.positions = {};
    out.mesh.indices = {};
  }

  track.name = has_sidecar && !sidecar.name.empty() ? sidecar.name
                                                     : std::filesystem::path(mesh_path).stem().string();
  track.ground.name = track.name;
  if (has_sidecar) {
    track.has_start_finish = sidecar.has_start_finish;
    track.start_finish = sidecar.start_finish;
    track.sectors = sidecar.sectors;
    track.centerline = sidecar.centerline;
    track.road_width = sidecar.road_width;
    track.areas = sidecar.areas;
    track.ground.path_closed = sidecar.centerline_closed;
    for (const Vec3& p : sidecar.centerline) track.ground.path.push_back(p.head<2>());
  }
  const GroundIndex index(track.ground);
  if (has_sidecar && sidecar.has_spawn) {
    track.spawn_from_sidecar = true;
    track.ground.spawn_position = sidecar.spawn_position;
    track.ground.spawn_heading = sidecar.spawn_heading;
    const Vec3& p = sidecar.spawn_position;
    if (!index.below(p.x(), p.y(), p.z() + 2.0)) {
      throw InputError(Error{sidecar.file, 0, "spawn.position_m", "no ground under the spawn point (" +
                             std::to_string(p.x()) + ", " + std::to_string(p.y()) + ")"});
    }
  } else {
    const SpawnPose pose = choose_spawn(index, mesh_path);
    track.ground.spawn_position = pose.position;
    track.ground.spawn_heading = pose.heading;
  }
  out.load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace apex
