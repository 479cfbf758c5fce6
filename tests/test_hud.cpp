// HUD: a frame rendered by apex drive (offscreen) shows the speedometer and tachometer in the lower right corner:
// with the HUD that corner holds the gauges' bright dial marks and the orange needles, without it only the road.
// The rear-view mirror sits at the top centre in its dark frame; without it that place shows the sky. The lap panel
// drawn from a given HudInfo shows the delta and the sector splits in their colours.
#include <gtest/gtest.h>
#include <imgui.h>
#include <stb_image.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <functional>
#include <string>
#include <vector>

#include "platform/window.h"
#include "track_fixtures.h"
#include "ui/hud.h"
#include "ui/imgui_layer.h"
#include "ui/race_screens.h"
#include "ui/replay_bar.h"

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

struct Rgb {
  int w = 0, h = 0;
  std::vector<unsigned char> px;
  const unsigned char* at(int x, int y) const { return &px[3 * (static_cast<size_t>(y) * w + x)]; }
};

Rgb load(const std::string& png) {
  Rgb img;
  int n = 0;
  unsigned char* px = stbi_load(png.c_str(), &img.w, &img.h, &n, 3);
  EXPECT_NE(px, nullptr) << png;
  if (px) img.px.assign(px, px + 3 * img.w * img.h), stbi_image_free(px);
  return img;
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

TEST(Hud, RearViewMirrorShowsAtTheTopCentre) {
  const Rgb with = load(render(test::temp_dir("mirror_on"), ""));
  const Rgb without = load(render(test::temp_dir("mirror_off"), "--no-mirror"));
  ASSERT_EQ(with.w, 480);
  ASSERT_EQ(without.w, 480);
  // The mirror: 0.3 of the width (144 px), 3:1 (48 px), centred, its top 6 px down (hud.cpp, settings.h).
  const int x0 = 168, x1 = 312, y0 = 6, y1 = 54;
  int frame_px = 0, frame_n = 0;  // the dark frame, 2-4 px outside the image
  for (int x = x0; x < x1; ++x)
    for (int y : {y0 - 3, y1 + 2}) {
      const unsigned char* p = with.at(x, y);
      frame_px += p[0] < 40 && p[1] < 40 && p[2] < 40, ++frame_n;
    }
  EXPECT_GT(frame_px, 0.9 * frame_n) << "the mirror's frame is drawn above and below it";
  double diff = 0, sky_blue = 0;
  int n = 0;
  for (int y = y0 + 4; y < y1 - 4; ++y)
    for (int x = x0 + 4; x < x1 - 4; ++x, ++n) {
      for (int c = 0; c < 3; ++c) diff += std::abs(with.at(x, y)[c] - without.at(x, y)[c]);
      sky_blue += without.at(x, y)[2] - without.at(x, y)[0];
    }
  EXPECT_GT(sky_blue / n, 30.0) << "without the mirror the place shows the blue sky";
  // With it, the view behind: the road and grass in its lower part and a lighter horizon sky in the upper part.
  EXPECT_GT(diff / (3 * n), 25.0) << "the mirror replaces the sky there with the view behind";
}

// The lap panel at the top left (the default track has a start/finish gate; the car stands on the grid, so lap 1
// is under way from the start): a dark box with white and grey text, where without the HUD the sky shows.
TEST(Hud, LapTimesShowAtTheTopLeftWhenTheTrackHasAGate) {
  const Rgb with = load(render(test::temp_dir("laps_on"), ""));
  const Rgb without = load(render(test::temp_dir("laps_off"), "--no-hud"));
  ASSERT_EQ(with.w, 480);
  // The panel: 6 px in, three rows of 0.045 h (14 px at 270 px) text: about 110 x 50 px (hud.cpp).
  int dark = 0, text = 0, sky = 0, n = 0;
  for (int y = 8; y < 50; ++y)
    for (int x = 8; x < 100; ++x, ++n) {
      const unsigned char* p = with.at(x, y);
      dark += p[0] < 60 && p[1] < 60 && p[2] < 70;
      text += p[0] > 150 && p[1] > 150 && p[2] > 150;
      const unsigned char* q = without.at(x, y);
      sky += q[2] > q[0] + 20;
    }
  EXPECT_GT(dark, 0.4 * n) << "the panel's dark box";
  EXPECT_GT(text, 0.03 * n) << "its text";
  EXPECT_GT(sky, 0.9 * n) << "without the HUD the place shows the sky";
}

// apex drive --opponents: the AI cars stand on the grid ahead of the driver (who starts at the back), so the
// road ahead shows their red paint; the lap panel gains the race row (position and lap) in yellow.
TEST(Hud, OpponentsAheadOnTheGridAndTheRacePanel) {
  const Rgb race = load(render(test::temp_dir("race_on"), "--opponents 3"));
  const Rgb alone = load(render(test::temp_dir("race_off"), ""));
  ASSERT_EQ(race.w, 480);
  auto count = [](const Rgb& img, int x0, int x1, int y0, int y1, auto pred) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) n += pred(img.at(x, y));
    return n;
  };
  // Car paint (the model's red) above the driver's own car: the band from 40 % to 62 % of the height.
  auto red = [](const unsigned char* p) { return p[0] > 150 && p[1] < 70 && p[2] < 70; };
  const int ahead_race = count(race, 0, race.w, race.h * 40 / 100, race.h * 62 / 100, red);
  const int ahead_alone = count(alone, 0, alone.w, alone.h * 40 / 100, alone.h * 62 / 100, red);
  EXPECT_GT(ahead_race, ahead_alone + 500) << "no opponents drawn ahead";
  // The race row's yellow text (255, 210, 60) in the panel's first row.
  auto yellow = [](const unsigned char* p) { return p[0] > 200 && p[1] > 160 && p[1] < 240 && p[2] < 120; };
  EXPECT_GT(count(race, 8, 140, 8, 24, yellow), 15);
  EXPECT_EQ(count(alone, 8, 140, 8, 24, yellow), 0);
}

