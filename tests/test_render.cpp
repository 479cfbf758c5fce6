// Render tests: property checks on real frames rendered offscreen (SDL offscreen driver, EGL + llvmpipe) at a
// small size, plus the sky model and settings loader without GL. Every threshold says what it guards.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>

#include "assets/mesh_import.h"
#include "assets/track_loader.h"
#include "core/error.h"
#include "platform/window.h"
#include "render/renderer.h"
#include "render/snapshot_pose.h"
#include "ac3d_track_fixture.h"
#include "support.h"
#include "track_fixtures.h"

namespace apex {
namespace {

constexpr int kW = 256, kH = 144;

struct Image {
  int w = 0, h = 0;
  std::vector<uint8_t> px;  // RGBA, top row first
  const uint8_t* at(int x, int y) const { return &px[(static_cast<size_t>(y) * w + x) * 4]; }
  // Mean of channel c (0..2) or luminance (c = 3) over rows [y0, y1) and columns [x0, x1).
  double mean(int c, int x0, int y0, int x1, int y1) const {
    double s = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const uint8_t* p = at(x, y);
        s += c < 3 ? p[c] : 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      }
    return s / ((x1 - x0) * (y1 - y0));
  }
  double mean(int c) const { return mean(c, 0, 0, w, h); }
  // Mean absolute luminance gradient (sharpness) over rows [y0, y1).
  double sharpness(int y0, int y1) const {
    double s = 0;
    auto lum = [&](int x, int y) { const uint8_t* p = at(x, y); return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]; };
    for (int y = y0; y < y1 - 1; ++y)
      for (int x = 0; x < w - 1; ++x) s += std::abs(lum(x + 1, y) - lum(x, y)) + std::abs(lum(x, y + 1) - lum(x, y));
    return s / ((y1 - y0 - 1) * (w - 1));
  }
};

double mean_abs_diff(const Image& a, const Image& b) {
  double s = 0;
  for (size_t i = 0; i < a.px.size(); i += 4)
    for (int c = 0; c < 3; ++c) s += std::abs(a.px[i + c] - b.px[i + c]);
  return s / (a.px.size() / 4 * 3);
}

