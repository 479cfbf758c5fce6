// Writes a binary glTF (.glb) track of about N triangles for the load benchmarks: a square grid of asphalt with
// gentle height undulation (so the collision tree is not degenerate-flat), y up as glTF requires.
//   make_grid_mesh TRIANGLES OUT.glb
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: make_grid_mesh TRIANGLES OUT.glb\n");
    return 2;
  }
  const long want = std::atol(argv[1]);
  if (want < 2) {
    std::fprintf(stderr, "make_grid_mesh: TRIANGLES must be >= 2\n");
    return 2;
  }
  const int n = static_cast<int>(std::ceil(std::sqrt(want / 2.0)));  // n x n cells, 2 triangles each
  const double size = 2000.0, cell = size / n;                        // [m]
  std::vector<float> pos;
  pos.reserve(3ul * (n + 1) * (n + 1));
  float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = -0.5 * size + i * cell, z = -0.5 * size + j * cell;
      const double y = 2.0 * std::sin(x / 97.0) * std::cos(z / 131.0);  // +-2 m, grades below 3 %
      const float v[3] = {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], v[k]), hi[k] = std::max(hi[k], v[k]), pos.push_back(v[k]);
    }
  std::vector<uint32_t> idx;
  idx.reserve(6ul * n * n);
  const auto id = [&](int i, int j) { return static_cast<uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {  // counter-clockwise seen from +y (up)
      idx.insert(idx.end(), {id(i, j), id(i, j + 1), id(i + 1, j + 1)});
      idx.insert(idx.end(), {id(i, j), id(i + 1, j + 1), id(i + 1, j)});
    }
  const size_t pos_bytes = pos.size() * 4, idx_bytes = idx.size() * 4;
  char json[2048];
  std::snprintf(json, sizeof json,
                "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],"
                "\"nodes\":[{\"name\":\"road\",\"mesh\":0}],\"materials\":[{\"name\":\"asphalt\"}],"
                "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"indices\":1,\"material\":0}]}],"
                "\"buffers\":[{\"byteLength\":%zu}],"
                "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":%zu},"
                "{\"buffer\":0,\"byteOffset\":%zu,\"byteLength\":%zu}],"
                "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":%zu,\"type\":\"VEC3\","
                "\"min\":[%g,%g,%g],\"max\":[%g,%g,%g]},"
                "{\"bufferView\":1,\"componentType\":5125,\"count\":%zu,\"type\":\"SCALAR\"}]}",
                pos_bytes + idx_bytes, pos_bytes, pos_bytes, idx_bytes, pos.size() / 3, lo[0], lo[1], lo[2], hi[0],
                hi[1], hi[2], idx.size());
  std::string j(json);
  while (j.size() % 4) j += ' ';
  const uint32_t total = static_cast<uint32_t>(12 + 8 + j.size() + 8 + pos_bytes + idx_bytes);
  std::ofstream out(argv[2], std::ios::binary);
  const auto u32 = [&](uint32_t v) { out.write(reinterpret_cast<const char*>(&v), 4); };
  u32(0x46546C67), u32(2), u32(total);                       // "glTF", version, length
  u32(static_cast<uint32_t>(j.size())), u32(0x4E4F534A);      // JSON chunk
  out.write(j.data(), static_cast<std::streamsize>(j.size()));
  u32(static_cast<uint32_t>(pos_bytes + idx_bytes)), u32(0x004E4942);  // BIN chunk
  out.write(reinterpret_cast<const char*>(pos.data()), static_cast<std::streamsize>(pos_bytes));
  out.write(reinterpret_cast<const char*>(idx.data()), static_cast<std::streamsize>(idx_bytes));
  std::printf("%s: %zu triangles, %zu vertices, %.0f m cells\n", argv[2], idx.size() / 3, pos.size() / 3, cell);
  return out ? 0 : 1;
}
