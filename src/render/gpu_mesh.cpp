#include "render/gpu_mesh.h"

#include <algorithm>
#include <cctype>
#include <cmath>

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

bool box_in_view(const Eigen::Matrix4f& vp, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  // Clip space before the divide: a point is inside when -w <= x, y, z <= w. The box is out when all eight
  // corners are beyond the same one of the six planes.
  int out[6] = {0, 0, 0, 0, 0, 0};
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector4f p = vp * Eigen::Vector4f(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(),
                                                   c & 4 ? hi.z() : lo.z(), 1.0f);
    for (int a = 0; a < 3; ++a) {
      out[2 * a] += p[a] < -p.w();
      out[2 * a + 1] += p[a] > p.w();
    }
  }
  for (int k : out)
    if (k == 8) return false;
  return true;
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
  // Draws: per square chunk of about kTrianglesPerChunk triangles (by centroid, on the horizontal plane), one per
  // material; the parts (often hundreds of nodes) are regrouped. Software GL runs the vertex shader over each
  // draw's whole index range, so per-node draws would cost the full vertex count each.
  const int nmat = std::max<int>(1, static_cast<int>(m.materials.size()));
  const size_t nt = m.indices.size() / 3;
  std::vector<int> tri_material(nt, 0);
  for (const MeshPart& p : m.parts)
    std::fill(tri_material.begin() + p.first_index / 3, tri_material.begin() + (p.first_index + p.index_count) / 3,
              std::clamp(p.material, 0, nmat - 1));
  const auto vtx = [&](uint32_t v) {
    return Eigen::Vector3f(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]);
  };
  Eigen::Vector2f lo(1e30f, 1e30f), hi(-1e30f, -1e30f);
  std::vector<Eigen::Vector2f> centroid(nt);
  for (size_t t = 0; t < nt; ++t) {
    centroid[t] = ((vtx(m.indices[3 * t]) + vtx(m.indices[3 * t + 1]) + vtx(m.indices[3 * t + 2])) / 3.0f).head<2>();
    lo = lo.cwiseMin(centroid[t]), hi = hi.cwiseMax(centroid[t]);
  }
  int nx = 1, ny = 1;
  if (nt > 2 * kTrianglesPerChunk) {
    const float w = std::max(hi.x() - lo.x(), 1e-3f), h = std::max(hi.y() - lo.y(), 1e-3f);
    const float side = std::sqrt(w * h * kTrianglesPerChunk / static_cast<float>(nt));
    nx = std::clamp(static_cast<int>(std::ceil(w / side)), 1, 256);
    ny = std::clamp(static_cast<int>(std::ceil(h / side)), 1, 256);
  }
  const float cw = std::max(hi.x() - lo.x(), 1e-3f) / nx, ch = std::max(hi.y() - lo.y(), 1e-3f) / ny;
  // Counting sort of the triangles by (chunk, material), stable.
  const size_t keys = static_cast<size_t>(nx) * ny * nmat;
  std::vector<uint32_t> key(nt), start(keys + 1, 0);
  for (size_t t = 0; t < nt; ++t) {
    const int ix = std::clamp(static_cast<int>((centroid[t].x() - lo.x()) / cw), 0, nx - 1);
    const int iy = std::clamp(static_cast<int>((centroid[t].y() - lo.y()) / ch), 0, ny - 1);
    key[t] = static_cast<uint32_t>((static_cast<size_t>(iy) * nx + ix) * nmat + tri_material[t]);
    ++start[key[t] + 1];
  }
  for (size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
  std::vector<uint32_t> indices(3 * nt), next(start.begin(), start.end() - 1);
  for (size_t t = 0; t < nt; ++t) std::copy_n(m.indices.begin() + 3 * t, 3, indices.begin() + 3 * next[key[t]]++);
  for (size_t k = 0; k < keys; ++k) {
    if (start[k + 1] == start[k]) continue;
    GpuPart part{static_cast<int>(k % nmat), 3 * start[k], 3 * (start[k + 1] - start[k])};
    part.lo = Eigen::Vector3f::Constant(1e30f), part.hi = Eigen::Vector3f::Constant(-1e30f);
    for (uint32_t i = part.first_index; i < part.first_index + part.index_count; ++i)
      part.lo = part.lo.cwiseMin(vtx(indices[i])), part.hi = part.hi.cwiseMax(vtx(indices[i]));
    parts_.push_back(part);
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
