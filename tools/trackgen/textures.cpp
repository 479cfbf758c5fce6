// Texture synthesis: periodic value noise and cellular noise on an integer hash; normal maps from height fields
// by central differences with wrap-around, so every image tiles.
#include "textures.h"

#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <stdexcept>

namespace trackgen {
namespace {

constexpr int kSize = 256;

std::uint32_t hash(std::uint32_t x, std::uint32_t y, std::uint32_t seed) {
  std::uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u ^ seed * 0xcb1ab31fu;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return h;
}
double rnd(int x, int y, std::uint32_t seed) {
  return hash(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y), seed) / 4294967296.0;
}
int wrapi(int v, int p) { return ((v % p) + p) % p; }

// Value noise with `cells` cells across the image, periodic over the image.
double vnoise(int px, int py, int cells, std::uint32_t seed) {
  const double x = static_cast<double>(px) * cells / kSize, y = static_cast<double>(py) * cells / kSize;
  const int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y));
  auto fade = [](double t) { return t * t * t * (t * (t * 6 - 15) + 10); };
  const double fx = fade(x - ix), fy = fade(y - iy);
  auto v = [&](int i, int j) { return rnd(wrapi(i, cells), wrapi(j, cells), seed); };
  const double a = v(ix, iy) + fx * (v(ix + 1, iy) - v(ix, iy));
  const double b = v(ix, iy + 1) + fx * (v(ix + 1, iy + 1) - v(ix, iy + 1));
  return a + fy * (b - a);
}

double fbm(int px, int py, int cells, int octaves, std::uint32_t seed) {
  double sum = 0, amp = 0.5, norm = 0;
  for (int o = 0; o < octaves; ++o, cells *= 2, amp *= 0.5) {
    sum += amp * vnoise(px, py, cells, seed + static_cast<std::uint32_t>(o));
    norm += amp;
  }
  return sum / norm;
}

// Cellular noise, periodic: distance to the nearest and second-nearest feature point (in cells), and the id of
// the nearest cell.
struct Cell {
  double f1, f2;
  std::uint32_t id;
};
Cell worley(int px, int py, int cells, std::uint32_t seed) {
  const double x = static_cast<double>(px) * cells / kSize, y = static_cast<double>(py) * cells / kSize;
  const int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y));
  Cell c{1e9, 1e9, 0};
  for (int j = -1; j <= 1; ++j)
    for (int i = -1; i <= 1; ++i) {
      const int cx = wrapi(ix + i, cells), cy = wrapi(iy + j, cells);
      const double fx = ix + i + rnd(cx, cy, seed), fy = iy + j + rnd(cx, cy, seed + 7);
      const double d = std::hypot(fx - x, fy - y);
      if (d < c.f1) {
        c.f2 = c.f1;
        c.f1 = d;
        c.id = hash(static_cast<std::uint32_t>(cx), static_cast<std::uint32_t>(cy), seed + 13);
      } else if (d < c.f2) {
        c.f2 = d;
      }
    }
  return c;
}

using Rgb = std::function<void(int x, int y, double out[3])>;

std::uint8_t byte(double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

void write(const std::string& path, const Rgb& f) {
  std::vector<std::uint8_t> img(static_cast<std::size_t>(kSize * kSize * 3));
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      double c[3];
      f(x, y, c);
      for (int k = 0; k < 3; ++k) img[static_cast<std::size_t>((y * kSize + x) * 3 + k)] = byte(c[k]);
    }
  if (!stbi_write_png(path.c_str(), kSize, kSize, 3, img.data(), kSize * 3))
    throw std::runtime_error("textures: cannot write " + path);
}

// Tangent-space normal map (glTF: +X along u, +Y green, +Z out of the surface) from a periodic height field.
void write_normal(const std::string& path, const std::function<double(int, int)>& height, double strength) {
  std::vector<double> h(static_cast<std::size_t>(kSize * kSize));
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) h[static_cast<std::size_t>(y * kSize + x)] = height(x, y);
  auto H = [&](int x, int y) { return h[static_cast<std::size_t>(wrapi(y, kSize) * kSize + wrapi(x, kSize))]; };
  write(path, [&](int x, int y, double c[3]) {
    const double dx = (H(x + 1, y) - H(x - 1, y)) * 0.5 * strength;
    const double dy = (H(x, y + 1) - H(x, y - 1)) * 0.5 * strength;
    const double l = std::sqrt(dx * dx + dy * dy + 1.0);
    c[0] = 0.5 - 0.5 * dx / l;
    c[1] = 0.5 + 0.5 * dy / l;  // image y runs down, texture-space +Y up
    c[2] = 0.5 + 0.5 / l;
  });
}