class Render : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    WindowOptions wo;
    wo.width = kW, wo.height = kH, wo.offscreen = true, wo.vsync = false;
    window_ = std::make_unique<Window>(wo);
    car_ = std::make_unique<CarParams>(test::c5());
    TrackLoadOptions to;
    to.render_data = true;
    to.surfaces_file = test::source_path("params/surfaces.toml");
    track_ = std::make_unique<LoadedTrack>(load_track(test::source_path("tracks/apex_park/apex_park.gltf"), to));
    const MeshData body = import_mesh(test::source_path("models/apex_car/apex_car.gltf"));
    const MeshData wheel = import_mesh(test::source_path("models/apex_car/wheel.gltf"));
    RenderSettings rs;
    rs.anisotropy = 1;  // llvmpipe: 5x cheaper frames; the properties tested do not depend on it
    renderer_ = std::make_unique<Renderer>(rs, test::source_path("shaders"), track_->mesh, body, wheel,
                                           car_model_placement(*car_));
    sim_ = std::make_unique<Simulation>(*car_, track_->track.ground, SimSettings{});
  }
  static void TearDownTestSuite() {
    renderer_.reset();
    sim_.reset();
    window_.reset();
  }
  void SetUp() override {
    RenderSettings s;
    s.reflection_interval = 1;
    s.shadow_map_size = 1024;
    renderer_->settings() = s;
    renderer_->reset_history();
    renderer_->invalidate_environment();
  }

  static RenderSettings& settings() { return renderer_->settings(); }
  static CarPose car_pose(const Eigen::Vector3f& shift = {0, 0, 0}) {
    CarPose p = interpolate_pose(sim_->snapshot(), sim_->snapshot(), 1.0f, {0, 0, 0, 0});
    p.position += shift;
    for (auto& w : p.wheels) w.center += shift;
    return p;
  }
  static FrameView chase_view(float hours) {
    FrameView v;
    v.car = car_pose();
    CameraRig rig;
    const CameraSubject s{v.car.position, v.car.orientation, {0, 0, 0}};
    rig.snap(s);
    v.camera = rig.update(0.0f, s, {});
    v.time_of_day = hours;
    return v;
  }
  /// A view from 1.5 m above the car's spawn, towards azimuth az (rad from +x) and pitch (rad, up positive).
  static FrameView look(float hours, float az, float pitch, const Eigen::Vector3f& shift = {0, 0, 0}) {
    FrameView v;
    v.car = car_pose();
    v.camera.eye = v.car.position + Eigen::Vector3f(-8, 0, 1.0f) + shift;
    v.camera.target = v.camera.eye + Eigen::Vector3f(std::cos(pitch) * std::cos(az), std::cos(pitch) * std::sin(az),
                                                     std::sin(pitch));
    v.time_of_day = hours;
    return v;
  }
  /// Renders `before` (history), then `v`, and reads the frame back.
  static Image frame(const FrameView& v, const FrameView* before = nullptr) {
    renderer_->reset_history();
    renderer_->render(before ? *before : v, kW, kH);
    renderer_->render(v, kW, kH);
    Image img;
    img.w = window_->width(), img.h = window_->height();
    img.px = window_->read_back();
    if (const char* dir = std::getenv("APEX_RENDER_TEST_DUMP")) {  // look at what the assertions see
      static int n = 0;
      std::string err;
      const auto* t = ::testing::UnitTest::GetInstance()->current_test_info();
      window_->save_png(std::string(dir) + "/" + t->name() + "_" + std::to_string(n++) + ".png", err);
    }
    window_->swap();
    return img;
  }
  /// Solar time at which the sun stands `elev_deg` above the western horizon.
  static float evening_hours(float elev_deg) {
    float h = 12.0f;
    while (h < 23.0f && std::asin(sun_direction(h).z()) * 57.2958f > elev_deg) h += 0.01f;
    return h;
  }

  static std::unique_ptr<Window> window_;
  static std::unique_ptr<CarParams> car_;
  static std::unique_ptr<LoadedTrack> track_;
  static std::unique_ptr<Renderer> renderer_;
  static std::unique_ptr<Simulation> sim_;
};

std::unique_ptr<Window> Render::window_;
std::unique_ptr<CarParams> Render::car_;
std::unique_ptr<LoadedTrack> Render::track_;
std::unique_ptr<Renderer> Render::renderer_;
std::unique_ptr<Simulation> Render::sim_;

TEST_F(Render, NoonSkyBrighterAndBluerThanSunsetWhichIsRedderNearTheHorizon) {
  settings().bloom = false;
  settings().motion_blur = false;
  settings().auto_exposure = false;
  const float sunset = evening_hours(2.0f);
  const Eigen::Vector3f s = sun_direction(sunset);
  const float az = std::atan2(s.y(), s.x()) + 0.7f;  // beside the sun, not into its disc
  const float az_sun = std::atan2(s.y(), s.x()) + 0.3f;
  const Image noon = frame(look(12.0f, az, 0.45f));
  const Image eve = frame(look(sunset, az, 0.45f));
  // Upper 40 % of the frame is sky in both.
  const int y1 = kH * 4 / 10;
  EXPECT_GT(noon.mean(3, 0, 0, kW, y1), eve.mean(3, 0, 0, kW, y1) + 10) << "noon sky brighter than sunset";
  EXPECT_GT(noon.mean(2, 0, 0, kW, y1) / noon.mean(0, 0, 0, kW, y1),
            eve.mean(2, 0, 0, kW, y1) / eve.mean(0, 0, 0, kW, y1) + 0.1) << "noon bluer";
  EXPECT_GT(noon.mean(2, 0, 0, kW, y1), noon.mean(0, 0, 0, kW, y1)) << "noon sky is blue";
  // Just above the horizon (pitch 0.45 rad, 60 deg fov: the horizon is ~0.84 of the half-height below centre).
  const int yh = static_cast<int>(kH * 0.5 * (1 + std::tan(0.45) / std::tan(30 * 3.14159 / 180)));
  const Image eve_h = frame(look(sunset, az_sun, 0.2f));
  const int yh2 = static_cast<int>(kH * 0.5 * (1 + std::tan(0.2) / std::tan(30 * 3.14159 / 180)));
  const Image noon_h = frame(look(12.0f, az_sun, 0.2f));
  auto red_blue = [&](const Image& im, int y0, int y1) { return im.mean(0, 0, y0, kW, y1) / im.mean(2, 0, y0, kW, y1); };
  EXPECT_GT(red_blue(eve_h, yh2 - 20, yh2 - 4), red_blue(eve_h, 0, 20) + 0.1)
      << "at sunset the horizon is redder than the sky above";
  EXPECT_GT(red_blue(eve_h, yh2 - 20, yh2 - 4), red_blue(noon_h, yh2 - 20, yh2 - 4) + 0.1)
      << "and redder than the noon horizon";
  (void)yh;
}

