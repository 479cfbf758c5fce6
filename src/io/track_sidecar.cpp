#include "io/track_sidecar.h"

#include <filesystem>

#include "core/units.h"
#include "io/toml_reader.h"

namespace apex {
namespace {

Vec3 vec3(const TomlTable& t, std::string_view key) {
  const std::vector<double> v = t.number_array(key, Range::any(), 3);
  if (v.size() != 3) t.fail(key, "expected [x, y, z] in metres");
  return {v[0], v[1], v[2]};
}

Gate gate(const TomlTable& t, std::string name) {
  Gate g;
  g.name = std::move(name);
  g.left = vec3(t, "left_m");
  g.right = vec3(t, "right_m");
  return g;
}

}  // namespace

std::string sidecar_path(const std::string& mesh_path) {
  return std::filesystem::path(mesh_path).replace_extension(".toml").string();
}

TrackSidecar load_track_sidecar(const std::string& path) {
  const TomlTable root = TomlTable::load(path);
  TrackSidecar s;
  s.file = path;
  if (root.has("track")) {
    const TomlTable t = root.sub("track");
    if (t.has("name")) s.name = t.string("name");
    s.up_axis = t.optional_string_enum("up_axis", {"x", "y", "z", "-x", "-y", "-z"});
    s.scale = t.optional_number("scale", Range::greater_than(0.0));
    if (t.has("texture_paths")) {  // relative to the sidecar's folder
      const std::filesystem::path dir = std::filesystem::path(path).parent_path();
      for (const std::string& d : t.string_array("texture_paths"))
        s.texture_paths.push_back((std::filesystem::path(d).is_absolute() ? std::filesystem::path(d) : dir / d)
                                      .lexically_normal()
                                      .string());
    }
  }
  if (root.has("spawn")) {
    const TomlTable t = root.sub("spawn");
    s.has_spawn = true;
    s.spawn_position = vec3(t, "position_m");
    s.spawn_heading = t.number("heading_deg") * units::kPi / 180.0;
  }
  if (root.has("start_finish")) {
    s.has_start_finish = true;
    s.start_finish = gate(root.sub("start_finish"), "start/finish");
  }
  if (root.has("sector")) {
    for (const TomlTable& t : root.table_array("sector")) s.sectors.push_back(gate(t, t.string("name")));
  }
  if (root.has("centerline")) {
    const TomlTable t = root.sub("centerline");
    s.centerline_closed = t.boolean("closed");
    if (t.has("width_m")) s.road_width = t.number("width_m", Range::greater_than(0.0));
    for (const auto& p : t.number_rows("points_m", 3, Range::any(), 2)) s.centerline.push_back({p[0], p[1], p[2]});
  }
  if (root.has("surfaces")) {
    const TomlTable t = root.sub("surfaces");
    for (const TomlTable::KeyString& e : t.string_map()) {
      s.surface_overrides.emplace_back(e.key, e.value);
      s.surface_override_lines.push_back(e.line);
    }
  }
  if (root.has("area")) {
    for (const TomlTable& t : root.table_array("area")) {
      TestArea a;
      a.name = t.string("name");
      a.position = vec3(t, "position_m");
      a.heading = t.number("heading_deg") * units::kPi / 180.0;
      a.length = t.optional_number("length_m", Range::at_least(0.0)).value_or(0.0);
      a.radius = t.optional_number("radius_m", Range::at_least(0.0)).value_or(0.0);
      a.grade = t.optional_number("grade", Range::closed(-1.0, 1.0)).value_or(0.0);
      s.areas.push_back(std::move(a));
    }
  }
  root.finish();
  return s;
}

}  // namespace apex
