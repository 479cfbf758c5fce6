#include "ac3d_track_fixture.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace apex::test {
namespace {

using T = Ac3dTrack;
constexpr double kPi = 3.14159265358979323846;

// An 8-bit image written with OpenImageIO in the format its extension names (.rgb: SGI, .png: PNG).
void write_image(const std::string& path, int w, int h, int channels,
                 const std::function<void(int, int, unsigned char*)>& texel) {
  std::vector<unsigned char> px(static_cast<size_t>(w) * h * channels);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) texel(x, y, &px[(static_cast<size_t>(y) * w + x) * channels]);
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw std::runtime_error("cannot create " + path + ": " + OIIO::geterror());
  const OIIO::ImageSpec spec(w, h, channels, OIIO::TypeDesc::UINT8);
  if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::UINT8, px.data()) || !out->close())
    throw std::runtime_error("cannot write " + path + ": " + out->geterror());
}

// A deterministic hash noise in [-1, 1] for texture grain.
double noise(int x, int y) {
  unsigned h = static_cast<unsigned>(x) * 374761393u + static_cast<unsigned>(y) * 668265263u;
  h = (h ^ (h >> 13)) * 1274126177u;
  return ((h ^ (h >> 16)) & 0xffff) / 32767.5 - 1.0;
}

struct Corner {
  int vertex;
  double u, v;
};

struct Object {
  std::string name;
  std::vector<std::string> textures;  // the first is the base layer
  std::vector<Vec3> vertices;         // world frame
  std::vector<std::array<Corner, 3>> triangles;

  int add(const Vec3& p) {
    vertices.push_back(p);
    return static_cast<int>(vertices.size()) - 1;
  }
  // A quad a-b-c-d counter-clockwise seen from its front, u along a->b, v along b->c.
  void quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, double u0, double u1, double v0, double v1) {
    const int ia = add(a), ib = add(b), ic = add(c), id = add(d);
    triangles.push_back({Corner{ia, u0, v0}, Corner{ib, u1, v0}, Corner{ic, u1, v1}});
    triangles.push_back({Corner{ia, u0, v0}, Corner{ic, u1, v1}, Corner{id, u0, v1}});
  }
};

// AC3D text: y up in the file, so world (x, y, z) is written (x, z, -y).
void write_object(std::ostream& o, const Object& ob) {
  o << "OBJECT poly\nname \"" << ob.name << "\"\n";
  for (size_t k = 0; k < ob.textures.size(); ++k)
    o << "texture \"" << ob.textures[k] << "\" " << (k == 0 ? "base" : "tiled") << "\n";
  if (ob.textures.size() == 1) o << "texture empty_texture_no_mapping tiled\n";
  o << "numvert " << ob.vertices.size() << "\n";
  for (const Vec3& p : ob.vertices) o << p.x() << " " << p.z() << " " << -p.y() << "\n";
  o << "numsurf " << ob.triangles.size() << "\n";
  for (const auto& t : ob.triangles) {
    o << "SURF 0x10\nmat 0\nrefs 3\n";
    // .acc: one uv pair per texture layer on every reference (the second layer's uvs are scaled).
    for (const Corner& c : t) o << c.vertex << " " << c.u << " " << c.v << " " << 0.1 * c.u << " " << 0.1 * c.v << "\n";
  }
  o << "kids 0\n";
}

Vec3 left_normal(double s) {
  const Vec2 d = T::direction_at(s);
  return {-d.y(), d.x(), 0.0};
}

bool in_turn(double s) {
  const double a = T::kStraight / 2, b = a + kPi * T::kRadius, c = b + T::kStraight, e = c + kPi * T::kRadius;
  return (s >= a && s < b) || (s >= c && s < e);
}

// Distance [m] of a point from the centreline (exact: the stadium is a capsule around the segment y = 0).
double distance_from_centerline(double x, double y) {
  const double cx = std::clamp(x, -T::kStraight / 2, T::kStraight / 2);
  return std::abs(std::hypot(x - cx, y) - T::kRadius);
}

}  // namespace

Vec3 Ac3dTrack::point_at(double s) {
  s = std::fmod(std::fmod(s, kLength) + kLength, kLength);
  const double a = kStraight / 2, b = a + kPi * kRadius, c = b + kStraight, e = c + kPi * kRadius;
  if (s < a) return {s, -kRadius, 0};
  if (s < b) {
    const double th = (s - a) / kRadius;
    return {a + kRadius * std::sin(th), -kRadius * std::cos(th), 0};
  }
  if (s < c) return {a - (s - b), kRadius, 0};
  if (s < e) {
    const double th = (s - c) / kRadius;
    return {-a - kRadius * std::sin(th), kRadius * std::cos(th), 0};
  }
  return {-a + (s - e), -kRadius, 0};
}

