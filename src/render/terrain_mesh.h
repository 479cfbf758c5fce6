// The terrain on the GPU: the height map's samples as one vertex grid (position, normal), every level's and
// stitching's chunk triangles in one index buffer, drawn chunk by chunk at the levels TerrainLod picks; and the
// four splat layers (grass, dirt, rock, snow) the mesh shader blends by slope and height (shaders/mesh.frag).
#pragma once
#include <Eigen/Core>
#include <array>

#include "render/gl.h"
#include "render/shader.h"
#include "render/terrain_lod.h"

namespace apex {

class GpuTerrain {
 public:
  explicit GpuTerrain(const Terrain& t);
  ~GpuTerrain();
  GpuTerrain(const GpuTerrain&) = delete;
  GpuTerrain& operator=(const GpuTerrain&) = delete;

  /// Draws the chunks seen through `cull` (a pass's view-projection) at the levels for `eye`, with `s` (the mesh
  /// shader, `lit`, or the shadow shader). Returns the triangles drawn.
  size_t draw(const Shader& s, bool lit, const Eigen::Vector3f& eye, const Eigen::Matrix4f& cull,
              const TerrainLodSettings& lod) const;
  /// Triangles of one chunk at `level` with stitch `mask`.
  size_t triangles(int level, int mask) const { return count_[level][mask] / 3; }

 private:
  TerrainLod lod_;
  float z_lo_ = 0, z_hi_ = 1;
  GLuint vao_ = 0, vbo_ = 0, ibo_ = 0;
  std::array<GLuint, 4> layers_{};
  std::array<std::array<GLsizei, 16>, kTerrainLevels> count_{};
  std::array<std::array<size_t, 16>, kTerrainLevels> first_{};
};

}  // namespace apex