// What `draw` draws over a mid-grey backdrop in a 480 x 270 offscreen window, its third frame (the first builds the
// font atlas, an auto-sized window takes its size in the second): RGBA, top row first. Also written to `png`.
std::vector<uint8_t> overlay_pixels(const std::function<void()>& draw, const std::string& png) {
  WindowOptions wo;
  wo.width = 480, wo.height = 270, wo.offscreen = true, wo.vsync = false;
  Window window(wo);
  ImGuiLayer ui(window);
  std::vector<uint8_t> px;
  for (int frame = 0; frame < 3; ++frame) {
    ui.begin_frame();
    ImGui::GetBackgroundDrawList()->AddRectFilled(ImVec2(0, 0), ImVec2(480, 270), IM_COL32(128, 128, 128, 255));
    draw();
    ui.end_frame();
    px = window.read_back();
    std::string err;
    if (frame == 2) {
      EXPECT_TRUE(window.save_png(png, err)) << err;
    }
    window.swap();
  }
  return px;
}

// The lap panel alone, drawn from `info`.
std::vector<uint8_t> panel_pixels(const HudInfo& info, const std::string& png) {
  return overlay_pixels([&] { draw_lap_times(info, 480.0f, 270.0f); }, png);
}

// Pixels of row `row` of the panel (14 px text rows from y = 11.6 at 270 px high, hud layout: 0.045 h clamped to
// 14 px, a 0.4-row pad, the panel 6 px in) that `pred` accepts, in the panel's left 240 px.
template <class Pred>
int in_row(const std::vector<uint8_t>& px, int row, Pred pred) {
  int n = 0;
  const int y0 = 12 + 14 * row, y1 = y0 + 13;
  for (int y = y0; y < y1; ++y)
    for (int x = 6; x < 240; ++x) n += pred(&px[4 * (static_cast<size_t>(y) * 480 + x)]);
  return n;
}
bool red(const uint8_t* p) { return p[0] > 200 && p[1] < 110 && p[2] < 100; }
bool green(const uint8_t* p) { return p[1] > 180 && p[0] < 120 && p[2] < 140; }
bool yellow(const uint8_t* p) { return p[0] > 200 && p[1] > 160 && p[2] < 120; }