TEST_F(Render, BloomSpreadsLightAroundTheSun) {
  settings().motion_blur = false;
  const float h = evening_hours(8.0f);
  const Eigen::Vector3f s = sun_direction(h);
  const float az = std::atan2(s.y(), s.x()), el = std::asin(s.z());
  settings().bloom = false;
  const Image off = frame(look(h, az, el));
  settings().bloom = true;
  const Image on = frame(look(h, az, el));
  // A ring 12..30 px from the sun (frame centre) gains light; it is sky, not the sun's disc (~2 px).
  double ring_on = 0, ring_off = 0;
  int n = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const double r = std::hypot(x - kW / 2 + 0.5, y - kH / 2 + 0.5);
      if (r < 12 || r > 30) continue;
      ring_on += on.at(x, y)[0] + on.at(x, y)[1] + on.at(x, y)[2];
      ring_off += off.at(x, y)[0] + off.at(x, y)[1] + off.at(x, y)[2];
      ++n;
    }
  EXPECT_GT(ring_on / n, ring_off / n + 6.0) << "bloom brightens the ring around the sun";
}

TEST_F(Render, ExposureChangesBrightnessAndToneMappingKeepsRange) {
  settings().bloom = false;
  settings().auto_exposure = false;
  settings().motion_blur = false;
  double last = -1;
  for (float e : {0.25f, 0.5f, 1.0f, 2.0f, 4.0f}) {
    settings().exposure = e;
    const Image img = frame(chase_view(14.0f));
    const double m = img.mean(3);
    EXPECT_GT(m, last + 3) << "exposure " << e << " brighter than the one before";
    last = m;
    if (e == 4.0f) {
      // ACES compresses: at 4x the frame is bright but far from all white.
      size_t white = 0;
      for (size_t i = 0; i < img.px.size(); i += 4) white += img.px[i] == 255 && img.px[i + 1] == 255 && img.px[i + 2] == 255;
      EXPECT_LT(white, img.px.size() / 4 / 2) << "less than half the pixels clip at exposure 4";
    }
  }
  const std::vector<float> hdr = renderer_->read_hdr();
  for (float v : hdr) ASSERT_TRUE(std::isfinite(v) && v >= 0.0f);
}

TEST_F(Render, NormalMappingChangesTheLitAsphalt) {
  settings().bloom = false;
  settings().motion_blur = false;
  const FrameView v = look(9.0f, 0.3f, -0.9f);  // morning sun, low: the bumps catch it
  settings().normal_mapping = false;
  const Image flat = frame(v);
  settings().normal_mapping = true;
  const Image bumpy = frame(v);
  EXPECT_GT(mean_abs_diff(flat, bumpy), 2.0) << "normal maps change the lit surface";
  EXPECT_GT(bumpy.sharpness(kH / 2, kH), 1.1 * flat.sharpness(kH / 2, kH)) << "and add fine light/dark detail";
}

TEST_F(Render, MotionBlurSmearsAtSpeedNotAtRest) {
  settings().bloom = false;
  const Eigen::Vector3f step(0.5f, 0, 0);  // 30 m/s at 60 frames per second
  const FrameView a = look(14.0f, 0.0f, -0.25f), b = look(14.0f, 0.0f, -0.25f, step);
  settings().motion_blur = false;
  const Image rest_off = frame(a, &a), fast_off = frame(b, &a);
  settings().motion_blur = true;
  const Image rest_on = frame(a, &a), fast_on = frame(b, &a);
  EXPECT_LT(mean_abs_diff(rest_on, rest_off), 0.2) << "no blur at rest";
  EXPECT_LT(fast_on.sharpness(kH / 2, kH), 0.8 * fast_off.sharpness(kH / 2, kH)) << "the ground smears at speed";
}

