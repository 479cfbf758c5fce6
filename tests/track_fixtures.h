// Small track meshes written by the tests themselves (OBJ, glTF 2.0 with an embedded buffer, AC3D), so each
// importer path is exercised on a file whose contents the test knows exactly.
#pragma once
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace apex::test {

/// A scratch folder of this process's own (CTest runs each test in its own process, two at once with -j2: tests
/// that write the same fixture must not share a folder).
inline std::string temp_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("apex_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d.string();
}

inline void write_file(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

/// OBJ, y up: a 100 m x 100 m road quad ("road"/asphalt) centred on the origin and a 30 m wide verge east of it
/// (object "verge", material "Material.001": matched by the node name).
inline std::string write_obj_track(const std::string& dir) {
  write_file(dir + "/pad.mtl", "newmtl asphalt\nKd 0.2 0.2 0.2\nnewmtl Material.001\nKd 0.1 0.6 0.1\n");
  write_file(dir + "/pad.obj",
             "mtllib pad.mtl\n"
             "o road\nv -50 0 -50\nv 50 0 -50\nv 50 0 50\nv -50 0 50\nusemtl asphalt\nf 1 4 3\nf 1 3 2\n"
             "o verge\nv 50 0 -50\nv 80 0 -50\nv 80 0 50\nv 50 0 50\nusemtl Material.001\nf 5 8 7\nf 5 7 6\n");
  return dir + "/pad.obj";
}

/// AC3D (y up, TORCS style): the same road quad and verge as objects "road" and "verge", materials "asphalt" and
/// "grass", the road lifted 1 m with `loc`.
inline std::string write_ac_track(const std::string& dir) {
  const std::string mat = " rgb 0.5 0.5 0.5  amb 0.2 0.2 0.2  emis 0 0 0  spec 0 0 0  shi 0  trans 0\n";
  write_file(dir + "/pad.ac",
             "AC3Db\nMATERIAL \"asphalt\"" + mat + "MATERIAL \"grass\"" + mat +
                 "OBJECT world\nkids 2\n"
                 "OBJECT poly\nname \"road\"\nloc 0 1 0\nnumvert 4\n-50 0 -50\n50 0 -50\n50 0 50\n-50 0 50\n"
                 "numsurf 1\nSURF 0x10\nmat 0\nrefs 4\n0 0 0\n3 0 1\n2 1 1\n1 1 0\nkids 0\n"
                 "OBJECT poly\nname \"verge\"\nloc 0 1 0\nnumvert 4\n50 0 -50\n80 0 -50\n80 0 50\n50 0 50\n"
                 "numsurf 1\nSURF 0x10\nmat 1\nrefs 4\n0 0 0\n3 0 1\n2 1 1\n1 1 0\nkids 0\n");
  return dir + "/pad.ac";
}

inline std::string base64(const std::vector<uint8_t>& d) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < d.size(); i += 3) {
    const uint32_t n = (d[i] << 16) | ((i + 1 < d.size() ? d[i + 1] : 0) << 8) | (i + 2 < d.size() ? d[i + 2] : 0);
    out += k[(n >> 18) & 63];
    out += k[(n >> 12) & 63];
    out += i + 1 < d.size() ? k[(n >> 6) & 63] : '=';
    out += i + 2 < d.size() ? k[n & 63] : '=';
  }
  return out;
}

/// glTF 2.0 (y up by spec), one mesh with two primitives: an asphalt quad 200 m x 200 m at glTF y = 2 (world
/// z = 2) and a grass quad east of it, in a node translated by (10, 0, 0). `inverted` winds every triangle
/// clockwise and points the normals down (an exporter with flipped normals).
inline std::string write_gltf_track(const std::string& dir, bool inverted = false, const std::string& name = "pad") {
  // glTF coordinates (X, Y, Z) with Y up; world = (X, -Z, Y).
  const std::vector<float> pos = {-100, 2, 100, 100, 2, 100, 100, 2, -100, -100, 2, -100,   // asphalt
                                  100, 2, 100, 140, 2, 100, 140, 2, -100, 100, 2, -100};    // grass
  const float ny = inverted ? -1.0f : 1.0f;
  std::vector<float> nrm, uv;
  for (int i = 0; i < 8; ++i) nrm.insert(nrm.end(), {0, ny, 0});
  for (int i = 0; i < 8; ++i) uv.insert(uv.end(), {pos[3 * i] / 10.0f, pos[3 * i + 2] / 10.0f});
  std::vector<uint32_t> idx = {0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7};  // counter-clockwise seen from +Y
  if (inverted)
    for (size_t t = 0; t < idx.size(); t += 3) std::swap(idx[t + 1], idx[t + 2]);
  std::vector<uint8_t> buf;
  const auto append = [&](const void* p, size_t n) {
    buf.insert(buf.end(), static_cast<const uint8_t*>(p), static_cast<const uint8_t*>(p) + n);
  };
  append(pos.data(), pos.size() * 4);
  append(nrm.data(), nrm.size() * 4);
  append(uv.data(), uv.size() * 4);
  append(idx.data(), idx.size() * 4);
  const std::string json = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
 "nodes":[{"name":"pad","mesh":0,"translation":[10,0,0]}],
 "meshes":[{"name":"pad","primitives":[
   {"attributes":{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2},"indices":3,"material":0},
   {"attributes":{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2},"indices":4,"material":1}]}],
 "materials":[{"name":"asphalt","pbrMetallicRoughness":{"baseColorFactor":[0.2,0.2,0.2,1],"metallicFactor":0,"roughnessFactor":0.9}},
              {"name":"grass","pbrMetallicRoughness":{"baseColorFactor":[0.1,0.5,0.1,1],"metallicFactor":0}}],
 "buffers":[{"byteLength":)" + std::to_string(buf.size()) + R"(,"uri":"data:application/octet-stream;base64,)" +
                           base64(buf) + R"("}],
 "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":96},{"buffer":0,"byteOffset":96,"byteLength":96},
                {"buffer":0,"byteOffset":192,"byteLength":64},{"buffer":0,"byteOffset":256,"byteLength":24},
                {"buffer":0,"byteOffset":280,"byteLength":24}],
 "accessors":[{"bufferView":0,"componentType":5126,"count":8,"type":"VEC3","min":[-100,2,-100],"max":[140,2,100]},
              {"bufferView":1,"componentType":5126,"count":8,"type":"VEC3"},
              {"bufferView":2,"componentType":5126,"count":8,"type":"VEC2"},
              {"bufferView":3,"componentType":5125,"count":6,"type":"SCALAR"},
              {"bufferView":4,"componentType":5125,"count":6,"type":"SCALAR"}]})";
  const std::string path = dir + "/" + name + ".gltf";
  write_file(path, json);
  return path;
}

}  // namespace apex::test
