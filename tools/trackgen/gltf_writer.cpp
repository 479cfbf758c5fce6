// glTF 2.0 writer: one mesh, one node and one material per Scene mesh; every attribute in its own buffer view.
#include "gltf_writer.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace trackgen {
namespace {

// Fixed formatting: %.9g round-trips a float32 exactly, so accessor min/max match the data bit for bit.
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

struct Bin {
  std::vector<unsigned char> data;
  std::size_t put(const void* p, std::size_t n) {
    const std::size_t off = data.size();
    data.insert(data.end(), static_cast<const unsigned char*>(p), static_cast<const unsigned char*>(p) + n);
    while (data.size() % 4) data.push_back(0);
    return off;
  }
};

std::string quote(const std::string& s) { return "\"" + s + "\""; }

}  // namespace

void write_gltf(const std::string& dir, const std::string& base, const Scene& scene,
                const std::vector<MaterialDef>& materials) {
  Bin bin;
  std::ostringstream views, accessors, meshes, nodes;
  int nview = 0;
  auto add_view = [&](std::size_t off, std::size_t len, int target) {
    if (nview) views << ",\n";
    views << "    {\"buffer\": 0, \"byteOffset\": " << off << ", \"byteLength\": " << len << ", \"target\": " << target
          << "}";
    return nview++;
  };
  int nacc = 0;
  auto add_accessor = [&](int view, int ctype, std::size_t count, const char* type, const std::string& minmax) {
    if (nacc) accessors << ",\n";
    accessors << "    {\"bufferView\": " << view << ", \"componentType\": " << ctype << ", \"count\": " << count
              << ", \"type\": \"" << type << "\"" << minmax << "}";
    return nacc++;
  };

  std::map<std::string, int> mat_index;
  for (std::size_t i = 0; i < materials.size(); ++i) mat_index[materials[i].name] = static_cast<int>(i);

  int nmesh = 0;
  for (const Mesh& m : scene.meshes) {
    if (m.idx.empty()) continue;
    if (!mat_index.count(m.material)) throw std::runtime_error("gltf: no material definition for " + m.material);
    const std::size_t n = m.pos.size();
    std::vector<float> pos(3 * n), nrm(3 * n), tan(4 * n), uv(2 * n);
    float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
    for (std::size_t v = 0; v < n; ++v) {
      const V3 p = m.pos[v], q = m.normal[v], t = m.tangent[v];
      const float P[3] = {static_cast<float>(p.x), static_cast<float>(p.z), static_cast<float>(-p.y)};
      for (int k = 0; k < 3; ++k) {
        pos[3 * v + k] = P[k];
        lo[k] = std::min(lo[k], P[k]);
        hi[k] = std::max(hi[k], P[k]);
      }
      nrm[3 * v] = static_cast<float>(q.x), nrm[3 * v + 1] = static_cast<float>(q.z), nrm[3 * v + 2] = static_cast<float>(-q.y);
      tan[4 * v] = static_cast<float>(t.x), tan[4 * v + 1] = static_cast<float>(t.z), tan[4 * v + 2] = static_cast<float>(-t.y);
      tan[4 * v + 3] = static_cast<float>(m.tangent_w[v]);
      uv[2 * v] = static_cast<float>(m.uv[v].x), uv[2 * v + 1] = static_cast<float>(m.uv[v].y);
    }
    std::string minmax = ", \"min\": [" + num(lo[0]) + ", " + num(lo[1]) + ", " + num(lo[2]) + "], \"max\": [" +
                         num(hi[0]) + ", " + num(hi[1]) + ", " + num(hi[2]) + "]";
    const int ap = add_accessor(add_view(bin.put(pos.data(), 4 * pos.size()), 4 * pos.size(), 34962), 5126, n, "VEC3", minmax);
    const int an = add_accessor(add_view(bin.put(nrm.data(), 4 * nrm.size()), 4 * nrm.size(), 34962), 5126, n, "VEC3", "");
    const int at = add_accessor(add_view(bin.put(tan.data(), 4 * tan.size()), 4 * tan.size(), 34962), 5126, n, "VEC4", "");
    const int au = add_accessor(add_view(bin.put(uv.data(), 4 * uv.size()), 4 * uv.size(), 34962), 5126, n, "VEC2", "");
    const int ai = add_accessor(add_view(bin.put(m.idx.data(), 4 * m.idx.size()), 4 * m.idx.size(), 34963), 5125,
                                m.idx.size(), "SCALAR", "");
    if (nmesh) meshes << ",\n", nodes << ",\n";
    meshes << "    {\"name\": " << quote(m.material) << ", \"primitives\": [{\"attributes\": {\"POSITION\": " << ap
           << ", \"NORMAL\": " << an << ", \"TANGENT\": " << at << ", \"TEXCOORD_0\": " << au << "}, \"indices\": " << ai
           << ", \"material\": " << mat_index[m.material] << ", \"mode\": 4}]}";
    nodes << "    {\"name\": " << quote(m.material) << ", \"mesh\": " << nmesh << "}";
    ++nmesh;
  }

  // Images and textures: one texture per distinct image file, in first-use order.
  std::vector<std::string> images;
  auto image = [&](const std::string& f) {
    for (std::size_t i = 0; i < images.size(); ++i)
      if (images[i] == f) return static_cast<int>(i);
    images.push_back(f);
    return static_cast<int>(images.size() - 1);
  };
  std::ostringstream mats;
  for (std::size_t i = 0; i < materials.size(); ++i) {
    const MaterialDef& d = materials[i];
    if (i) mats << ",\n";
    mats << "    {\"name\": " << quote(d.name) << ", \"pbrMetallicRoughness\": {\"baseColorTexture\": {\"index\": "
         << image(d.albedo) << "}, \"baseColorFactor\": [" << num(d.factor[0]) << ", " << num(d.factor[1]) << ", "
         << num(d.factor[2]) << ", " << num(d.factor[3]) << "], \"metallicFactor\": 0, \"roughnessFactor\": "
         << num(d.roughness) << "}";
    if (!d.normal.empty()) mats << ", \"normalTexture\": {\"index\": " << image(d.normal) << ", \"scale\": 1}";
    mats << "}";
  }
  std::ostringstream imgs, texs;
  for (std::size_t i = 0; i < images.size(); ++i) {
    if (i) imgs << ",\n", texs << ",\n";
    imgs << "    {\"uri\": \"textures/" << images[i] << "\"}";
    texs << "    {\"sampler\": 0, \"source\": " << i << "}";
  }

  std::ostringstream scene_nodes;
  for (int i = 0; i < nmesh; ++i) scene_nodes << (i ? ", " : "") << i;

  std::ostringstream j;
  j << "{\n  \"asset\": {\"version\": \"2.0\", \"generator\": \"apex_trackgen (tools/trackgen)\"},\n"
    << "  \"scene\": 0,\n  \"scenes\": [{\"name\": \"apex_park\", \"nodes\": [" << scene_nodes.str() << "]}],\n"
    << "  \"nodes\": [\n" << nodes.str() << "\n  ],\n"
    << "  \"meshes\": [\n" << meshes.str() << "\n  ],\n"
    << "  \"materials\": [\n" << mats.str() << "\n  ],\n"
    << "  \"textures\": [\n" << texs.str() << "\n  ],\n"
    << "  \"images\": [\n" << imgs.str() << "\n  ],\n"
    << "  \"samplers\": [{\"magFilter\": 9729, \"minFilter\": 9987, \"wrapS\": 10497, \"wrapT\": 10497}],\n"
    << "  \"buffers\": [{\"uri\": \"" << base << ".bin\", \"byteLength\": " << bin.data.size() << "}],\n"
    << "  \"bufferViews\": [\n" << views.str() << "\n  ],\n"
    << "  \"accessors\": [\n" << accessors.str() << "\n  ]\n}\n";

  std::ofstream fj(dir + "/" + base + ".gltf", std::ios::binary);
  fj << j.str();
  std::ofstream fb(dir + "/" + base + ".bin", std::ios::binary);
  fb.write(reinterpret_cast<const char*>(bin.data.data()), static_cast<std::streamsize>(bin.data.size()));
  if (!fj || !fb) throw std::runtime_error("gltf: cannot write " + dir + "/" + base);
}

}  // namespace trackgen