TEST_F(Render, CarIsVisibleInTheChaseView) {
  const Image img = frame(chase_view(14.0f));
  int red = 0, central = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const uint8_t* p = img.at(x, y);
      if (p[0] > 80 && p[0] > 1.6 * p[1] && p[0] > 1.6 * p[2]) {
        ++red;
        central += std::abs(x - kW / 2) < kW / 4;
      }
    }
  EXPECT_GT(red, kW * kH / 50) << "the red car covers > 2 % of the frame";
  EXPECT_GT(central, red * 8 / 10) << "in the middle of the frame";
}

TEST_F(Render, CarReflectionFollowsTheEnvironment) {
  settings().bloom = false;
  settings().motion_blur = false;
  auto car_term = [&](float hours) {
    settings().reflections = false;
    const Image off = frame(chase_view(hours));
    settings().reflections = true;
    renderer_->invalidate_environment();
    const Image on = frame(chase_view(hours));
    return std::pair{off, on};
  };
  const auto [noon_off, noon_on] = car_term(12.0f);
  const auto [eve_off, eve_on] = car_term(evening_hours(6.0f));
  // Car pixels (red in the noon frame without reflections).
  double d_noon = 0, d_eve = 0, d_change = 0;
  int n = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const uint8_t* p = noon_off.at(x, y);
      if (!(p[0] > 80 && p[0] > 1.6 * p[1] && p[0] > 1.6 * p[2])) continue;
      for (int c = 0; c < 3; ++c) {
        const double rn = noon_on.at(x, y)[c] - noon_off.at(x, y)[c], re = eve_on.at(x, y)[c] - eve_off.at(x, y)[c];
        d_noon += std::abs(rn), d_eve += std::abs(re), d_change += std::abs(rn - re);
      }
      ++n;
    }
  ASSERT_GT(n, 100);
  EXPECT_GT(d_noon / n, 3.0) << "the reflection is visible on the paint";
  EXPECT_GT(d_change / n, 2.0) << "and it changes when the sky changes";
}

TEST_F(Render, EveryEffectOnHasNoNanOrBlackPixels) {
  const FrameView a = chase_view(16.0f);
  FrameView b = a;
  b.car = car_pose({0.4f, 0.05f, 0});
  b.camera.eye += Eigen::Vector3f(0.4f, 0.05f, 0);
  b.camera.target += Eigen::Vector3f(0.4f, 0.05f, 0);
  const Image img = frame(b, &a);
  for (float v : renderer_->read_hdr()) ASSERT_TRUE(std::isfinite(v) && v >= 0.0f) << "HDR scene finite";
  size_t black = 0;
  for (size_t i = 0; i < img.px.size(); i += 4) black += img.px[i] + img.px[i + 1] + img.px[i + 2] == 0;
  EXPECT_LT(black, img.px.size() / 4 / 200) << "under 0.5 % black pixels";
  EXPECT_GT(img.mean(3), 40);
  EXPECT_LT(img.mean(3), 220);
}

TEST_F(Render, NightIsDarkWithHeadlightsOnTheRoad) {
  settings().motion_blur = false;
  const Image day = frame(chase_view(14.0f));
  const Image night = frame(chase_view(1.0f));
  EXPECT_LT(night.mean(3, 0, 0, kW, kH / 3), 0.3 * day.mean(3, 0, 0, kW, kH / 3)) << "night sky is dark";
  settings().headlights = false;
  const Image dark = frame(chase_view(1.0f));
  EXPECT_GT(night.mean(3, kW / 4, kH / 3, 3 * kW / 4, kH * 2 / 3), dark.mean(3, kW / 4, kH / 3, 3 * kW / 4, kH * 2 / 3) + 1)
      << "headlights light the road ahead";
}

