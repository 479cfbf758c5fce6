// HUD: a frame rendered by apex drive (offscreen) shows the speedometer and tachometer in the lower right corner:
// with the HUD that corner holds the gauges' bright dial marks and the orange needles, without it only the road.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <cstdlib>
#include <string>

#include "track_fixtures.h"

namespace apex {
namespace {

struct Counts {
  int bright = 0, orange = 0;
};

// Pixels in the lower-right corner where the gauges sit (right 40 %, bottom 40 %; the car is centred, left of it): near-white (dial ticks, labels) and needle orange (255, 120, 20).
Counts corner(const std::string& png) {
  int w = 0, h = 0, n = 0;
  unsigned char* px = stbi_load(png.c_str(), &w, &h, &n, 3);
  EXPECT_NE(px, nullptr) << png;
  Counts c;
  if (!px) return c;
  for (int y = h * 6 / 10; y < h; ++y)
    for (int x = w * 6 / 10; x < w; ++x) {
      const unsigned char* p = px + 3 * (y * w + x);
      if (p[0] > 225 && p[1] > 225 && p[2] > 225) ++c.bright;
      if (p[0] > 220 && p[1] > 80 && p[1] < 160 && p[2] < 70) ++c.orange;
    }
  stbi_image_free(px);
  return c;
}

std::string render(const std::string& dir, const std::string& extra) {
  const std::string cmd = std::string("SDL_VIDEODRIVER=offscreen ") + APEX_BINARY +
                          " drive --offscreen --frames 6 --slow --width 480 --height 270 --throttle 0.5 --screenshot " +
                          dir + " " + extra + " > " + dir + "/log.txt 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return dir + "/frame_5.png";
}

TEST(Hud, GaugesShowInTheRenderedFrame) {
  const Counts with = corner(render(test::temp_dir("hud_on"), ""));
  const Counts without = corner(render(test::temp_dir("hud_off"), "--no-hud"));
  EXPECT_GT(with.bright, without.bright + 200);  // dial rings, ticks and numbers
  EXPECT_GT(with.orange, 50);                    // the two needles
  EXPECT_LT(without.orange, 10);
}

}  // namespace
}  // namespace apex
