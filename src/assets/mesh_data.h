// Imported meshes as plain arrays, in the apex world frame (metres, z up). The same data feeds the collision
// ground (track/track_build) and the renderer. No assimp type appears here.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace apex {

struct MeshMaterial {
  std::string name;
  std::array<float, 4> base_color{1, 1, 1, 1};  ///< linear RGBA factor
  float roughness = 0.8f;                       ///< [-]
  float metallic = 0.0f;                        ///< [-]
  /// Texture files, found on disk and readable (assets/texture_lookup); "" if none, or not found or not readable
  /// (then listed in MeshData::missing_textures). Collision-only imports leave them "".
  std::string base_color_texture;
  std::string normal_texture;
  std::string roughness_texture;                ///< metallic-roughness (glTF) or specular/shininess map
  std::string texture_name;                     ///< the base-colour texture as the file names it: a surface hint
};

/// A run of triangles with one material, from one node of the source file.
struct MeshPart {
  std::string node_name;     ///< the scene node (object) the triangles came from
  std::string mesh_name;
  int material = 0;          ///< index into MeshData::materials
  uint32_t first_index = 0;  ///< into MeshData::indices
  uint32_t index_count = 0;  ///< a multiple of 3
};

struct MeshData {
  std::string source;                 ///< file as given
  std::vector<float> positions;       ///< [m] x, y, z per vertex, world frame (z up), after up axis and scale
  std::vector<float> normals;         ///< unit, per vertex
  std::vector<float> uvs;             ///< u, v per vertex, OpenGL convention (v = 0 at the image's bottom row)
  std::vector<float> tangents;        ///< x, y, z, w per vertex: unit tangent along +u; w = +-1 so that the
                                      ///< bitangent (+v) is w * cross(normal, tangent)
  std::vector<uint32_t> indices;      ///< three per triangle, counter-clockwise seen from the front
  std::vector<MeshPart> parts;
  std::vector<MeshMaterial> materials;
  std::vector<std::string> missing_textures;  ///< "name (reason)" once each: named but not found or not readable
  std::string up_axis;                ///< the source's up axis that was converted from ("y", "z", "-y", ...)
  double scale = 1.0;                 ///< [m per source unit] applied
  bool had_normals = true;            ///< false: normals were generated (smooth)
  bool had_uvs = true;                ///< false: uvs are planar (x, y) / 4 m and tangents along +x

  size_t vertex_count() const { return positions.size() / 3; }
  size_t triangle_count() const { return indices.size() / 3; }
};

}  // namespace apex
