// Triangle meshes in the apex world frame (metres, z up), one per material. Triangles are counter-clockwise seen
// from the side they face; every triangle is checked against the direction it is meant to face when it is added.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "geom.h"

namespace trackgen {

struct Mesh {
  std::string material;
  std::vector<V3> pos;
  std::vector<V2> uv;
  std::vector<std::uint32_t> idx;
  // Filled by finalize():
  std::vector<V3> normal;
  std::vector<V3> tangent;
  std::vector<double> tangent_w;  // glTF handedness: bitangent = cross(normal, tangent) * w
  // Owner of each triangle for the overlap check: the circuit's arc length s [m], or a negative id for a test
  // area piece. Set `tag` before adding triangles.
  double tag = 0;
  std::vector<double> tri_tag;

  explicit Mesh(std::string m) : material(std::move(m)) {}

  std::uint32_t vertex(V3 p, V2 t);
  // Adds triangle a b c (counter-clockwise seen from `facing`'s side). Zero-area triangles (a band of zero width)
  // are dropped. Throws if the triangle's normal is not within 60 degrees of `facing` (a fold or a winding bug).
  void tri(std::uint32_t a, std::uint32_t b, std::uint32_t c, V3 facing, const char* what);
  void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d, V3 facing, const char* what) {
    tri(a, b, c, facing, what);
    tri(a, c, d, facing, what);
  }
  // Like quad(), but picks the winding that faces `facing` (end caps, where the corner order is incidental).
  void quad_toward(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d, V3 facing, const char* what);
  std::size_t triangles() const { return idx.size() / 3; }

  // Drops unreferenced vertices, then computes area-weighted vertex normals and per-vertex tangents along +u.
  void finalize();
};

constexpr V3 kUp{0, 0, 1};

// Material names: the loader maps surfaces from these by substring, so they are a contract.
struct Scene {
  std::vector<Mesh> meshes{Mesh("asphalt"),          Mesh("pit_asphalt"), Mesh("start_line"),
                           Mesh("curb"),             Mesh("grass"),       Mesh("gravel"),
                           Mesh("concrete_barrier"), Mesh("terrain_grass")};
  Mesh& operator[](const std::string& material);
};

}  // namespace trackgen
