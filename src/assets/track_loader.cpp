#include "assets/track_loader.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>

#include "assets/mesh_import.h"
#include "assets/terrain_loader.h"
#include "core/error.h"
#include "io/file_bytes.h"
#include "io/surfaces_loader.h"
#include "io/track_sidecar.h"
#include "track/centerline.h"
#include "track/ground_query.h"
#include "track/stage.h"
#include "track/track_build.h"

namespace apex {

namespace {

// A material whose texture is missing and whose own colour is white (AC3D's usual "rgb 1 1 1") would draw white:
// it draws in its surface's stand-in colour instead (surfaces.toml color_srgb), from its first part's surface.
void stand_in_colours(MeshData& mesh, const std::vector<uint16_t>& tri_surface, const std::vector<Surface>& surfaces) {
  std::vector<int> surface_of(mesh.materials.size(), -1);
  for (const MeshPart& p : mesh.parts) {
    const size_t m = std::min<size_t>(p.material, mesh.materials.size() - 1);
    if (surface_of[m] < 0 && p.index_count > 0) surface_of[m] = tri_surface[p.first_index / 3];
  }
  const auto linear = [](float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); };
  for (size_t m = 0; m < mesh.materials.size(); ++m) {
    MeshMaterial& mm = mesh.materials[m];
    const bool white = std::min({mm.base_color[0], mm.base_color[1], mm.base_color[2]}) > 0.9f;
    if (mm.texture_name.empty() || !mm.base_color_texture.empty() || !white || surface_of[m] < 0) continue;
    const auto& c = surfaces[surface_of[m]].color_srgb;
    mm.base_color = {linear(c[0]), linear(c[1]), linear(c[2]), mm.base_color[3]};
  }
}

}  // namespace

std::vector<uint16_t> assign_surfaces(const MeshData& mesh, const SurfaceTable& table, const TrackSidecar* sidecar,
                                      std::vector<SurfaceNameUse>& uses) {
  std::vector<uint16_t> tri(mesh.triangle_count(), static_cast<uint16_t>(table.default_index));
  std::map<std::pair<std::string, std::string>, size_t> at;  // (name, source) -> index in uses
  for (const MeshPart& p : mesh.parts) {
    const MeshMaterial& m = mesh.materials[std::min<size_t>(p.material, mesh.materials.size() - 1)];
    // A texture is known by its file's stem ("tr-asphalt-bw3_n" of "..\\textures\\tr-asphalt-bw3_n.rgb").
    std::string path = m.texture_name;
    std::replace(path.begin(), path.end(), '\\', '/');
    const std::string texture = std::filesystem::path(path).stem().string();
    const std::pair<const char*, const std::string*> names[] = {
        {"material", &m.name}, {"texture", &texture}, {"node", &p.node_name}, {"mesh", &p.mesh_name}};
    SurfaceNameUse use;
    use.surface = -1;
    if (sidecar) {  // an explicit mapping by exact name wins over the patterns
      for (size_t k = 0; k < sidecar->surface_overrides.size() && use.surface < 0; ++k) {
        const std::string& name = sidecar->surface_overrides[k].first;  // (a lambda below uses it: no binding)
        const std::string& surface = sidecar->surface_overrides[k].second;
        if (std::none_of(std::begin(names), std::end(names), [&](const auto& n) { return *n.second == name; }) &&
            name != m.texture_name) {
          continue;
        }
        use = {name, "sidecar", table.find(surface), 0};
        if (use.surface < 0) {
          throw InputError(Error{sidecar->file, sidecar->surface_override_lines[k], "surfaces." + name,
                                 "no surface is called \"" + surface + "\" in the surfaces file"});
        }
      }
    }
    for (const auto& [source, name] : names) {
      if (use.surface >= 0) break;
      if (!name->empty() && table.match(*name) >= 0) use = {*name, source, table.match(*name), 0};
    }
    if (use.surface < 0) {  // listed under its most telling name: the texture's in a track library
      use.surface = table.default_index;
      use.source = "default";
      for (const std::string* n : {&texture, &m.name, &p.node_name, &p.mesh_name})
        if (use.name.empty()) use.name = *n;
    }
    const size_t count = p.index_count / 3;
    const auto [it, fresh] = at.try_emplace({use.name, use.source}, uses.size());
    if (fresh) uses.push_back(use);
    uses[it->second].triangles += count;
    std::fill(tri.begin() + p.first_index / 3, tri.begin() + (p.first_index + p.index_count) / 3,
              static_cast<uint16_t>(use.surface));
  }
  std::stable_sort(uses.begin(), uses.end(),
                   [](const SurfaceNameUse& a, const SurfaceNameUse& b) { return a.triangles > b.triangles; });
  return tri;
}

