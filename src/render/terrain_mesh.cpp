#include "render/terrain_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "render/gpu_mesh.h"

namespace apex {
namespace {

// A tileable value-noise texture around a base colour (sRGB), for a splat layer: `contrast` is the brightness
// spread, `grain` the number of noise cells across at the finest of three octaves.
GLuint layer_texture(const std::array<float, 3>& srgb, float contrast, int grain, uint32_t seed) {
  constexpr int kSize = 256;
  const auto hash = [&](int i, int j, int o) {
    uint32_t h = static_cast<uint32_t>(i) * 0x8da6b343u ^ static_cast<uint32_t>(j) * 0xd8163841u ^
                 static_cast<uint32_t>(o + 7 * seed) * 0xcb1ab31fu;
    h ^= h >> 13, h *= 0x5bd1e995u, h ^= h >> 15;
    return (h & 0xffffu) / 65535.0f;
  };
  std::vector<uint8_t> px(kSize * kSize * 4);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      float v = 0, amp = 0.5f;
      for (int o = 0, cells = grain / 4; o < 3; ++o, cells *= 2, amp *= 0.5f) {
        const float u = static_cast<float>(x) * cells / kSize, w = static_cast<float>(y) * cells / kSize;
        const int i = static_cast<int>(u), j = static_cast<int>(w);
        const float fu = u - i, fw = w - j, su = fu * fu * (3 - 2 * fu), sw = fw * fw * (3 - 2 * fw);
        const auto h = [&](int a, int b) { return hash(a % cells, b % cells, o); };  // wraps: tileable
        const float n = h(i, j) + (h(i + 1, j) - h(i, j)) * su + (h(i, j + 1) - h(i, j)) * sw +
                        (h(i, j) - h(i + 1, j) - h(i, j + 1) + h(i + 1, j + 1)) * su * sw;
        v += amp * (2 * n - 1);
      }
      const float k = 1.0f + contrast * v;
      for (int c = 0; c < 3; ++c)
        px[(y * kSize + x) * 4 + c] = static_cast<uint8_t>(std::clamp(srgb[c] * k, 0.0f, 1.0f) * 255.0f + 0.5f);
      px[(y * kSize + x) * 4 + 3] = 255;
    }
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, kSize, kSize, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  return t;
}

}  // namespace

GpuTerrain::GpuTerrain(const Terrain& t) : lod_(t), z_lo_(static_cast<float>(t.min_z)), z_hi_(static_cast<float>(t.max_z)) {
  // The padded grid: samples beyond the map repeat its last column or row, so their triangles have no area.
  const int w = lod_.stride(), h = lod_.padded_rows();
  std::vector<float> v(static_cast<size_t>(w) * h * 6);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const int cc = std::min(c, t.columns - 1), rr = std::min(r, t.rows - 1);
      // Normal from central differences (one-sided at the edges).
      const int c0 = std::max(cc - 1, 0), c1 = std::min(cc + 1, t.columns - 1);
      const int r0 = std::max(rr - 1, 0), r1 = std::min(rr + 1, t.rows - 1);
      const double dzdx = (t.sample(c1, rr) - t.sample(c0, rr)) / ((c1 - c0) * t.cell);
      const double dzdy = (t.sample(cc, r0) - t.sample(cc, r1)) / ((r1 - r0) * t.cell);  // rows run south
      const Eigen::Vector3d n = Eigen::Vector3d(-dzdx, -dzdy, 1.0).normalized();
      const Vec3 p = t.sample_position(cc, rr);
      float* o = &v[(static_cast<size_t>(r) * w + c) * 6];
      o[0] = static_cast<float>(p.x()), o[1] = static_cast<float>(p.y()), o[2] = static_cast<float>(p.z());
      o[3] = static_cast<float>(n.x()), o[4] = static_cast<float>(n.y()), o[5] = static_cast<float>(n.z());
    }
  std::vector<uint32_t> idx;
  for (int l = 0; l < kTerrainLevels; ++l)
    for (int m = 0; m < 16; ++m) {
      const std::vector<uint32_t> c = TerrainLod::chunk_indices(l, m, w);
      first_[l][m] = idx.size();
      count_[l][m] = static_cast<GLsizei>(c.size());
      idx.insert(idx.end(), c.begin(), c.end());
    }
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  glGenBuffers(1, &vbo_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);  // a_position (render/shader.cpp binds the names)
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);  // a_normal
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<const void*>(3 * sizeof(float)));
  glGenBuffers(1, &ibo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(idx.size() * sizeof(uint32_t)), idx.data(),
               GL_STATIC_DRAW);
  glBindVertexArray(0);
  layers_ = {layer_texture({0.30f, 0.42f, 0.18f}, 0.35f, 32, 1),   // grass
             layer_texture({0.45f, 0.36f, 0.25f}, 0.30f, 32, 2),   // dirt
             layer_texture({0.50f, 0.48f, 0.45f}, 0.45f, 16, 3),   // rock
             layer_texture({0.93f, 0.94f, 0.97f}, 0.08f, 16, 4)};  // snow
}

GpuTerrain::~GpuTerrain() {
  glDeleteTextures(4, layers_.data());
  if (ibo_) glDeleteBuffers(1, &ibo_);
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
}

size_t GpuTerrain::draw(const Shader& s, bool lit, const Eigen::Vector3f& eye, const Eigen::Matrix4f& cull,
                        const TerrainLodSettings& lod) const {
  const std::vector<TerrainDraw> draws =
      lod_.select(eye, lod, [&](const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) { return box_in_view(cull, lo, hi); });
  s.set("u_model", Eigen::Matrix4f(Eigen::Matrix4f::Identity()));
  s.set("u_alpha_test", 0);
  if (lit) {
    s.set("u_prev_model", Eigen::Matrix4f(Eigen::Matrix4f::Identity()));
    s.set("u_is_car", 0);
    s.set("u_kind", 0);
    s.set("u_has_normal_map", 0);
    s.set("u_base_color", Eigen::Vector4f(1, 1, 1, 1));
    s.set("u_roughness", 0.95f);
    s.set("u_splat", 1);
    s.set("u_splat_z", Eigen::Vector2f(z_lo_, z_hi_));
    const char* names[4] = {"u_splat_grass", "u_splat_dirt", "u_splat_rock", "u_splat_snow"};
    for (int i = 0; i < 4; ++i) {
      glActiveTexture(GL_TEXTURE4 + i);
      glBindTexture(GL_TEXTURE_2D, layers_[i]);
      s.set(names[i], 4 + i);
    }
    glActiveTexture(GL_TEXTURE0);  // the unit the rest of the renderer binds to without selecting one
  }
  glVertexAttrib2f(2, 0.0f, 0.0f);        // a_uv: the splat layers are sampled by world position
  glVertexAttrib4f(3, 1.0f, 0.0f, 0.0f, 1.0f);  // a_tangent: no normal map
  glBindVertexArray(vao_);
  size_t triangles = 0;
  for (const TerrainDraw& d : draws) {
    glDrawElementsBaseVertex(GL_TRIANGLES, count_[d.level][d.mask], GL_UNSIGNED_INT,
                             reinterpret_cast<const void*>(first_[d.level][d.mask] * sizeof(uint32_t)),
                             lod_.base_vertex(d.chunk));
    triangles += static_cast<size_t>(count_[d.level][d.mask]) / 3;
  }
  glBindVertexArray(0);
  if (lit) s.set("u_splat", 0);
  return triangles;
}

}  // namespace apex