// A lap 0.456 s down on the best at this distance: the DELTA row (row 1) in red; its first sector a personal best
// (green) and the second slower (yellow) in the sector row (row 2); the valid lap's row (row 0) has no red. Then a
// lap 0.456 s up, already invalid: the delta green, the lap row red (its time and INVALID), its sectors grey.
TEST(Hud, LapPanelShowsTheDeltaAndColouredSectors) {
  HudInfo info;
  info.lap_timing = true;
  info.lap = 3, info.lap_time = 61.2, info.last_lap = 108.6, info.best_lap = 107.9;
  info.has_delta = true, info.delta = 0.456;
  info.sectors = {{30.1, SplitMark::kPersonalBest}, {31.2, SplitMark::kSlower}, {-1.0, SplitMark::kPending}};
  const std::vector<uint8_t> slower = panel_pixels(info, test::temp_dir("lap_panel") + "/slower.png");
  EXPECT_GT(in_row(slower, 1, red), 20) << "the delta +0.456 in red";
  EXPECT_EQ(in_row(slower, 1, green), 0);
  EXPECT_GT(in_row(slower, 2, green), 15) << "S1, a personal best, in green";
  EXPECT_GT(in_row(slower, 2, yellow), 15) << "S2, slower, in yellow";
  EXPECT_EQ(in_row(slower, 0, red), 0) << "a valid lap's time is not red";

  info.delta = -0.456;
  info.lap_valid = false, info.lap_invalid = "track limits";
  info.sectors = {{29.0, SplitMark::kNotCounted}, {-1.0, SplitMark::kPending}, {-1.0, SplitMark::kPending}};
  const std::vector<uint8_t> faster = panel_pixels(info, test::temp_dir("lap_panel") + "/faster.png");
  EXPECT_GT(in_row(faster, 1, green), 20) << "the delta -0.456 in green";
  EXPECT_EQ(in_row(faster, 1, red), 0);
  EXPECT_GT(in_row(faster, 0, red), 40) << "the invalid lap's row in red with INVALID";
  EXPECT_EQ(in_row(faster, 2, green) + in_row(faster, 2, yellow), 0) << "an invalid lap's sectors are grey";
}

// The lap row's words: a lap or, point to point (a hill climb), a run; INVALID once it no longer counts; with none
// under way the grid, the out-lap, or a stage's start before the first run and the finish after one.
// The hill climb's road falls away from its start (2 % at the spawn, 11 % 100 m on): standing there in neutral,
// the car is held on its parking brake until the driver opens the throttle (it had rolled off by itself, 4.4 km/h
// after 5 s, over the start line that starts the clock). 300 frames at 60 Hz, no input: still standing at the end.
TEST(Hud, TheCarWaitsAtTheHillClimbsStartUntilTheThrottle) {
  const std::string dir = test::temp_dir("hold");
  const std::string cmd = std::string("SDL_VIDEODRIVER=offscreen ") + APEX_BINARY +
                          " drive --offscreen --slow --width 320 --height 180 --no-record --frames 300 --track " +
                          std::string(APEX_SOURCE_DIR) + "/tracks/hill_climb/hill_climb.toml --database " + dir +
                          "/laps.sqlite > " + dir + "/log.txt 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(dir + "/log.txt");
  const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = log.find("ended after 5.0 s of simulated time at ");
  ASSERT_NE(at, std::string::npos) << log;
  const double kmh = std::stod(log.substr(at + std::string("ended after 5.0 s of simulated time at ").size()));
  EXPECT_LT(kmh, 0.5) << log;
}

