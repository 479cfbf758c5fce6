#include "io/track_sidecar.h"

#include "io/atomic_file.h"
#include "io/file_bytes.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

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
    if (t.has("mesh")) {  // relative to the sidecar's folder
      const std::filesystem::path m = t.string("mesh");
      s.mesh_line = t.line_of("mesh");
      s.mesh = (m.is_absolute() ? m : std::filesystem::path(path).parent_path() / m).lexically_normal().string();
    }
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
  if (root.has("finish")) s.finish = gate(root.sub("finish"), "finish");
  if (root.has("sector")) {
    for (const TomlTable& t : root.table_array("sector")) s.sectors.push_back(gate(t, t.string("name")));
  }
  if (root.has("centerline")) {
    const TomlTable t = root.sub("centerline");
    s.centerline_closed = t.boolean("closed");
    if (t.has("width_m")) s.road_width = t.number("width_m", Range::greater_than(0.0));
    for (const auto& p : t.number_rows("points_m", 3, Range::any(), 2)) s.centerline.push_back({p[0], p[1], p[2]});
    if (t.has("widths_m")) {
      s.centerline_widths = t.number_array("widths_m", Range::greater_than(0.0), 2);
      if (s.centerline_widths.size() != s.centerline.size())
        t.fail("widths_m", "has " + std::to_string(s.centerline_widths.size()) + " widths for " +
                               std::to_string(s.centerline.size()) + " points (one per point)");
    }
  }
  if (s.finish && (s.centerline.empty() || s.centerline_closed))
    root.fail("finish", "a finish line apart from the start is for a point-to-point track: it needs a [centerline] "
                        "with closed = false (a closed track starts and finishes at [start_finish])");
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
  if (root.has("terrain")) s.terrain = read_terrain_table(root.sub("terrain"), path);
  root.finish();
  return s;
}

namespace {

std::string xyz(const Vec3& p) {
  char b[96];
  std::snprintf(b, sizeof b, "[%.3f, %.3f, %.3f]", p.x(), p.y(), p.z());
  return b;
}

}  // namespace

std::string centerline_sidecar_text(const Centerline& c, bool with_gate, const std::string& comment) {
  std::ostringstream o;
  std::vector<double> w = c.width;
  double median = 0.0;
  if (!w.empty()) {
    std::nth_element(w.begin(), w.begin() + w.size() / 2, w.end());
    median = w[w.size() / 2];
  }
  char b[128];
  if (with_gate && c.points.size() >= 2) {  // across the first point, the road's width wide, left end on the left
    const Vec2 d = (c.points[1] - c.points[0]).head<2>().normalized();
    const Vec3 n(-d.y(), d.x(), 0.0);
    const double half = 0.5 * (c.width.empty() ? median : c.width[0]);
    o << "\n[start_finish]  # across the centreline's first point\n";
    o << "left_m = " << xyz(c.points[0] + half * n) << "   # [m] road edge on the left of the direction of travel\n";
    o << "right_m = " << xyz(c.points[0] - half * n) << "  # [m] road edge on the right\n";
  }
  std::snprintf(b, sizeof b, "%.3f", c.length());
  o << "\n[centerline]  # " << comment << "; " << c.points.size() << " points, " << b << " m\n";
  o << "closed = " << (c.closed ? "true" : "false") << "\n";
  if (median > 0.0) {
    std::snprintf(b, sizeof b, "%.3f", median);
    o << "width_m = " << b << "  # [m] median road width\n";
    o << "widths_m = [  # [m] road width at each point\n";
    for (size_t i = 0; i < c.width.size(); ++i) {
      std::snprintf(b, sizeof b, "%.3f", c.width[i]);
      o << (i % 10 == 0 ? "  " : " ") << b << "," << (i % 10 == 9 || i + 1 == c.width.size() ? "\n" : "");
    }
    o << "]\n";
  }
  o << "points_m = [  # [m] [x, y, z]\n";
  for (const Vec3& p : c.points) o << "  " << xyz(p) << ",\n";
  o << "]\n";
  return o.str();
}

bool write_centerline_to_sidecar(const std::string& path, const Centerline& c, const std::string& comment) {
  bool with_gate = true;
  std::string existing;
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {
    const TrackSidecar s = load_track_sidecar(path);  // a sidecar with errors is not written into
    if (!s.centerline.empty())
      throw InputError(Error{path, 0, "centerline",
                             "the sidecar already has one, and a sidecar's centreline wins over the extracted one: "
                             "delete its [centerline] table to write the extracted line"});
    with_gate = !s.has_start_finish;
    std::string why;
    if (!read_file_bytes(path, existing, &why)) throw InputError(Error{path, 0, "", "cannot read it: " + why});
  }
  std::string text = existing;
  if (!text.empty() && text.back() != '\n') text += '\n';
  text += centerline_sidecar_text(c, with_gate, comment);
  write_file_atomically(path, text);  // a full disk leaves the old sidecar whole
  return with_gate;
}

}  // namespace apex
