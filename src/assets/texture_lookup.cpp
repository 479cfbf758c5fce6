#include "assets/texture_lookup.h"

#include <algorithm>
#include <cctype>
#include <map>

#include "assets/image_file.h"
#include "core/text.h"

namespace apex {
namespace {

namespace fs = std::filesystem;

bool image_extension(const std::string& ext) {
  static const char* kExt[] = {".png", ".jpg", ".jpeg", ".tga", ".bmp", ".rgb", ".rgba", ".bw", ".sgi", ".tif",
                               ".tiff", ".dds", ".exr", ".hdr", ".gif", ".psd", ".ppm", ".pgm", ".webp"};
  return std::find(std::begin(kExt), std::end(kExt), lower(ext)) != std::end(kExt);
}

// The file-name part of a name written on any system (TORCS files carry Windows paths now and then).
std::string file_name(const std::string& as_named) {
  const size_t slash = as_named.find_last_of("/\\");
  return slash == std::string::npos ? as_named : as_named.substr(slash + 1);
}

}  // namespace

TextureFinder::TextureFinder(const std::vector<std::string>& dirs) {
  for (const std::string& d : dirs) {
    Dir dir;
    dir.path = d.empty() ? fs::path(".") : fs::path(d);
    std::error_code ec;
    for (fs::directory_iterator it(dir.path, ec), end; !ec && it != end; it.increment(ec)) {
      std::error_code e2;
      if (!it->is_regular_file(e2)) continue;
      const fs::path& p = it->path();
      dir.by_name.emplace(lower(p.filename().string()), p.string());
      if (image_extension(p.extension().string())) dir.by_stem.emplace(lower(p.stem().string()), p.string());
    }
    dirs_.push_back(std::move(dir));
  }
}

std::string TextureFinder::find(const std::string& as_named) const {
  if (as_named.empty() || dirs_.empty()) return "";
  std::error_code ec;
  std::string rel = as_named;
  std::replace(rel.begin(), rel.end(), '\\', '/');
  const fs::path direct = fs::path(rel).is_absolute() ? fs::path(rel) : dirs_[0].path / rel;
  if (fs::is_regular_file(direct, ec)) return direct.lexically_normal().string();
  const std::string name = lower(file_name(as_named));
  for (const Dir& d : dirs_)
    if (auto it = d.by_name.find(name); it != d.by_name.end()) return it->second;
  const std::string stem = lower(fs::path(name).stem().string());
  for (const Dir& d : dirs_)
    if (auto it = d.by_stem.find(stem); it != d.by_stem.end()) return it->second;
  return "";
}

void resolve_textures(MeshData& mesh, const std::vector<std::string>& extra_dirs) {
  std::vector<std::string> dirs{fs::path(mesh.source).parent_path().string()};
  dirs.insert(dirs.end(), extra_dirs.begin(), extra_dirs.end());
  const TextureFinder finder(dirs);
  std::map<std::string, std::string> done;  // name as written -> resolved file ("" = missing)
  const auto resolve = [&](std::string& field) {
    if (field.empty()) return;
    auto [it, fresh] = done.try_emplace(field);
    if (fresh) {
      std::string why;
      if (field[0] == '*') {
        why = "embedded in the mesh file (not read yet)";
      } else if (const std::string file = finder.find(field); file.empty()) {
        why = "not found";
      } else if (!image_readable(file, &why)) {
        why = file + ": " + why;
      } else {
        it->second = file;
      }
      if (it->second.empty()) mesh.missing_textures.push_back(field + " (" + why + ")");
    }
    field = it->second;
  };
  for (MeshMaterial& m : mesh.materials) {
    resolve(m.base_color_texture);
    resolve(m.normal_texture);
    resolve(m.roughness_texture);
  }
}

}  // namespace apex
