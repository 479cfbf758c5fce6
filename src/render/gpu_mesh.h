// A MeshData uploaded to the GPU: one VAO (position, normal, uv, tangent) and its draws with resolved materials:
// the triangles grouped by material within square chunks of the mesh (one chunk for a small mesh), so that a
// mesh of hundreds of nodes is a few draws per material and the chunks out of view are skipped.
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

/// One draw: the triangles of one material in one spatial chunk of the mesh, with their bounds for culling.
struct GpuPart {
  int material = 0;
  uint32_t first_index = 0, index_count = 0;
  Eigen::Vector3f lo{0, 0, 0}, hi{0, 0, 0};  ///< [m] bounds in the mesh's frame
};

/// Triangles per spatial chunk of a big mesh (GpuMesh): few draws, yet a view of one corner of a big track skips
/// most of it.
constexpr size_t kTrianglesPerChunk = 32768;

/// Whether a box in world coordinates may be seen through `view_proj` (false only when all its corners are
/// outside one clip plane).
bool box_in_view(const Eigen::Matrix4f& view_proj, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi);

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
