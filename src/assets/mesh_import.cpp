#include "assets/mesh_import.h"

#include <assimp/BaseImporter.h>
#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <fstream>
#include <cstring>
#include <exception>
#include <vector>

#include <pthread.h>

#include "assets/texture_lookup.h"
#include "core/text.h"
#include "core/error.h"
#include "io/file_bytes.h"

// Debian's libassimp is built with its internal assertions on (ASSIMP_BUILD_DEBUG), and a failed one calls
// abort(): a malformed AC3D file tripped TriangulateProcess.cpp's (found by fuzz_mesh). This definition takes the
// place of the library's own (exported from the binary: src/CMakeLists.txt) and throws instead; the import turns
// it into the file's error.
namespace Assimp {
struct AssertionFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};
[[noreturn]] void aiAssertViolation(const char* expression, const char* file, int line) {
  throw AssertionFailed(std::string("the importer failed its own check (") + (expression ? expression : "?") +
                        " at " + (file ? file : "?") + ":" + std::to_string(line) + ")");
}
}  // namespace Assimp

namespace apex {
namespace {

namespace fs = std::filesystem;

// Rotation taking the source's up axis to +z (right-handed, so winding is kept): world = R * source.
aiMatrix3x3 up_rotation(const std::string& up) {
  if (up == "z") return aiMatrix3x3(1, 0, 0, 0, 1, 0, 0, 0, 1);
  if (up == "y") return aiMatrix3x3(1, 0, 0, 0, 0, -1, 0, 1, 0);    // (x, y, z) -> (x, -z, y)
  if (up == "-y") return aiMatrix3x3(1, 0, 0, 0, 0, 1, 0, -1, 0);   // (x, y, z) -> (x, z, -y)
  if (up == "x") return aiMatrix3x3(0, 0, -1, 0, 1, 0, 1, 0, 0);    // (x, y, z) -> (-z, y, x)
  if (up == "-x") return aiMatrix3x3(0, 0, 1, 0, 1, 0, -1, 0, 0);   // (x, y, z) -> (z, y, -x)
  return aiMatrix3x3(1, 0, 0, 0, -1, 0, 0, 0, -1);                   // "-z": (x, y, z) -> (x, -y, -z)
}

// The first texture of the first of `types` the material has, as the file names it (resolved later:
// assets/texture_lookup). AC3D's multi-layer materials (TORCS .acc: base, tiled, skids, shad) give their first
// layer, the base colour. AC3D's `empty_texture_no_mapping` (an unused layer) means none.
std::string texture(const aiMaterial& m, std::initializer_list<aiTextureType> types) {
  for (aiTextureType t : types) {
    aiString s;
    if (m.GetTextureCount(t) > 0 && m.GetTexture(t, 0, &s) == AI_SUCCESS && s.length > 0)
      return lower(s.C_Str()).rfind("empty_texture", 0) == 0 ? "" : s.C_Str();
  }
  return "";
}

MeshMaterial material(const aiMaterial& m) {
  MeshMaterial out;
  aiString name;
  if (m.Get(AI_MATKEY_NAME, name) == AI_SUCCESS) out.name = name.C_Str();
  aiColor4D c;
  if (m.Get(AI_MATKEY_BASE_COLOR, c) == AI_SUCCESS || m.Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS) {
    out.base_color = {c.r, c.g, c.b, c.a};
  }
  float f = 0.0f;
  if (m.Get(AI_MATKEY_ROUGHNESS_FACTOR, f) == AI_SUCCESS) out.roughness = f;
  if (m.Get(AI_MATKEY_METALLIC_FACTOR, f) == AI_SUCCESS) out.metallic = f;
  out.base_color_texture = texture(m, {aiTextureType_BASE_COLOR, aiTextureType_DIFFUSE});
  out.texture_name = out.base_color_texture;
  out.normal_texture = texture(m, {aiTextureType_NORMALS, aiTextureType_NORMAL_CAMERA, aiTextureType_HEIGHT});
  out.roughness_texture = texture(m, {aiTextureType_DIFFUSE_ROUGHNESS, aiTextureType_UNKNOWN, aiTextureType_SHININESS});
  return out;
}

void normalize(float* v) {
  const float n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (n > 0.0f) v[0] /= n, v[1] /= n, v[2] /= n;
}

struct Walker {
  const aiScene& scene;
  const aiMatrix3x3 up;
  const float scale;
  const bool render;
  MeshData& out;