// The rear-view mirror is the rear camera's view, mirror-reversed, in an off-screen texture: its middle part
// matches (cell by cell, within 6 of 255 levels) a main-view render from mirror_camera() flipped left to right,
// and matches it clearly worse unflipped (the scene behind is not symmetric: barrier on one side, pit lane on
// the other). Same vertical field, so the 16:9 main frame is the central 16/9 / 3 of the 3:1 mirror.
TEST_F(Render, MirrorShowsTheRearCameraViewReversedLeftToRight) {
  settings().bloom = false;
  settings().motion_blur = false;
  settings().shadows = false;  // the shadow box follows the main camera's focus, which differs between the two
  settings().mirror_width = 0.8f;
  FrameView v = chase_view(14.0f);
  v.mirror = true;
  frame(v);
  const int mw = renderer_->mirror_width(), mh = renderer_->mirror_height();
  ASSERT_EQ(mw, std::lround(kW * 0.8f));
  ASSERT_EQ(mh, mw / 3);
  const std::vector<uint8_t> mirror = renderer_->read_mirror();  // bottom row first
  FrameView rear = v;
  rear.mirror = false;
  rear.camera = mirror_camera(v.car.position, v.car.orientation, settings().mirror_fov_deg);
  rear.car.position.z() -= 500.0f;  // the main view draws the car, the mirror does not: move it out of sight
  for (auto& w : rear.car.wheels) w.center.z() -= 500.0f;
  const Image cam = frame(rear);
  constexpr int kCx = 8, kCy = 4;
  const double span = (static_cast<double>(kW) / kH) / 3.0;  // main frame's share of the mirror's width
  auto compare = [&](bool flipped) {
    double diff = 0;
    for (int cy = 0; cy < kCy; ++cy)
      for (int cx = 0; cx < kCx; ++cx) {
        double a[3] = {0, 0, 0}, b[3] = {0, 0, 0};
        int na = 0, nb = 0;
        for (int y = cy * kH / kCy; y < (cy + 1) * kH / kCy; ++y)
          for (int x = cx * kW / kCx; x < (cx + 1) * kW / kCx; ++x, ++na)
            for (int c = 0; c < 3; ++c) a[c] += cam.at(x, y)[c];
        for (int y = cy * mh / kCy; y < (cy + 1) * mh / kCy; ++y)
          for (double f = cx / double(kCx); f < (cx + 1) / double(kCx); f += 1.0 / (span * mw), ++nb) {
            const double u = 0.5 + (f - 0.5) * span;  // across the mirror texture
            const int x = std::clamp(static_cast<int>((flipped ? 1.0 - u : u) * mw), 0, mw - 1);
            const uint8_t* p = &mirror[(static_cast<size_t>(mh - 1 - y) * mw + x) * 4];
            for (int c = 0; c < 3; ++c) b[c] += p[c];
          }
        for (int c = 0; c < 3; ++c) diff += std::abs(a[c] / na - b[c] / nb);
      }
    return diff / (kCx * kCy * 3);
  };
  const double mirrored = compare(true), straight = compare(false);
  EXPECT_LT(mirrored, 6.0) << "the mirror shows the rear camera's view, reversed";
  EXPECT_GT(straight, mirrored + 3.0) << "and reversed matters: the unreversed view matches worse";
  settings().mirror_width = RenderSettings{}.mirror_width;
}

TEST_F(Render, WholeDayCycleStaysFiniteAndNightDarkerThanDay) {
  // Every hour of a day, all effects on: the scattering integral's exponentials (sun below the horizon)
  // must not overflow into NaN or infinity anywhere in the frame.
  double day = 0, night = 1e9;
  for (float h = 0.0f; h < 24.0f; h += 1.0f) {
    const Image img = frame(chase_view(h));
    for (float v : renderer_->read_hdr()) ASSERT_TRUE(std::isfinite(v) && v >= 0.0f) << "at " << h << " h";
    if (h == 13.0f) day = img.mean(3, 0, 0, kW, kH / 3);
    if (h == 0.0f) night = img.mean(3, 0, 0, kW, kH / 3);
  }
  EXPECT_LT(night, 0.3 * day);
}

