// A MeshData uploaded to the GPU: one VAO (position, normal, uv, tangent) and its parts with resolved materials.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "assets/mesh_data.h"
#include "render/gl.h"
#include "render/texture.h"

namespace apex {

/// How the scene shader treats a material, chosen from its name.
enum class MaterialKind : int { kOpaque = 0, kPaint = 1, kGlass = 2, kLamp = 3, kTailLamp = 4 };

struct GpuMaterial {
  Eigen::Vector4f base_color{1, 1, 1, 1};  ///< linear
  float roughness = 0.8f;
  GLuint albedo = 0, normal = 0;
  bool has_normal_map = false;
  bool cutout = false;  ///< the albedo has texels with alpha below one half (trees, fences): alpha-tested
  MaterialKind kind = MaterialKind::kOpaque;
};

struct GpuPart {
  int material = 0;
  uint32_t first_index = 0, index_count = 0;
};

class GpuMesh {
 public:
  GpuMesh() = default;
  GpuMesh(const MeshData& mesh, TextureCache& textures);
  ~GpuMesh();
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;

  GLuint vao() const { return vao_; }
  const std::vector<GpuPart>& parts() const { return parts_; }
  const std::vector<GpuMaterial>& materials() const { return materials_; }
  size_t triangles() const { return triangles_; }

 private:
  GLuint vao_ = 0, vbo_[4] = {0, 0, 0, 0}, ebo_ = 0;
  std::vector<GpuPart> parts_;
  std::vector<GpuMaterial> materials_;
  size_t triangles_ = 0;
};

MaterialKind material_kind(const std::string& name);

}  // namespace apex
