// Mesh building, the facing check, normals and tangents.
#include "mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace trackgen {

std::uint32_t Mesh::vertex(V3 p, V2 t) {
  pos.push_back(p);
  uv.push_back(t);
  return static_cast<std::uint32_t>(pos.size() - 1);
}

void Mesh::tri(std::uint32_t a, std::uint32_t b, std::uint32_t c, V3 facing, const char* what) {
  const V3 n = cross(pos[b] - pos[a], pos[c] - pos[a]);
  const double area2 = length(n);
  if (!std::isfinite(area2)) throw std::runtime_error(material + " (" + what + "): non-finite vertex");
  // Degenerate: a band that has tapered to nothing. Slivers thinner than 1 mm are dropped too: after the
  // float32 conversion their normals would be noise (the gap left is under a millimetre).
  const double longest = std::max({length(pos[b] - pos[a]), length(pos[c] - pos[b]), length(pos[a] - pos[c])});
  if (area2 < 1e-3 * longest) return;
  if (dot(n, normalized(facing)) < 0.5 * area2) {
    char msg[256];
    std::snprintf(msg, sizeof msg, "%s (%s): triangle at (%.2f, %.2f, %.2f) faces (%.2f, %.2f, %.2f)",
                  material.c_str(), what, pos[a].x, pos[a].y, pos[a].z, n.x / area2, n.y / area2, n.z / area2);
    throw std::runtime_error(msg);
  }
  idx.insert(idx.end(), {a, b, c});
  tri_tag.push_back(tag);
}

void Mesh::quad_toward(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d, V3 facing,
                       const char* what) {
  if (dot(cross(pos[b] - pos[a], pos[c] - pos[a]), facing) >= 0)
    quad(a, b, c, d, facing, what);
  else
    quad(a, d, c, b, facing, what);
}

Mesh& Scene::operator[](const std::string& material) {
  for (Mesh& m : meshes)
    if (m.material == material) return m;
  throw std::runtime_error("no material " + material);
}

void Mesh::finalize() {
  // Compact: keep referenced vertices in first-use order.
  std::vector<std::int64_t> remap(pos.size(), -1);
  std::vector<V3> p2;
  std::vector<V2> t2;
  for (std::uint32_t& i : idx) {
    if (remap[i] < 0) {
      remap[i] = static_cast<std::int64_t>(p2.size());
      p2.push_back(pos[i]);
      t2.push_back(uv[i]);
    }
    i = static_cast<std::uint32_t>(remap[i]);
  }
  pos = std::move(p2);
  uv = std::move(t2);

  const std::size_t n = pos.size();
  normal.assign(n, V3{});
  std::vector<V3> tu(n, V3{}), tv(n, V3{});
  for (std::size_t k = 0; k < idx.size(); k += 3) {
    const std::uint32_t a = idx[k], b = idx[k + 1], c = idx[k + 2];
    const V3 e1 = pos[b] - pos[a], e2 = pos[c] - pos[a];
    const V3 fn = cross(e1, e2);  // length = 2 * area: area weighting for free
    const double du1 = uv[b].x - uv[a].x, dv1 = uv[b].y - uv[a].y;
    const double du2 = uv[c].x - uv[a].x, dv2 = uv[c].y - uv[a].y;
    const double det = du1 * dv2 - du2 * dv1;
    V3 t{}, bt{};
    if (std::abs(det) > 1e-12) {
      // dP/du and dP/dv (Lengyel), weighted by area like the normal.
      const double r = length(fn) / det;
      t = r * (dv2 * e1 - dv1 * e2);
      bt = r * (du1 * e2 - du2 * e1);
    }
    for (std::uint32_t v : {a, b, c}) {
      normal[v] = normal[v] + fn;
      tu[v] = tu[v] + t;
      tv[v] = tv[v] + bt;
    }
  }
  tangent.assign(n, V3{});
  tangent_w.assign(n, 1.0);
  for (std::size_t v = 0; v < n; ++v) {
    normal[v] = normalized(normal[v]);
    const V3 nv = normal[v];
    V3 t = tu[v] - dot(nv, tu[v]) * nv;  // Gram-Schmidt
    if (length(t) < 1e-9) {
      // No usable u direction: any unit vector perpendicular to the normal.
      const V3 ref = std::abs(nv.x) < 0.9 ? V3{1, 0, 0} : V3{0, 1, 0};
      t = ref - dot(nv, ref) * nv;
    }
    tangent[v] = normalized(t);
    tangent_w[v] = dot(cross(nv, tangent[v]), tv[v]) < 0 ? -1.0 : 1.0;
    if (!(std::abs(length(normal[v]) - 1) < 1e-9)) throw std::runtime_error(material + ": zero normal");
  }
}

}  // namespace trackgen