LoadedTrack load_track(const std::string& mesh_path, const TrackLoadOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  LoadedTrack out;
  Track& track = out.track;
  track.source = mesh_path;

  if (is_directory(mesh_path)) {  // a track's folder (tracks/apex_park): name the files in it a track can be
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(mesh_path, ec)) {
      const std::string ext = e.path().extension().string();
      if (e.is_regular_file(ec) && ext != ".png" && ext != ".jpg" && ext != ".bin" && ext != ".csv")
        names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    std::string list;
    for (size_t i = 0; i < names.size() && i < 6; ++i) list += (i ? ", " : "") + names[i];
    throw InputError(Error{mesh_path, 0, "", "is a directory: give the track's mesh or sidecar file" +
                                                 (list.empty() ? std::string() : " (in it: " + list + ")")});
  }
  TrackSidecar sidecar;
  bool has_sidecar = false;
  std::string mesh_file = mesh_path;  // "" for a terrain alone
  if (std::filesystem::path(mesh_path).extension() == ".toml" && options.sidecar_file.empty()) {
    // The sidecar as the track (a terrain, with or without a road mesh): it names what it describes.
    sidecar = load_track_sidecar(mesh_path);
    has_sidecar = true;
    mesh_file = sidecar.mesh;
    if (mesh_file.empty() && !sidecar.terrain)
      throw InputError(Error{mesh_path, 0, "", "a sidecar given as the track names its road mesh ([track] mesh) or "
                                               "a height map ([terrain] heightmap), and this one has neither"});
  } else {
    const std::string side = options.sidecar_file.empty() ? sidecar_path(mesh_path) : options.sidecar_file;
    std::error_code ec;
    if (!options.sidecar_file.empty() || std::filesystem::is_regular_file(side, ec)) {
      if (side == mesh_path) throw InputError(Error{mesh_path, 0, "", "a .toml file is a sidecar, not a mesh"});
      sidecar = load_track_sidecar(side);
      has_sidecar = true;
    }
  }
  const SurfaceTable surfaces = load_surfaces(options.surfaces_file);

  MeshImportOptions imp;
  imp.up_axis = !options.up_axis.empty() ? options.up_axis : sidecar.up_axis.value_or("");
  imp.scale = options.scale > 0.0 ? options.scale : sidecar.scale.value_or(0.0);
  imp.render_data = options.render_data;
  imp.texture_dirs = sidecar.texture_paths;
  const auto phase = [&](int i, const char* name) {
    if (options.on_phase) options.on_phase(i, name);
  };
  phase(0, "importing the mesh");
  if (!mesh_file.empty()) out.mesh = import_mesh(mesh_file, imp);
  const auto since = [](std::chrono::steady_clock::time_point& t) {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - t).count();
    t = now;
    return s;
  };
  auto mark = t0;
  out.phases.import = since(mark);
  phase(1, "building the collision ground");
  track.up_axis = out.mesh.up_axis;
  track.scale = out.mesh.scale;

  RawTriangles raw;
  raw.positions.assign(out.mesh.positions.begin(), out.mesh.positions.end());
  raw.indices = out.mesh.indices;
  raw.triangle_surface = assign_surfaces(out.mesh, surfaces, has_sidecar ? &sidecar : nullptr, track.surface_names);
  raw.surfaces = surfaces.surfaces();
  if (options.render_data) stand_in_colours(out.mesh, raw.triangle_surface, raw.surfaces);
  if (mesh_file.empty()) {  // a terrain alone: no triangles
    track.ground.surfaces = std::move(raw.surfaces);
  } else {
    track.ground = build_ground(std::move(raw), mesh_file, &track.clean);
  }
  if (has_sidecar && sidecar.terrain) add_terrain(track.ground, *sidecar.terrain, surfaces);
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
    track.finish = sidecar.finish;
    track.sectors = sidecar.sectors;
    track.centerline = sidecar.centerline;
    track.road_width = sidecar.road_width;
    track.centerline_widths = sidecar.centerline_widths;
    track.areas = sidecar.areas;
    track.ground.path_closed = sidecar.centerline_closed;
    for (const Vec3& p : sidecar.centerline) track.ground.path.push_back(p.head<2>());
  }
  out.index = std::make_unique<GroundIndex>(track.ground);
  const GroundIndex& index = *out.index;
  out.phases.ground = since(mark);
  phase(2, "finding the spawn");
  if (has_sidecar && sidecar.has_spawn) {
    track.spawn_from_sidecar = true;
    track.ground.spawn_position = sidecar.spawn_position;
    track.ground.spawn_heading = sidecar.spawn_heading;
    const Vec3& p = sidecar.spawn_position;
    if (!index.below(p.x(), p.y(), p.z() + 2.0)) {
      throw InputError(Error{sidecar.file, 0, "spawn.position_m", "no ground under the spawn point (" +
                             std::to_string(p.x()) + ", " + std::to_string(p.y()) + ")"});
    }
  } else if (track.ground.triangle_count() == 0) {  // a terrain alone: its centre, facing +x
    const Terrain& t = *track.ground.terrain;
    const Vec2 c(0.5 * (t.x_min + t.x_max()), 0.5 * (t.y_min() + t.y_max));
    const auto centre = t.at(c.x(), c.y());
    if (!centre) throw InputError(Error{t.source, 0, "terrain", "no height at the map's centre"});
    track.ground.spawn_position = Vec3(c.x(), c.y(), centre->z);
    track.ground.spawn_heading = 0.0;
  } else {
    SpawnSearch search;
    if (track.has_start_finish) {  // travel so that the gate's left end is on the left
      const Vec3 d = track.start_finish.right - track.start_finish.left;
      search.forward = Vec2(-d.y(), d.x());
    }
    const SpawnPose pose = choose_spawn(index, mesh_path, search);
    track.ground.spawn_position = pose.position;
    track.ground.spawn_heading = pose.heading;
  }
  out.phases.spawn = since(mark);
  phase(3, "the centreline");
  if (track.centerline.empty()) {  // no sidecar centreline: follow the road from the spawn
    if (auto c = extract_centerline(index, track.ground.spawn_position, track.ground.spawn_heading);
        c && c->points.size() >= 3) {
      track.centerline = c->points;
      track.centerline_widths = c->width;
      track.centerline_extracted = true;
      track.ground.path_closed = c->closed;
      track.ground.path.clear();
      for (const Vec3& p : c->points) track.ground.path.push_back(p.head<2>());
      std::vector<double> w = c->width;
      std::nth_element(w.begin(), w.begin() + w.size() / 2, w.end());
      track.road_width = w[w.size() / 2];
      if (!track.has_start_finish && c->closed) {  // a start/finish gate across the line at its start (the spawn)
        const Vec2 d = (c->points[1] - c->points[0]).head<2>().normalized();
        const Vec3 n(-d.y(), d.x(), 0.0);
        track.has_start_finish = true;
        track.start_finish_extracted = true;
        track.start_finish = Gate{"start/finish", c->points[0] + 0.5 * c->width[0] * n,
                                  c->points[0] - 0.5 * c->width[0] * n};
      }
    }
  }
  place_stage_gates(track);  // a point-to-point track's start and finish lines, where the sidecar gives none
  out.phases.centerline = since(mark);
  out.load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace apex
