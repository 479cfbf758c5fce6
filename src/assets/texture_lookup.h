// Where the textures a mesh names are on disk. Track libraries name textures loosely: only the file name
// (`texture "tr-asphalt.rgb"`), with the case of another system, a folder that is not next to the mesh (TORCS'
// shared data/textures), or an extension the library has since converted (.rgb named, .png shipped).
#pragma once
#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

#include "assets/mesh_data.h"

namespace apex {

class TextureFinder {
 public:
  /// `dirs`: the folders searched, in order (the mesh's own first).
  explicit TextureFinder(const std::vector<std::string>& dirs);

  /// The file for a texture named `as_named` by a mesh in dirs[0]: the name as a path relative to dirs[0], then
  /// its file name in each folder, exactly, then ignoring case, then the same stem with another image extension
  /// (ignoring case). "" when none exists.
  std::string find(const std::string& as_named) const;

 private:
  struct Dir {
    std::filesystem::path path;
    std::unordered_map<std::string, std::string> by_name;  ///< lower-case file name -> file
    std::unordered_map<std::string, std::string> by_stem;  ///< lower-case stem -> first image file with it
  };
  std::vector<Dir> dirs_;
};

/// Resolves the textures of every material of `mesh` (whose fields hold the names as the file wrote them) in the
/// mesh's folder and then `extra_dirs`, and checks each found file opens as an image. A texture that is not
/// found or not readable is cleared (its material draws in its own colour) and listed once in mesh.missing_textures.
void resolve_textures(MeshData& mesh, const std::vector<std::string>& extra_dirs);

}  // namespace apex
