#include "render/gpu_mesh.h"

#include <algorithm>
#include <cctype>

namespace apex {

MaterialKind material_kind(const std::string& name) {
  std::string n = name;
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::tolower(c); });
  if (n.find("paint") != std::string::npos) return MaterialKind::kPaint;
  if (n.find("glass") != std::string::npos) return MaterialKind::kGlass;
  if (n.find("taillight") != std::string::npos) return MaterialKind::kTailLamp;
  if (n.find("headlight") != std::string::npos) return MaterialKind::kLamp;
  return MaterialKind::kOpaque;
}

GpuMesh::GpuMesh(const MeshData& m, TextureCache& textures) {
  const size_t n = m.vertex_count();
  // Meshes without render data get flat stand-ins: up-facing normals, zero uvs, +x tangents.
  std::vector<float> normals = m.normals, uvs = m.uvs, tangents = m.tangents;
  if (normals.size() != 3 * n) normals.assign(3 * n, 0.f);
  if (uvs.size() != 2 * n) uvs.assign(2 * n, 0.f);
  if (tangents.size() != 4 * n) {
    tangents.assign(4 * n, 0.f);
    for (size_t i = 0; i < n; ++i) tangents[4 * i] = 1.f, tangents[4 * i + 3] = 1.f;
  }
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  glGenBuffers(4, vbo_);
  const std::vector<float>* arrays[4] = {&m.positions, &normals, &uvs, &tangents};
  const int comps[4] = {3, 3, 2, 4};
  for (int a = 0; a < 4; ++a) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo_[a]);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(arrays[a]->size() * sizeof(float)), arrays[a]->data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(a);
    glVertexAttribPointer(a, comps[a], GL_FLOAT, GL_FALSE, 0, nullptr);
  }
  // One draw per material: the parts (often hundreds of nodes) are regrouped by material. Software GL runs the
  // vertex shader over each draw's whole index range, so per-node draws cost the full vertex count each.
  const int nmat = std::max<int>(1, static_cast<int>(m.materials.size()));
  std::vector<std::vector<uint32_t>> by_mat(nmat);
  if (m.parts.empty()) by_mat[0] = m.indices;
  for (const MeshPart& p : m.parts) {
    const int k = std::clamp(p.material, 0, nmat - 1);
    by_mat[k].insert(by_mat[k].end(), m.indices.begin() + p.first_index,
                     m.indices.begin() + p.first_index + p.index_count);
  }
  std::vector<uint32_t> indices;
  indices.reserve(m.indices.size());
  for (int k = 0; k < nmat; ++k) {
    if (by_mat[k].empty()) continue;
    parts_.push_back({k, static_cast<uint32_t>(indices.size()), static_cast<uint32_t>(by_mat[k].size())});
    indices.insert(indices.end(), by_mat[k].begin(), by_mat[k].end());
  }
  glGenBuffers(1, &ebo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(uint32_t)), indices.data(),
               GL_STATIC_DRAW);
  glBindVertexArray(0);
  triangles_ = m.triangle_count();

  for (const MeshMaterial& mm : m.materials) {
    GpuMaterial g;
    g.base_color = {mm.base_color[0], mm.base_color[1], mm.base_color[2], mm.base_color[3]};
    g.roughness = mm.roughness;
    g.kind = material_kind(mm.name);
    g.albedo = mm.base_color_texture.empty() ? textures.solid(0xffffffffu)
                                              : textures.get(mm.base_color_texture, true, 0xffffffffu, &g.cutout);
    g.has_normal_map = !mm.normal_texture.empty();
    g.normal = g.has_normal_map ? textures.get(mm.normal_texture, false, 0x8080ffffu) : textures.solid(0x8080ffffu);
    materials_.push_back(g);
  }
  if (materials_.empty()) {
    GpuMaterial g;
    g.albedo = textures.solid(0xccccccffu);
    g.normal = textures.solid(0x8080ffffu);
    materials_.push_back(g);
  }
}

GpuMesh::~GpuMesh() {
  if (vao_) glDeleteVertexArrays(1, &vao_);
  glDeleteBuffers(4, vbo_);
  if (ebo_) glDeleteBuffers(1, &ebo_);
}

}  // namespace apex
