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
  glGenBuffers(1, &ebo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.indices.size() * sizeof(uint32_t)),
               m.indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  triangles_ = m.triangle_count();

  for (const MeshMaterial& mm : m.materials) {
    GpuMaterial g;
    g.base_color = {mm.base_color[0], mm.base_color[1], mm.base_color[2], mm.base_color[3]};
    g.roughness = mm.roughness;
    g.kind = material_kind(mm.name);
    g.albedo = mm.base_color_texture.empty() ? textures.solid(0xffffffffu)
                                              : textures.get(mm.base_color_texture, true, 0xffffffffu);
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
  for (const MeshPart& p : m.parts)
    parts_.push_back({std::clamp(p.material, 0, static_cast<int>(materials_.size()) - 1), p.first_index, p.index_count});
  if (parts_.empty()) parts_.push_back({0, 0, static_cast<uint32_t>(m.indices.size())});
}

GpuMesh::~GpuMesh() {
  if (vao_) glDeleteVertexArrays(1, &vao_);
  glDeleteBuffers(4, vbo_);
  if (ebo_) glDeleteBuffers(1, &ebo_);
}

}  // namespace apex
