#include "track/track_build.h"

#include <array>
#include <cmath>

#include "core/error.h"
#include "core/math.h"

namespace apex {
namespace {

struct KeyHash {
  size_t operator()(const std::array<int64_t, 3>& k) const {
    uint64_t h = 1469598103934665603ull;
    for (int64_t v : k) h = (h ^ static_cast<uint64_t>(v)) * 1099511628211ull;
    return static_cast<size_t>(h ^ (h >> 29));
  }
};

}  // namespace

GroundMesh build_ground(RawTriangles raw, const std::string& what, GroundCleanReport* report) {
  GroundCleanReport r;
  const size_t nt = raw.indices.size() / 3, nv = raw.positions.size() / 3;
  r.input_triangles = nt;
  r.input_vertices = nv;
  if (raw.surfaces.empty()) raw.surfaces.push_back(Surface{"asphalt"});
  if (raw.triangle_surface.size() != nt) raw.triangle_surface.assign(nt, 0);

  // Weld: one new index per distinct rounded position (non-finite vertices get none). Open addressing over a
  // power-of-two table of new indices; keys are compared against the kept vertices' keys.
  constexpr uint32_t kNone = 0xffffffffu;
  std::vector<uint32_t> remap(nv, kNone);
  size_t cap = 16;
  while (cap < 2 * nv) cap <<= 1;
  std::vector<uint32_t> table(cap, kNone);
  std::vector<std::array<int64_t, 3>> keys;
  keys.reserve(nv);
  GroundMesh g;
  g.vertices.reserve(raw.positions.size());
  size_t finite_inputs = 0;
  for (size_t i = 0; i < nv; ++i) {
    const double* p = &raw.positions[3 * i];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) continue;
    ++finite_inputs;
    const std::array<int64_t, 3> key{std::llround(p[0] / kWeldTolerance), std::llround(p[1] / kWeldTolerance),
                                     std::llround(p[2] / kWeldTolerance)};
    size_t slot = KeyHash{}(key) & (cap - 1);
    while (table[slot] != kNone && keys[table[slot]] != key) slot = (slot + 1) & (cap - 1);
    if (table[slot] == kNone) {
      table[slot] = static_cast<uint32_t>(keys.size());
      keys.push_back(key);
      g.vertices.insert(g.vertices.end(), {p[0], p[1], p[2]});
    }
    remap[i] = table[slot];
  }
  const size_t finite_vertices = g.vertices.size() / 3;
  const auto pos = [&](uint32_t i) { return Vec3(g.vertices[3 * i], g.vertices[3 * i + 1], g.vertices[3 * i + 2]); };

  g.indices.reserve(raw.indices.size());
  g.triangle_surface.reserve(nt);
  std::vector<uint32_t> walls;  // output triangles to duplicate reversed
  for (size_t t = 0; t < nt; ++t) {
    uint32_t v[3];
    bool bad = false;
    for (int k = 0; k < 3; ++k) {
      const uint32_t src = raw.indices[3 * t + k];
      v[k] = src < nv ? remap[src] : kNone;
      bad = bad || v[k] == kNone;
    }
    if (bad) {
      ++r.non_finite_triangles;
      continue;
    }
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
      ++r.degenerate_triangles;
      continue;
    }
    const Vec3 n = (pos(v[1]) - pos(v[0])).cross(pos(v[2]) - pos(v[0]));
    const double twice_area = n.norm();
    if (!(twice_area > 2e-10)) {
      ++r.degenerate_triangles;
      continue;
    }
    const double nz = n.z() / twice_area;
    if (nz < -0.3) {
      std::swap(v[1], v[2]);
      ++r.flipped_triangles;
    } else if (nz <= 0.3) {
      walls.push_back(static_cast<uint32_t>(g.indices.size() / 3));
    }
    g.indices.insert(g.indices.end(), {v[0], v[1], v[2]});
    g.triangle_surface.push_back(raw.triangle_surface[t]);
  }
  for (uint32_t t : walls) {
    g.indices.insert(g.indices.end(), {g.indices[3 * t], g.indices[3 * t + 2], g.indices[3 * t + 1]});
    g.triangle_surface.push_back(g.triangle_surface[t]);
  }
  r.two_sided_triangles = walls.size();

  // Drop vertices no triangle uses (those of removed triangles), keeping the order.
  std::vector<uint32_t> used(finite_vertices, kNone);
  std::vector<double> compact;
  compact.reserve(g.vertices.size());
  for (uint32_t& i : g.indices) {
    if (used[i] == kNone) {
      used[i] = static_cast<uint32_t>(compact.size() / 3);
      compact.insert(compact.end(), {g.vertices[3 * i], g.vertices[3 * i + 1], g.vertices[3 * i + 2]});
    }
    i = used[i];
  }
  r.welded_vertices = finite_inputs - finite_vertices;
  g.vertices = std::move(compact);
  g.surfaces = std::move(raw.surfaces);
  r.output_triangles = g.triangle_count();
  r.output_vertices = g.vertices.size() / 3;
  tile_ground(g);
  if (report) *report = r;
  if (g.indices.empty()) {
    std::string why = "no usable triangles";
    if (nt == 0) why = "the mesh has no triangles";
    else if (r.non_finite_triangles == nt) why = "every triangle has a NaN or infinite vertex";
    throw InputError(Error{what, 0, "", why + " (nothing to drive on)"});
  }
  return g;
}

}  // namespace apex
