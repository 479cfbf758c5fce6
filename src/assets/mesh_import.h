// assimp import of any format it reads (glTF 2.0 .gltf/.glb, OBJ, FBX, COLLADA, AC3D .ac/.acc, 3DS, ...) into
// MeshData. The node tree is walked and its transforms applied, so node (object) names survive.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "assets/mesh_data.h"

namespace apex {

struct MeshImportOptions {
  /// The source's up axis: "x", "y", "z" or negated ("-y"). Empty: from the file (FBX metadata) or the format's
  /// convention (glTF, OBJ, COLLADA, AC3D, FBX: y; 3DS, Blender, STL, PLY: z).
  std::string up_axis;
  /// [m per source unit]; 0: from the file where it says (FBX UnitScaleFactor), else 1.
  double scale = 0.0;
  /// Also compute what only the renderer needs (tangents, uv fix-ups). Collision-only loads skip it.
  bool render_data = true;
  /// Folders searched for textures after the mesh's own (render_data only; assets/texture_lookup.h).
  std::vector<std::string> texture_dirs;
};

/// The up axis a format uses by convention ("y" or "z") for a file name's extension.
std::string conventional_up_axis(const std::string& path);

/// Throws InputError naming the file: missing, unreadable or unsupported format (with assimp's reason), no
/// triangles, bad option values.
MeshData import_mesh(const std::string& path, const MeshImportOptions& options = {});

}  // namespace apex