// The replay bar's lap: in a race of N laps it counts to N and then says "in-lap" (the leader's lap after the flag
// is in the recording, and counting it showed "lap 1/2" for a one-lap race); outside a race, of the laps recorded.
TEST(Hud, ReplayBarLapCountsTheRaceDistanceThenTheInLap) {
  EXPECT_EQ(format_replay_lap(0, 2, 1), "out-lap");
  EXPECT_EQ(format_replay_lap(1, 2, 1), "lap 1/1");
  EXPECT_EQ(format_replay_lap(2, 2, 1), "in-lap");
  EXPECT_EQ(format_replay_lap(3, 4, 0), "lap 3/4");
}

TEST(Hud, LapRowSaysLapOrRunAndWhatStandsBeforeIt) {
  HudInfo info;
  info.lap = 2, info.lap_time = 61.2;
  EXPECT_EQ(lap_row_text(info), "LAP 2  1:01.200");
  info.lap_valid = false;
  EXPECT_EQ(lap_row_text(info), "LAP 2  1:01.200  INVALID");
  info.point_to_point = true, info.lap_valid = true;
  EXPECT_EQ(lap_row_text(info), "RUN 2  1:01.200");
  info.lap = 0;
  EXPECT_EQ(lap_row_text(info), "TO THE START");
  info.last_lap = 93.2;
  EXPECT_EQ(lap_row_text(info), "FINISHED");
  info.point_to_point = false;
  EXPECT_EQ(lap_row_text(info), "OUT LAP");
  info.race_cars = 6;
  EXPECT_EQ(lap_row_text(info), "ON THE GRID");
}

TEST(Hud, DeltaFormat) {
  EXPECT_EQ(format_delta(0.1234), "+0.123");  // positive: slower than the best
  EXPECT_EQ(format_delta(-0.4564), "-0.456");
  EXPECT_EQ(format_delta(-0.0001), "+0.000");  // no "-0.000"
}

TEST(Hud, LapTimeFormat) {
  EXPECT_EQ(format_lap_time(108.6274), "1:48.627");  // minutes, seconds, milliseconds, rounded
  EXPECT_EQ(format_lap_time(59.9996), "1:00.000");
  EXPECT_EQ(format_lap_time(0.0), "0:00.000");
  EXPECT_EQ(format_lap_time(-1.0), "-:--.---");  // no lap yet
}

// ---- The race's screens (ui/race_screens.h) ---------------------------------------------------------------------

// Pixels of an RGBA frame (480 wide) in the box [x0, x1) x [y0, y1) that `pred` accepts.
template <class Pred>
int in_box(const std::vector<uint8_t>& px, int x0, int x1, int y0, int y1, Pred pred) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) n += pred(&px[4 * (static_cast<size_t>(y) * 480 + x)]);
  return n;
}
bool lamp_red(const uint8_t* p) { return p[0] > 200 && p[1] < 60 && p[2] < 60; }
bool lamp_off(const uint8_t* p) { return p[0] < 70 && p[1] < 70 && p[2] < 70; }