// The chase camera rests 6.5 m behind and 2 m above a car driving straight at 30 m/s (the velocity feed-forward
// leaves no lag), and in a spin (yaw 3 rad/s while sliding on at 20 m/s, slowing at 0.8 g, as after losing the
// rear at speed) it never closes in to under 4.5 m horizontally, where it would look through the car.
// Issue 14: a TORCS-style AC3D track with SGI textures (ac3d_track_fixture.h) is drawn with its textures: the
// frame is not one colour (a track drawn all white or all in one stand-in colour would be), and the road under
// the camera has the asphalt texture's hue (chromaticity within 0.05 of the texture's mean, which lighting and
// tone mapping scale but barely tint at noon) and is not white.
TEST_F(Render, Ac3dTrackDrawsItsSgiTexturesNotWhite) {
  const test::Ac3dTrack fx = test::write_ac3d_track(test::temp_dir("render_ac3d"));
  TrackLoadOptions to;
  to.render_data = true;
  to.surfaces_file = test::source_path("params/surfaces.toml");
  const LoadedTrack t = load_track(fx.mesh, to);
  ASSERT_EQ(t.mesh.missing_textures.size(), 1u);  // the fixture's one deliberately missing board texture
  const MeshData body = import_mesh(test::source_path("models/apex_car/apex_car.gltf"));
  const MeshData wheel = import_mesh(test::source_path("models/apex_car/wheel.gltf"));
  RenderSettings rs;
  rs.anisotropy = 1;
  rs.bloom = false;
  rs.motion_blur = false;
  Renderer r(rs, test::source_path("shaders"), t.mesh, body, wheel, car_model_placement(*car_));
  const Vec3& sp = t.track.ground.spawn_position;
  FrameView v;
  v.car = car_pose(Eigen::Vector3f(0, 0, -100));  // the car out of sight below the ground
  v.time_of_day = 12.0f;
  const float h = static_cast<float>(t.track.ground.spawn_heading);
  v.camera.eye = Eigen::Vector3f(float(sp.x()), float(sp.y()), float(sp.z()) + 4.0f);
  v.camera.target = v.camera.eye + Eigen::Vector3f(std::cos(h) * 0.5f, std::sin(h) * 0.5f, -1.0f);
  r.render(v, kW, kH);
  r.render(v, kW, kH);
  Image img;
  img.w = window_->width(), img.h = window_->height();
  img.px = window_->read_back();
  if (const char* dir = std::getenv("APEX_RENDER_TEST_DUMP")) {
    std::string err;
    window_->save_png(std::string(dir) + "/ac3d_track.png", err);
  }
  window_->swap();
  std::map<int, int> bins;  // 4 bits per channel
  for (size_t i = 0; i < img.px.size(); i += 4) ++bins[(img.px[i] >> 4) << 8 | (img.px[i + 1] >> 4) << 4 | img.px[i + 2] >> 4];
  int most = 0;
  for (const auto& [k, n] : bins) most = std::max(most, n);
  EXPECT_LT(most, kW * kH / 2) << "one colour covers half the frame";
  // The road straight below the camera: the middle of the frame.
  const int x0 = kW * 2 / 5, x1 = kW * 3 / 5, y0 = kH * 2 / 5, y1 = kH * 3 / 5;
  const double R = img.mean(0, x0, y0, x1, y1), G = img.mean(1, x0, y0, x1, y1), B = img.mean(2, x0, y0, x1, y1);
  const Vec3 m = fx.asphalt_mean;
  const double sum = R + G + B, msum = m.sum();
  EXPECT_NEAR(R / sum, m.x() / msum, 0.05) << R << " " << G << " " << B;
  EXPECT_NEAR(G / sum, m.y() / msum, 0.05);
  EXPECT_NEAR(B / sum, m.z() / msum, 0.05);
  EXPECT_LT(std::max({R, G, B}), 230.0) << "drawn white";
}