  // The node tree, depth first with an explicit stack (its depth is the file's to choose, not the call stack's).
  void tree(const aiNode& root) {
    std::vector<std::pair<const aiNode*, aiMatrix4x4>> todo{{&root, aiMatrix4x4()}};
    while (!todo.empty()) {
      const auto [n, parent] = todo.back();
      todo.pop_back();
      const aiMatrix4x4 global = parent * n->mTransformation;
      aiMatrix3x3 linear(global);
      const bool mirrored = linear.Determinant() < 0.0f;
      aiMatrix3x3 normal_matrix = linear;
      normal_matrix.Inverse().Transpose();
      for (unsigned k = 0; k < n->mNumMeshes; ++k)
        mesh(*scene.mMeshes[n->mMeshes[k]], *n, global, linear, normal_matrix, mirrored);
      for (unsigned c = n->mNumChildren; c-- > 0;) todo.emplace_back(n->mChildren[c], global);  // first child next
    }
  }

  void mesh(const aiMesh& m, const aiNode& n, const aiMatrix4x4& global, const aiMatrix3x3& linear,
            const aiMatrix3x3& normal_matrix, bool mirrored) {
    if (!(m.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || m.mNumVertices == 0) return;
    const uint32_t base = static_cast<uint32_t>(out.vertex_count());
    for (unsigned i = 0; i < m.mNumVertices; ++i) {
      const aiVector3D p = up * (global * m.mVertices[i]) * scale;
      out.positions.insert(out.positions.end(), {p.x, p.y, p.z});
      if (!render) continue;
      aiVector3D nn = m.HasNormals() ? up * (normal_matrix * m.mNormals[i]) : aiVector3D(0, 0, 1);
      float nv[3] = {nn.x, nn.y, nn.z};
      normalize(nv);
      out.normals.insert(out.normals.end(), nv, nv + 3);
      if (m.HasTextureCoords(0)) {
        out.uvs.insert(out.uvs.end(), {m.mTextureCoords[0][i].x, m.mTextureCoords[0][i].y});
      } else {
        out.uvs.insert(out.uvs.end(), {p.x / 4.0f, p.y / 4.0f});
      }
      float t[4] = {1, 0, 0, 1};
      if (m.HasTangentsAndBitangents() && m.HasTextureCoords(0)) {
        const aiVector3D tt = up * (linear * m.mTangents[i]), bb = up * (linear * m.mBitangents[i]);
        t[0] = tt.x, t[1] = tt.y, t[2] = tt.z;
        const aiVector3D nb(nv[1] * t[2] - nv[2] * t[1], nv[2] * t[0] - nv[0] * t[2], nv[0] * t[1] - nv[1] * t[0]);
        t[3] = (nb * bb) < 0.0f ? -1.0f : 1.0f;
      }
      // Gram-Schmidt against the normal; a tangent lost in that (or none) falls back to +x or +y.
      float d = t[0] * nv[0] + t[1] * nv[1] + t[2] * nv[2];
      for (int a = 0; a < 3; ++a) t[a] -= d * nv[a];
      if (t[0] * t[0] + t[1] * t[1] + t[2] * t[2] < 1e-12f) {
        const float alt[3] = {std::fabs(nv[0]) < 0.9f ? 1.0f : 0.0f, std::fabs(nv[0]) < 0.9f ? 0.0f : 1.0f, 0.0f};
        d = alt[0] * nv[0] + alt[1] * nv[1];
        for (int a = 0; a < 3; ++a) t[a] = alt[a] - d * nv[a];
      }
      normalize(t);
      out.tangents.insert(out.tangents.end(), t, t + 4);
    }
    MeshPart part;
    part.node_name = n.mName.C_Str();
    part.mesh_name = m.mName.C_Str();
    part.material = static_cast<int>(m.mMaterialIndex);
    part.first_index = static_cast<uint32_t>(out.indices.size());
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const aiFace& face = m.mFaces[f];
      if (face.mNumIndices != 3) continue;
      // A mirroring node transform turns counter-clockwise into clockwise: swap to keep the front side.
      out.indices.insert(out.indices.end(), {base + face.mIndices[0], base + face.mIndices[mirrored ? 2 : 1],
                                             base + face.mIndices[mirrored ? 1 : 2]});
    }
    part.index_count = static_cast<uint32_t>(out.indices.size()) - part.first_index;
    if (part.index_count > 0) out.parts.push_back(std::move(part));
    if (!m.HasNormals()) out.had_normals = false;
    if (!m.HasTextureCoords(0)) out.had_uvs = false;
  }
};

}  // namespace

std::string conventional_up_axis(const std::string& path) {
  const std::string ext = lower(fs::path(path).extension().string());
  if (ext == ".3ds" || ext == ".blend" || ext == ".stl" || ext == ".ply" || ext == ".ase") return "z";
  return "y";
}

namespace {

// A .glb's header and chunk lengths against the file's size: assimp trusts them and allocates what they claim
// (a lying JSON length cost 2.1 GB and 22 s before its error).
void check_glb_header(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  unsigned char h[20] = {};
  f.read(reinterpret_cast<char*>(h), sizeof h);
  const auto u32 = [&](int at) {
    return uint32_t(h[at]) | uint32_t(h[at + 1]) << 8 | uint32_t(h[at + 2]) << 16 | uint32_t(h[at + 3]) << 24;
  };
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (f.gcount() < 20 || std::memcmp(h, "glTF", 4) != 0) return;  // not binary glTF after all: assimp decides
  const uint64_t total = u32(8), json = u32(12);
  if (total > size)
    throw InputError(Error{path, 0, "", "glb header says " + std::to_string(total) + " bytes, the file has " +
                                            std::to_string(size) + " (truncated or corrupt)"});
  if (json > total - 20)
    throw InputError(Error{path, 0, "", "glb JSON chunk says " + std::to_string(json) + " bytes, more than the " +
                                            std::to_string(total) + "-byte file holds (corrupt)"});
}

// The importers registered for the file's extension must recognise its content. Otherwise assimp falls back to
// asking every importer whether it can read the bytes, and hands garbage to parsers never meant for it (fuzzing
// found a heap overflow in one on a 28-byte ".glb" that was not one: tests/corpus/mesh/).
void check_format_matches_extension(Assimp::Importer& imp, const std::string& path) {
  std::string ext = lower(fs::path(path).extension().string());
  if (!ext.empty()) ext.erase(0, 1);
  bool known = false;
  for (size_t i = 0; i < imp.GetImporterCount(); ++i) {
    Assimp::BaseImporter* b = imp.GetImporter(i);
    std::set<std::string> exts;
    b->GetExtensionList(exts);
    if (exts.count(ext) == 0) continue;
    known = true;
    if (b->CanRead(path, imp.GetIOHandler(), false)) return;
  }
  throw InputError(Error{path, 0, "", known ? "cannot import mesh: the content is not what its extension (." + ext +
                                                  ") says: no importer of that format recognises it"
                                            : "cannot import mesh: no importer reads the extension \"." + ext + "\""});
}

bool is_ac3d(const std::string& path) {
  const std::string ext = lower(fs::path(path).extension().string());
  return ext == ".ac" || ext == ".acc" || ext == ".ac3d";
}

// AC3D as TORCS and Speed Dreams write it (.acc) gives an object several texture layers (`texture "a.rgb" base`,
// `texture "shadow2.rgb" tiled`, `texture empty_texture_no_mapping shad`), the name unquoted when it means none.
// assimp keeps the last line and reads an unquoted name as "ERROR", so a road would draw its shadow layer. Each
// object keeps its first layer, the base colour, and an unquoted name is quoted. (Each surface reference's extra
// uv pairs, one per layer, assimp already skips.)
std::string ac3d_first_layer(std::istream& in) {
  std::string out, line;
  bool have_texture = false;
  while (std::getline(in, line)) {
    size_t at = line.find_first_not_of(" \t");
    const std::string_view word = at == std::string::npos ? std::string_view() : std::string_view(line).substr(at);
    if (word.rfind("OBJECT", 0) == 0) have_texture = false;
    if (word.rfind("texture", 0) == 0 && (word.size() == 7 || word[7] == ' ' || word[7] == '\t')) {
      if (have_texture) continue;
      have_texture = true;
      const size_t name = line.find_first_not_of(" \t", at + 7);
      if (name != std::string::npos && line[name] != '"') {
        const size_t end = line.find_first_of(" \t\r", name);
        line = line.substr(0, name) + '"' + line.substr(name, end - name) + '"' +
               (end == std::string::npos ? "" : line.substr(end));
      }
    }
    out += line;
    out += '\n';
  }
  return out;
}

MeshData import_here(const std::string& path, const MeshImportOptions& options) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(Error{path, 0, "", cannot_open_message(path)});
  static const char* kAxes[] = {"x", "y", "z", "-x", "-y", "-z"};
  if (!options.up_axis.empty() && std::find(std::begin(kAxes), std::end(kAxes), options.up_axis) == std::end(kAxes)) {
    throw InputError(Error{path, 0, "up_axis", "must be one of x, y, z, -x, -y, -z (got \"" + options.up_axis + "\")"});
  }
  if (options.scale < 0.0 || !std::isfinite(options.scale)) {
    throw InputError(Error{path, 0, "scale", "must be > 0"});
  }
  if (lower(fs::path(path).extension().string()) == ".glb") check_glb_header(path);
  Assimp::Importer imp;
  check_format_matches_extension(imp, path);
  imp.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  imp.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, 60.0f);  // keep barrier edges and kerb steps sharp
  unsigned flags = aiProcess_Triangulate | aiProcess_SortByPType;
  if (options.render_data) {
    flags |= aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals | aiProcess_CalcTangentSpace;
  }
  const aiScene* scene = nullptr;
  try {
    if (is_ac3d(path)) {
      std::ifstream in(path, std::ios::binary);
      const std::string text = ac3d_first_layer(in);
      scene = imp.ReadFileFromMemory(text.data(), text.size(), flags, "ac");
    } else {
      scene = imp.ReadFile(path, flags);
    }
  } catch (const Assimp::AssertionFailed& e) {
    throw InputError(Error{path, 0, "", std::string("cannot import mesh: ") + e.what()});
  }
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    std::string why = imp.GetErrorString();
    if (why.empty()) why = "the file holds no complete scene";
    throw InputError(Error{path, 0, "", "cannot import mesh: " + why});
  }
  MeshData out;
  out.source = path;
  // Up axis and unit: the option, else what the file says (FBX), else the format's convention.
  out.up_axis = options.up_axis;
  double scale = options.scale;
  if (scene->mMetaData) {
    int32_t axis = 0, sign = 1;
    if (out.up_axis.empty() && scene->mMetaData->Get("UpAxis", axis)) {
      scene->mMetaData->Get("UpAxisSign", sign);
      out.up_axis = std::string(sign < 0 ? "-" : "") + "xyz"[std::clamp(axis, 0, 2)];
    }
    double unit = 0.0;
    float unit_f = 0.0f;
    if (scale == 0.0 && scene->mMetaData->Get("UnitScaleFactor", unit) && unit > 0.0) scale = unit / 100.0;
    else if (scale == 0.0 && scene->mMetaData->Get("UnitScaleFactor", unit_f) && unit_f > 0.0f) scale = unit_f / 100.0;
  }
  if (out.up_axis.empty()) out.up_axis = conventional_up_axis(path);
  if (scale == 0.0) scale = 1.0;
  out.scale = scale;
  for (unsigned i = 0; i < scene->mNumMaterials; ++i) out.materials.push_back(material(*scene->mMaterials[i]));
  if (out.materials.empty()) {
    MeshMaterial def;
    def.name = "default";
    out.materials.push_back(def);
  }
  Walker w{*scene, up_rotation(out.up_axis), static_cast<float>(scale), options.render_data, out};
  w.tree(*scene->mRootNode);
  if (out.indices.empty()) throw InputError(Error{path, 0, "", "the mesh has no triangles (nothing to drive on)"});
  if (options.render_data) {
    resolve_textures(out, options.texture_dirs);
  } else {
    for (MeshMaterial& m : out.materials) m.base_color_texture = m.normal_texture = m.roughness_texture = "";
  }
  return out;
}

}  // namespace

MeshData import_mesh(const std::string& path, const MeshImportOptions& options) {
  // assimp recurses over the node tree when it reads, post-processes and frees a scene; a file 20,000 levels deep
  // overflowed the main thread's 8 MB stack (10,000 passed). The import runs on a thread with a 1 GiB stack
  // (address space, committed only as used): over a million levels, a tree only a file of tens of megabytes of
  // nothing but nesting could hold.
  MeshData out;
  std::exception_ptr error;
  struct Job {
    const std::string& path;
    const MeshImportOptions& options;
    MeshData& out;
    std::exception_ptr& error;
  } job{path, options, out, error};
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, size_t{1} << 30);
  pthread_t thread;
  const auto body = [](void* p) -> void* {
    Job& j = *static_cast<Job*>(p);
    try {
      j.out = import_here(j.path, j.options);
    } catch (...) {
      j.error = std::current_exception();
    }
    return nullptr;
  };
  const int rc = pthread_create(&thread, &attr, body, &job);
  pthread_attr_destroy(&attr);
  if (rc != 0) return import_here(path, options);  // no thread to be had: import here
  pthread_join(thread, nullptr);
  if (error) std::rethrow_exception(error);
  return out;
}

}  // namespace apex