// The start lights at 480 x 270: five lamps of radius 0.035 h (9.45 px), 0.9 radius apart, centred on the width,
// their centres 9.45 px below the overlays' top (below the mirror: 6 + 0.1 w + 14 = 68 px; race_screens.cpp).
// Three of five lit: the first three lamps (from the left) red, the last two dark; all out: none red, all five
// dark lamps still shown on the gantry (the moment after the start).
TEST(Hud, StartLightsShowTheLampsLitInOrder) {
  const float r = 0.035f * 270.0f, step = 2.0f * r + 0.9f * r;
  const float x0 = 240.0f - 0.5f * (5.0f * 2.0f * r + 4.0f * 0.9f * r), y = 68.0f + r;
  auto lamp_box = [&](const std::vector<uint8_t>& px, int k, bool (*pred)(const uint8_t*)) {
    const int cx = static_cast<int>(x0 + r + static_cast<float>(k) * step), cy = static_cast<int>(y);
    return in_box(px, cx - 4, cx + 4, cy - 4, cy + 4, pred);  // 64 pixels inside the lamp
  };
  RaceView v;
  v.lights = true, v.lights_lit = 3;
  const std::vector<uint8_t> three = overlay_pixels([&] { draw_start_lights(v, 480.0f, 270.0f); },
                                                    test::temp_dir("race_hud") + "/lights_3.png");
  for (int k = 0; k < 5; ++k) {
    if (k < 3) {
      EXPECT_GT(lamp_box(three, k, lamp_red), 60) << "lamp " << k + 1 << " lit red";
    } else {
      EXPECT_EQ(lamp_box(three, k, lamp_red), 0) << "lamp " << k + 1 << " not lit yet";
      EXPECT_GT(lamp_box(three, k, lamp_off), 60) << "lamp " << k + 1 << " dark";
    }
  }
  v.lights_lit = 0;
  const std::vector<uint8_t> out = overlay_pixels([&] { draw_start_lights(v, 480.0f, 270.0f); },
                                                  test::temp_dir("race_hud") + "/lights_out.png");
  EXPECT_EQ(in_box(out, 100, 380, 40, 120, lamp_red), 0) << "lights out: none red";
  for (int k = 0; k < 5; ++k) EXPECT_GT(lamp_box(out, k, lamp_off), 60) << "lamp " << k + 1;
  v.lights = false;
  const std::vector<uint8_t> none = overlay_pixels([&] { draw_start_lights(v, 480.0f, 270.0f); },
                                                   test::temp_dir("race_hud") + "/lights_none.png");
  EXPECT_EQ(in_box(none, 100, 380, 40, 120, lamp_off), 0) << "no gantry once the start is over";
}

// JUMP START in red at the top centre (below the mirror), and the chequered flag: black and white squares in equal
// numbers, with FINISHED under it once the driver is across the line.
TEST(Hud, JumpStartBannerAndChequeredFlag) {
  RaceView v;
  v.jump_start = true, v.penalty = 10.0;
  const std::vector<uint8_t> jump = overlay_pixels([&] { draw_race_banners(v, 480.0f, 270.0f); },
                                                   test::temp_dir("race_hud") + "/jump.png");
  auto red_text = [](const uint8_t* p) { return p[0] > 200 && p[1] < 110 && p[2] < 100; };
  EXPECT_GT(in_box(jump, 120, 360, 60, 100, red_text), 60) << "JUMP START in red";
  EXPECT_EQ(in_box(jump, 0, 480, 110, 270, red_text), 0) << "nothing else drawn";
  v = RaceView{};
  v.chequered = true, v.finished = true, v.position = 2;
  const std::vector<uint8_t> flag = overlay_pixels([&] { draw_race_banners(v, 480.0f, 270.0f); },
                                                   test::temp_dir("race_hud") + "/flag.png");
  // The flag: 8 x 5 squares of 0.45 x 0.06 h (7.3 px) from y = 68 px, centred.
  auto black = [](const uint8_t* p) { return p[0] < 20 && p[1] < 20 && p[2] < 20; };
  auto white = [](const uint8_t* p) { return p[0] > 235 && p[1] > 235 && p[2] > 235; };
  const int b = in_box(flag, 210, 270, 69, 103, black), w = in_box(flag, 210, 270, 69, 103, white);
  EXPECT_GT(b, 600) << "black squares";
  EXPECT_GT(w, 600) << "white squares";
  EXPECT_NEAR(static_cast<double>(b) / w, 1.0, 0.25) << "as many black as white";
  EXPECT_GT(in_box(flag, 150, 330, 106, 140, white), 40) << "FINISHED P2 under the flag";
  EXPECT_EQ(in_box(flag, 0, 480, 0, 270, red_text), 0) << "no jump start";
}