// A big track: 720,000 triangles in 300 nodes with a material each (a 1.2 km square of 600 x 600 quads, 20 x 15
// patches). The renderer draws it as a few draws per material within square chunks (render/gpu_mesh.h) and skips
// the chunks out of view: seen whole from above, every triangle is drawn in at most 4 draws per material; looking
// out from one corner, away from it, under a tenth. (Shadows, reflections and the mirror off: one pass.)
TEST_F(Render, BigTrackIsDrawnInChunksCulledToTheView) {
  MeshData m;
  constexpr int kQuads = 600, kNodesX = 20, kNodesY = 15;
  constexpr float kSize = 1200.0f, kCell = kSize / kQuads;
  for (int j = 0; j <= kQuads; ++j)
    for (int i = 0; i <= kQuads; ++i) m.positions.insert(m.positions.end(), {i * kCell - 600.0f, j * kCell - 600.0f, 0.0f});
  for (int ny = 0; ny < kNodesY; ++ny)
    for (int nx = 0; nx < kNodesX; ++nx) {
      MeshPart part;
      part.node_name = "patch" + std::to_string(ny * kNodesX + nx);
      part.material = static_cast<int>(m.materials.size());
      part.first_index = static_cast<uint32_t>(m.indices.size());
      for (int j = ny * kQuads / kNodesY; j < (ny + 1) * kQuads / kNodesY; ++j)
        for (int i = nx * kQuads / kNodesX; i < (nx + 1) * kQuads / kNodesX; ++i) {
          const uint32_t a = j * (kQuads + 1) + i, b = a + 1, c = a + kQuads + 1, d = c + 1;
          m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
        }
      part.index_count = static_cast<uint32_t>(m.indices.size()) - part.first_index;
      m.parts.push_back(part);
      MeshMaterial mat;
      mat.name = part.node_name;
      mat.base_color = {0.2f + 0.002f * part.material, 0.4f, 0.3f, 1.0f};
      m.materials.push_back(mat);
    }
  const size_t total = m.indices.size() / 3;
  ASSERT_EQ(total, 720000u);
  const MeshData body = import_mesh(test::source_path("models/apex_car/apex_car.gltf"));
  const MeshData wheel = import_mesh(test::source_path("models/apex_car/wheel.gltf"));
  RenderSettings rs;
  rs.anisotropy = 1;
  rs.shadows = rs.reflections = rs.mirror = rs.bloom = rs.motion_blur = false;
  Renderer r(rs, test::source_path("shaders"), m, body, wheel, car_model_placement(*car_));
  FrameView v;
  v.car = car_pose(Eigen::Vector3f(0, 0, -100));
  v.time_of_day = 12.0f;
  v.camera.eye = Eigen::Vector3f(0, 0, 1500);  // straight down over the middle: all of it in view
  v.camera.target = Eigen::Vector3f(0, 0.01f, 0);
  r.render(v, kW, kH);
  window_->swap();
  std::printf("whole: %d draws, %zu triangles\n", r.stats().track_draws, r.stats().track_triangles);
  EXPECT_EQ(r.stats().track_triangles, total);
  EXPECT_LE(r.stats().track_draws, 4 * 300);  // a patch is split over at most four chunks (at a chunk corner)
  EXPECT_GE(r.stats().track_draws, 300);
  v.camera.eye = Eigen::Vector3f(-590, -590, 2);  // at one corner, looking out, away from the track
  v.camera.target = Eigen::Vector3f(-600, -600, 1.8f);
  r.render(v, kW, kH);
  window_->swap();
  std::printf("corner: %d draws, %zu triangles\n", r.stats().track_draws, r.stats().track_triangles);
  EXPECT_LT(r.stats().track_triangles, total / 10);
}

TEST(Camera, ChaseFollowsAtItsDistanceAndKeepsClearOfASpinningCar) {
  CameraRig rig;
  CameraSubject s{{0, 0, 0.5f}, Eigen::Quaternionf::Identity(), {30, 0, 0}};
  CameraPose p;
  for (int i = 0; i < 300; ++i) s.position += s.velocity / 60.0f, p = rig.update(1.0f / 60.0f, s, {});
  EXPECT_NEAR((s.position - p.eye).x(), 6.5f, 0.6f);  // within one frame of travel (0.5 m)
  EXPECT_NEAR(p.eye.z() - s.position.z(), 2.0f, 0.05f);
  float closest = 1e9f, yaw = 0.0f;
  s.velocity = {20, 0, 0};
  for (int i = 0; i < 180; ++i) {
    yaw += 3.0f / 60.0f;
    s.velocity.x() = std::max(0.0f, s.velocity.x() - 7.85f / 60.0f);
    s.position += s.velocity / 60.0f;
    s.orientation = Eigen::Quaternionf(Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()));
    p = rig.update(1.0f / 60.0f, s, {});
    closest = std::min(closest, (p.eye - s.position).head<2>().norm());
  }
  EXPECT_GE(closest, 4.5f - 1e-3f);
}