Vec2 Ac3dTrack::direction_at(double s) {
  const Vec3 d = point_at(s + 0.01) - point_at(s - 0.01);
  return d.head<2>().normalized();
}

Ac3dTrack write_ac3d_track(const std::string& dir) {
  namespace fs = std::filesystem;
  fs::create_directories(dir + "/textures");
  Ac3dTrack t;
  t.dir = dir;
  t.mesh = dir + "/track.acc";

  // Textures. Asphalt: a warm grey with grain, its mean kept for the render test.
  Vec3 sum{0, 0, 0};
  write_image(dir + "/tr-asphalt-bw3_n.rgb", 32, 32, 3, [&](int x, int y, unsigned char* p) {
    const double n = 18.0 * noise(x, y);
    p[0] = static_cast<unsigned char>(120 + n), p[1] = static_cast<unsigned char>(92 + n),
    p[2] = static_cast<unsigned char>(72 + n);
    sum += Vec3(p[0], p[1], p[2]);
  });
  t.asphalt_mean = sum / (32.0 * 32.0);
  // Named "TR-Curb-L.rgb" in the mesh: found ignoring case.
  write_image(dir + "/tr-curb-l.rgb", 32, 32, 3, [](int x, int, unsigned char* p) {
    const bool red = (x / 8) % 2 == 0;
    p[0] = 220, p[1] = red ? 40 : 220, p[2] = red ? 30 : 220;
  });
  // Named "tr-grass-bw2.rgb": shipped converted to PNG (as Speed Dreams did), found by its stem.
  write_image(dir + "/tr-grass-bw2.png", 32, 32, 3, [](int x, int y, unsigned char* p) {
    const double n = 15.0 * noise(x, y);
    p[0] = static_cast<unsigned char>(60 + n), p[1] = static_cast<unsigned char>(110 + n), p[2] = 40;
  });
  write_image(dir + "/concrete-bridge.rgb", 16, 16, 1, [](int x, int y, unsigned char* p) {  // one channel (.bw-like)
    p[0] = static_cast<unsigned char>(160 + 10 * noise(x, y));
  });
  // In textures/, which the sidecar lists.
  write_image(dir + "/textures/tr-barrier-bw.rgb", 16, 16, 3, [](int, int y, unsigned char* p) {
    p[0] = p[1] = p[2] = static_cast<unsigned char>(y < 8 ? 200 : 150);
  });
  write_image(dir + "/textures/tree-2.rgb", 32, 32, 4, [](int x, int y, unsigned char* p) {  // cut out: a cone
    p[0] = 30, p[1] = 90, p[2] = 30;
    p[3] = std::abs(x - 16) < (32 - y) / 2 ? 255 : 0;
  });
  // "sponsor-board.rgb" is named by the mesh and shipped nowhere: listed missing, drawn in its stand-in colour.

  std::vector<Object> objects;
  // Road and curbs, one object per 100 m of lap as a generator does (TKMN0, TKMN1, ...), stations every 2 m.
  const int stations = static_cast<int>(std::round(T::kLength / 2.0));
  const double ds = T::kLength / stations;
  Object curbs{"TKRS0", {"TR-Curb-L.rgb"}, {}, {}};
  for (int k = 0; k < stations; ++k) {
    const double s0 = k * ds, s1 = (k + 1) * ds;
    const int part = static_cast<int>(s0 / 100.0);
    if (objects.size() <= static_cast<size_t>(part))
      objects.push_back(Object{"TKMN" + std::to_string(part), {"tr-asphalt-bw3_n.rgb", "shadow2.rgb"}, {}, {}});
    const Vec3 p0 = T::point_at(s0), p1 = T::point_at(s1), n0 = left_normal(s0), n1 = left_normal(s1);
    const double h = T::kWidth / 2;
    objects[part].quad(p0 - h * n0, p1 - h * n1, p1 + h * n1, p0 + h * n0, s0 / 12.0, s1 / 12.0, 0.0, 1.0);
    if (in_turn(s0)) {
      const double c = h + T::kCurb;
      curbs.quad(p0 + h * n0, p1 + h * n1, p1 + c * n1, p0 + c * n0, s0 / 4, s1 / 4, 0, 1);  // inside
      curbs.quad(p0 - c * n0, p1 - c * n1, p1 - h * n1, p0 - h * n0, s0 / 4, s1 / 4, 0, 1);  // outside
    }
  }
  objects.push_back(curbs);
  // Terrain: a 10 m grid 5 cm below the road, flat within 40 m of the centreline and rising 8 % beyond.
  Object terrain{"TERR0", {"tr-grass-bw2.rgb"}, {}, {}};
  const double x0 = -T::kStraight / 2 - T::kRadius - 120, x1 = -x0, y0 = -T::kRadius - 120, y1 = -y0;
  const auto terrain_z = [](double x, double y) { return -0.05 + 0.08 * std::max(0.0, distance_from_centerline(x, y) - 40.0); };
  for (double x = x0; x < x1 - 1e-9; x += 10.0)
    for (double y = y0; y < y1 - 1e-9; y += 10.0) {
      const Vec3 a(x, y, terrain_z(x, y)), b(x + 10, y, terrain_z(x + 10, y)), c(x + 10, y + 10, terrain_z(x + 10, y + 10)),
          d(x, y + 10, terrain_z(x, y + 10));
      terrain.quad(a, b, c, d, x / 10, x / 10 + 1, y / 10, y / 10 + 1);
    }
  objects.push_back(terrain);
  // Walls 30 m outside the centreline, 1.2 m high.
  Object walls{"B0RT0", {"tr-barrier-bw.rgb"}, {}, {}};
  for (int k = 0; k < stations; ++k) {
    const double s0 = k * ds, s1 = (k + 1) * ds;
    const Vec3 a = T::point_at(s0) - 30.0 * left_normal(s0), b = T::point_at(s1) - 30.0 * left_normal(s1);
    walls.quad(a, b, b + Vec3(0, 0, 1.2), a + Vec3(0, 0, 1.2), 0, 1, 0, 1);
  }
  objects.push_back(walls);
  // The bridge over the back straight at x = 0: a 10 m x 50 m deck at kBridgeZ and two piers beside the road.
  Object bridge{"bridge", {"concrete-bridge.rgb"}, {}, {}};
  const double z = T::kBridgeZ, r = T::kRadius;
  bridge.quad({-5, r - 25, z}, {5, r - 25, z}, {5, r + 25, z}, {-5, r + 25, z}, 0, 1, 0, 5);
  for (const double py : {r - 12.0, r + 12.0})
    bridge.quad({-5, py, -0.05}, {5, py, -0.05}, {5, py, z}, {-5, py, z}, 0, 1, 0, 1);
  objects.push_back(bridge);
  // Trees (cut-out cards) and a board whose texture is missing, 45 m outside the far turn.
  Object trees{"trees", {"tree-2.rgb"}, {}, {}};
  for (int k = 0; k < 8; ++k) {
    const double a = kPi * (k + 0.5) / 8 - kPi / 2;
    const Vec3 c(T::kStraight / 2 + 105 * std::cos(a), 105 * std::sin(a), terrain_z(T::kStraight / 2 + 105 * std::cos(a), 105 * std::sin(a)));
    trees.quad(c + Vec3(-3, 0, 0), c + Vec3(3, 0, 0), c + Vec3(3, 0, 8), c + Vec3(-3, 0, 8), 0, 1, 0, 1);
  }
  objects.push_back(trees);
  Object board{"hoarding", {"sponsor-board.rgb"}, {}, {}};  // no pattern matches any of its names
  board.quad({-20, -r - 40, 0}, {0, -r - 40, 0}, {0, -r - 40, 3}, {-20, -r - 40, 3}, 0, 1, 0, 1);
  objects.push_back(board);

  std::ofstream o(t.mesh);
  o << "AC3Db\nMATERIAL \"ac3dmat1\" rgb 1 1 1  amb 0.2 0.2 0.2  emis 0 0 0  spec 0.5 0.5 0.5  shi 10  trans 0\n";
  o << "OBJECT world\nkids 2\nOBJECT group\nname \"track\"\nkids " << objects.size() - 2 << "\n";
  for (size_t k = 0; k + 2 < objects.size(); ++k) write_object(o, objects[k]);
  o << "OBJECT group\nname \"scenery\"\nkids 2\n";
  write_object(o, objects[objects.size() - 2]);
  write_object(o, objects.back());
  o.close();
  std::ofstream(dir + "/track.toml") << "[track]\nname = \"AC3D fixture\"\ntexture_paths = [\"textures\"]\n";

  for (int k = 0; k < stations; ++k) t.centerline.push_back(T::point_at(k * ds));
  return t;
}

}  // namespace apex::test