// Curb stripes along v: 0 = red, 1 = white, half the tile each, with 2-pixel soft edges that also wrap.
double smooth_edge(int y) {
  return std::clamp(0.5 - 20.0 * std::cos(2.0 * 3.14159265358979323846 * (y + 0.5) / kSize), 0.0, 1.0);
}

double asphalt_height(int x, int y) {
  return 0.6 * rnd(x, y, 101) + 0.4 * fbm(x, y, 16, 3, 102) - 0.5 * (worley(x, y, 48, 103).f1 < 0.18);
}

}  // namespace

std::vector<std::string> write_textures(const std::string& dir) {
  std::vector<std::string> files;
  auto out = [&](const std::string& f) {
    files.push_back(f);
    return dir + "/" + f;
  };

  write(out("asphalt.png"), [](int x, int y, double c[3]) {
    double g = 0.19 + 0.07 * (fbm(x, y, 4, 4, 1) - 0.5) + 0.03 * (rnd(x, y, 2) - 0.5);
    const double r = rnd(x, y, 3);
    if (r < 0.05) g += 0.10 * rnd(x, y, 4);         // light aggregate
    else if (r > 0.97) g -= 0.05;                    // voids
    if (worley(x, y, 48, 103).f1 < 0.18) g += 0.06;  // exposed stones (also raised in the normal map)
    c[0] = g * 0.98, c[1] = g, c[2] = g * 1.04;
  });
  write_normal(out("asphalt_normal.png"), asphalt_height, 1.5);

  write(out("curb.png"), [](int x, int y, double c[3]) {
    // v runs along the track: red for the first half of the tile, white for the second (1 m each at v = s / 2).
    const double t = smooth_edge(y);
    const double n = 0.05 * (fbm(x, y, 8, 3, 11) - 0.5) + 0.02 * (rnd(x, y, 12) - 0.5);
    const double dirt = 0.08 * std::max(0.0, 1.0 - x / 20.0) + 0.05 * std::max(0.0, (x - 236) / 20.0);
    const double red[3] = {0.72, 0.09, 0.07}, white[3] = {0.90, 0.90, 0.87};
    for (int k = 0; k < 3; ++k) c[k] = red[k] + t * (white[k] - red[k]) + n - dirt;
  });

  write(out("grass.png"), [](int x, int y, double c[3]) {
    const double m = fbm(x, y, 4, 4, 21), b = rnd(x, y, 22), d = fbm(x, y, 32, 2, 23);
    const double g = 0.85 + 0.3 * (m - 0.5) + 0.15 * (b - 0.5) + 0.1 * (d - 0.5);
    c[0] = 0.20 * g + 0.05 * (m - 0.5), c[1] = 0.40 * g, c[2] = 0.11 * g;
  });

  write(out("gravel.png"), [](int x, int y, double c[3]) {
    const Cell w = worley(x, y, 32, 31);
    const double tone = (w.id & 0xffff) / 65535.0;
    const double edge = std::clamp((w.f2 - w.f1) * 6.0, 0.0, 1.0);  // dark gaps between stones
    const double shade = (0.55 + 0.45 * edge) * (0.92 + 0.16 * (rnd(x, y, 32) - 0.5)) * (1.05 - 0.25 * w.f1);
    const double beige[3] = {0.66, 0.60, 0.49}, grey[3] = {0.55, 0.54, 0.52};
    for (int k = 0; k < 3; ++k) c[k] = (beige[k] + tone * (grey[k] - beige[k])) * shade;
  });

  write(out("concrete.png"), [](int x, int y, double c[3]) {
    double g = 0.62 + 0.08 * (fbm(x, y, 4, 4, 41) - 0.5) + 0.03 * (rnd(x, y, 42) - 0.5);
    if (rnd(x, y, 43) < 0.01) g -= 0.15;  // pores
    c[0] = g, c[1] = g * 0.99, c[2] = g * 0.97;
  });
  write_normal(
      out("concrete_normal.png"),
      [](int x, int y) { return 0.5 * fbm(x, y, 32, 3, 44) + 0.2 * rnd(x, y, 45) - 1.0 * (rnd(x, y, 43) < 0.01); },
      1.0);

  write(out("start_line.png"), [](int x, int y, double c[3]) {
    // 2 x 2 chequer: at 1 m per tile the squares are 0.5 m.
    const bool white = ((x / (kSize / 2)) + (y / (kSize / 2))) % 2 == 0;
    const double g = (white ? 0.90 : 0.06) + 0.03 * (rnd(x, y, 51) - 0.5);
    c[0] = c[1] = c[2] = g;
  });
  return files;
}

}  // namespace trackgen