TEST(Sky, ModelNoonBluerBrighterThanSunsetAndSunriseRed) {
  const SkyParams p;
  const Eigen::Vector3f noon_sun = sun_direction(12.0f, p);
  EXPECT_NEAR(std::asin(noon_sun.z()) * 57.2958, 90.0 - 45.0 + 12.0, 0.01) << "noon elevation 90 - lat + dec";
  const Eigen::Vector3f low(std::cos(1.0f), std::sin(1.0f), 0.0f);
  const Eigen::Vector3f sunset_sun = Eigen::Vector3f(-0.99f, 0.0f, 0.03f).normalized();
  const Eigen::Vector3f zen(0, 0, 1);
  const Eigen::Vector3f a = sky_radiance(zen, noon_sun, p), b = sky_radiance(zen, sunset_sun, p);
  EXPECT_GT(a.sum(), 2 * b.sum());
  EXPECT_GT(a.z(), a.x());
  const Eigen::Vector3f h = sky_radiance(Eigen::Vector3f(-1, 0.1f, 0.02f).normalized(), sunset_sun, p);
  EXPECT_GT(h.x(), h.z()) << "towards the setting sun the horizon is red";
  const SkyState s = sky_state(18.5f, p);
  EXPECT_GT(s.sun_color.x(), 1.5f * s.sun_color.z()) << "the low sun is orange";
  (void)low;
}

TEST(RenderSettingsFile, UnknownKeyNamesFileAndLine) {
  const std::string path = ::testing::TempDir() + "bad_render.toml";
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("bloom = true\nblooom_strength = 2\n", f);
  std::fclose(f);
  try {
    load_render_settings(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":2:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("blooom_strength"), std::string::npos) << e.what();
  }
  const RenderSettings slow = load_render_settings(test::source_path("params/render/slow.toml"));
  EXPECT_EQ(slow.shadow_map_size, RenderSettings::slow_machine().shadow_map_size);
  const RenderSettings def = load_render_settings(test::source_path("params/render/default.toml"));
  EXPECT_TRUE(def.bloom && def.shadows && def.reflections && def.motion_blur);
}

// A shader file that is there but broken (a typo in the GLSL): RenderError naming the file, with the driver's
// compile log (the line of the error), not a crash or a black window.
TEST(Shaders, BrokenShaderFileIsAClearErrorWithTheCompileLog) {
  WindowOptions wo;
  wo.width = 64, wo.height = 64, wo.offscreen = true, wo.vsync = false;
  Window w(wo);
  const std::string dir = test::temp_dir("broken_shader");
  for (const char* f : {"mesh.vert", "mesh.frag"})
    std::filesystem::copy_file(test::source_path("shaders/") + f, dir + "/" + f,
                               std::filesystem::copy_options::overwrite_existing);
  {
    std::ofstream out(dir + "/mesh.frag", std::ios::app);
    out << "\nvoid broken() { this is not glsl; }\n";
  }
  try {
    Shader s(dir, "mesh.vert", "mesh.frag");
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(dir + "/mesh.frag: shader compile failed"), std::string::npos) << m;
    EXPECT_GT(m.size(), (dir + "/mesh.frag: shader compile failed:\n").size() + 5) << "no compile log: " << m;
  }
}

TEST(Shaders, MissingShaderFileIsAClearError) {
  // Needs a context: uses the offscreen window on its own.
  WindowOptions wo;
  wo.width = 64, wo.height = 64, wo.offscreen = true, wo.vsync = false;
  Window w(wo);
  try {
    Shader s("/nonexistent", "mesh.vert", "mesh.frag");
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/mesh.vert: cannot open shader file"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace apex
