// Meshes that attack the importer (issue 13): a glTF whose node tree is 30,000 levels deep (assimp's recursion
// overflowed the stack at 20,000: a segfault) imports, and a glb whose JSON chunk length is a lie is refused from
// its header at once (it cost 2.1 GB and 22 s inside assimp).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "assets/mesh_import.h"
#include "core/error.h"
#include "error_of.h"

namespace apex {
namespace {

namespace fs = std::filesystem;

fs::path temp(const std::string& name) { return fs::temp_directory_path() / ("apex_mesh_hardening_" + name); }

// One triangle (0,0,0) (1,0,0) (0,0,1) in a y-up glTF, its buffer inline as base64, under `depth` nested nodes.
std::string deep_gltf(int depth) {
  // Three float32 vertices: base64 of the 36 bytes.
  const std::string b64 = "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAAAAAAIA/";
  std::string nodes;
  for (int i = 0; i < depth; ++i) {
    nodes += i ? "," : "";
    nodes += i + 1 < depth ? "{\"children\":[" + std::to_string(i + 1) + "]}" : "{\"mesh\":0}";
  }
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[)" + nodes +
         R"(],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
         R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,0,1]}],)"
         R"("bufferViews":[{"buffer":0,"byteLength":36}],)"
         R"("buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)" + b64 + R"("}]})";
}

TEST(MeshHardening, DeepNodeTreeImportsWithoutOverflowingTheStack) {
  const fs::path f = temp("deep.gltf");
  std::ofstream(f) << deep_gltf(30000);
  const MeshData m = import_mesh(f.string());
  EXPECT_EQ(m.indices.size(), 3u);  // the one triangle at the bottom of the tree
  fs::remove(f);
}

void put32(std::ofstream& o, uint32_t v) {
  const char b[4] = {char(v & 0xff), char(v >> 8 & 0xff), char(v >> 16 & 0xff), char(v >> 24 & 0xff)};
  o.write(b, 4);
}

// A glb whose JSON chunk claims 2 GB in a 100-byte file, and one whose total length is longer than the file:
// refused by the header check in well under a second, naming the file.
TEST(MeshHardening, GlbWithLyingLengthsIsRefusedFromItsHeader) {
  const std::string json = R"({"asset":{"version":"2.0"}})";
  for (const bool lie_total : {false, true}) {
    const fs::path f = temp(lie_total ? "total.glb" : "chunk.glb");
    {
      std::ofstream o(f, std::ios::binary);
      const uint32_t total = 12 + 8 + static_cast<uint32_t>(json.size());
      o.write("glTF", 4);
      put32(o, 2);
      put32(o, lie_total ? total + 1000000 : total);
      put32(o, lie_total ? static_cast<uint32_t>(json.size()) : 2000000000u);
      o.write("JSON", 4);
      o << json;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const std::string e = test::error_of([&] { import_mesh(f.string()); });
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
    EXPECT_EQ(e.rfind(f.string() + ": glb ", 0), 0u) << e;
    EXPECT_NE(e.find(lie_total ? "truncated or corrupt" : "more than the"), std::string::npos) << e;
    fs::remove(f);
  }
}

// A file whose content is not its extension's format is refused before assimp asks every other importer to try:
// a 28-byte ".glb" holding "ghneOSNJ{vertexarray (attrib" (found by fuzz_mesh) overflowed a heap buffer in the
// importer that took it up.
TEST(MeshHardening, ContentThatIsNotTheExtensionsFormatIsRefused) {
  const fs::path f = temp("notglb.glb");
  std::ofstream(f, std::ios::binary) << "ghneOSNJ{vertexarray (attrib";
  EXPECT_EQ(test::error_of([&] { import_mesh(f.string()); }),
            f.string() + ": cannot import mesh: the content is not what its extension (.glb) says: no importer of "
                         "that format recognises it");
  fs::remove(f);
}

// libassimp's internal assertions (on in Debian's build) abort the process; apex's handler makes them the file's
// error. The input is fuzz_mesh's finding (tests/corpus/mesh/regression_ac3d_assimp_assert: its first byte picks
// the AC3D format), which failed TriangulateProcess.cpp's check.
TEST(MeshHardening, AnImportersFailedAssertionIsTheFilesError) {
  std::ifstream in(std::string(APEX_SOURCE_DIR) + "/tests/corpus/mesh/regression_ac3d_assimp_assert", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 10u);
  const fs::path f = temp("assert.ac");
  std::ofstream(f, std::ios::binary) << bytes.substr(1);
  const std::string e = test::error_of([&] { import_mesh(f.string()); });
  EXPECT_EQ(e.rfind(f.string() + ": cannot import mesh: the importer failed its own check (", 0), 0u) << e;
  fs::remove(f);
}

}  // namespace
}  // namespace apex