// The results rows from standings: the winner's total time, a gap on the leader's lap, a lapped finisher as
// "+1 lap", a penalty's text, a car not finished as DNF once the race is over (still "racing" before), and the
// driver's own row marked.
TEST(Hud, ResultRowsFormatTimesGapsLapsDownPenaltiesAndDnf) {
  std::vector<RaceStanding> st(4);
  st[0] = RaceStanding{1, 2, "ai-2", 3, true, 0, 312.3456, 0.0, false, 101.2345, 1.0, 0.0, 0, 0.0};
  st[1] = RaceStanding{2, 3, "you", 3, true, 0, 325.0, 10.0, true, 102.5, 1.0, 12.6544, 0, 0.0};
  st[2] = RaceStanding{3, 0, "ai-1", 2, true, 1, 300.0, 0.0, false, std::nullopt, 1.0, 0.0, 0, 0.0};
  st[3] = RaceStanding{4, 1, "ai-3", 1, false, 2, 150.0, 0.0, false, 110.0, 1.0, 0.0, 0, 0.0};
  const std::vector<ResultRow> over = result_rows(st, true, 3);
  ASSERT_EQ(over.size(), 4u);
  EXPECT_EQ(over[0].time, "5:12.346");
  EXPECT_EQ(over[0].best, "1:41.235");
  EXPECT_EQ(over[1].time, "+12.654");
  EXPECT_EQ(over[1].penalty, "+10 s jump start");
  EXPECT_TRUE(over[1].you);
  EXPECT_FALSE(over[0].you);
  EXPECT_EQ(over[2].time, "+1 lap");
  EXPECT_EQ(over[2].best, "-");
  EXPECT_EQ(over[3].time, "DNF");
  EXPECT_EQ(over[3].penalty, "");
  EXPECT_EQ(result_rows(st, false, 3)[3].time, "racing");
}

// The results screen: a window in the middle with the table; the driver's row in yellow, a penalty in red, the
// buttons under it. Where it is not drawn the grey backdrop shows.
TEST(Hud, ResultsScreenShowsTheTable) {
  std::vector<ResultRow> rows = {{"1", "ai-2", "5:12.346", "3", "1:41.235", "", false},
                                 {"2", "you", "+12.654", "3", "1:42.500", "+10 s jump start", true},
                                 {"3", "ai-1", "+1 lap", "2", "-", "", false}};
  const std::vector<uint8_t> px = overlay_pixels([&] { draw_results("Results", rows, 480.0f, 270.0f); },
                                                 test::temp_dir("race_hud") + "/results.png");
  auto dark = [](const uint8_t* p) { return p[0] < 60 && p[1] < 60 && p[2] < 70; };
  auto yellow = [](const uint8_t* p) { return p[0] > 200 && p[1] > 160 && p[1] < 235 && p[2] < 120; };
  auto red = [](const uint8_t* p) { return p[0] > 200 && p[1] < 110 && p[2] < 100; };
  EXPECT_GT(in_box(px, 200, 280, 130, 170, dark), 0.5 * 80 * 40) << "the window's dark background in the middle";
  EXPECT_GT(in_box(px, 0, 480, 0, 270, yellow), 40) << "the driver's row in yellow";
  EXPECT_GT(in_box(px, 0, 480, 0, 270, red), 40) << "the penalty in red";
  auto grey = [](const uint8_t* p) { return p[0] == 128 && p[1] == 128 && p[2] == 128; };
  EXPECT_GT(in_box(px, 0, 20, 0, 270, grey), 0.95 * 20 * 270) << "the backdrop at the left edge";
}

// apex drive --opponents 3 offscreen, 200 frames at 60 Hz (3.3 s: the third light is on since 3 s), the driver's
// foot off the throttle: the gantry shows three red lamps at the top centre, and no JUMP START. With the throttle
// held at 0.5 from the first frame the driver's car leaves the grid before the lights: JUMP START is printed.
TEST(Hud, DriveRaceShowsTheStartLightsAndAJumpStart) {
  const std::string dir = test::temp_dir("drive_lights");
  const std::string base = std::string("SDL_VIDEODRIVER=offscreen ") + APEX_BINARY +
                           " drive --offscreen --slow --width 480 --height 270 --no-record --opponents 3 --laps 1 ";
  const std::string cmd = base + "--frames 200 --screenshot " + dir + " > " + dir + "/log.txt 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const Rgb img = load(dir + "/frame_199.png");
  ASSERT_EQ(img.w, 480);
  int red_px = 0;
  for (int y = 60; y < 100; ++y)
    for (int x = 150; x < 330; ++x) red_px += lamp_red(img.at(x, y));
  // Each lamp's red inside its 1.5 px grey rim is pi (0.035 h - 1.5)^2 = 199 px: three lit, not two or four.
  const double lamp = M_PI * std::pow(0.035 * 270 - 1.5, 2);
  EXPECT_GT(red_px, 2.5 * lamp) << "three lamps lit";
  EXPECT_LT(red_px, 3.5 * lamp) << "not four or five";
  const std::string log = [&] {
    std::ifstream in(dir + "/log.txt");
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }();
  EXPECT_EQ(log.find("JUMP START"), std::string::npos) << log;
  const std::string jump = base + "--frames 120 --throttle 0.5 > " + dir + "/jump.txt 2>&1";
  ASSERT_EQ(std::system(jump.c_str()), 0) << jump;
  std::ifstream in(dir + "/jump.txt");
  const std::string jlog((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(jlog.find("apex drive: JUMP START"), std::string::npos) << jlog;
}

// apex drive --opponent-car: the opponents race in the listed car files (named after them), the driver in --car;
// the recording names each car's own file (so the replay and the lap database are of the right cars), and a car
// file without --opponents is an error.
TEST(Hud, DriveRaceOfSeveralCarFiles) {
  const std::string dir = test::temp_dir("drive_mixed");
  const std::string other = std::string(APEX_SOURCE_DIR) + "/params/cars/report_2010.toml";
  const std::string cmd = std::string("SDL_VIDEODRIVER=offscreen ") + APEX_BINARY +
                          " drive --offscreen --slow --width 320 --height 180 --frames 30 --opponents 2 --laps 1"
                          " --opponent-car " + other + " --database " + dir + "/laps.sqlite --record " + dir +
                          "/r.apexreplay > " + dir + "/log.txt 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::string info = std::string(APEX_BINARY) + " replay " + dir + "/r.apexreplay > " + dir + "/info.txt 2>&1";
  ASSERT_EQ(std::system(info.c_str()), 0) << info;
  std::ifstream in(dir + "/info.txt");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("car 0 report_2010-1: " + other), std::string::npos) << text;
  EXPECT_NE(text.find("car 1 report_2010-2: " + other), std::string::npos) << text;
  EXPECT_NE(text.find("car 2 you: "), std::string::npos) << text;
  EXPECT_NE(text.find("params/cars/corvette_c5.toml, driven by a person"), std::string::npos) << text;
  const std::string alone = std::string(APEX_BINARY) + " drive --offscreen --frames 1 --opponent-car " + other +
                            " > " + dir + "/alone.txt 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(alone.c_str())), 2);
  std::ifstream a(dir + "/alone.txt");
  const std::string atext((std::istreambuf_iterator<char>(a)), std::istreambuf_iterator<char>());
  EXPECT_NE(atext.find("--opponent-car: needs --opponents N"), std::string::npos) << atext;
}

}  // namespace
}  // namespace apex
