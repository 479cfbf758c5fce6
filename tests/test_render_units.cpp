// The renderer's pieces that need no GL: the cameras (chase, trackside), the sky model and the settings file.
// Every threshold says what it guards.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/error.h"
#include "render/camera.h"
#include "render/settings.h"
#include "render/sky.h"
#include "support.h"

namespace apex {
namespace {

// Contract: the live trackside camera is one near the car (within the cameras' spacing), stands outside the bend,
// keeps the car in the middle of the frame (its CG within 2 deg of the view axis), and zooms so the car keeps its
// size: the height framed at the car is TracksideCameras::kFramedHeight within 1 % wherever the zoom is not at a
// limit. Going round, the live camera moves on one camera at a time, forward only (no flicker between two).
TEST(Camera, TracksideCameraNearTheCarLooksAtItAtASteadySize) {
  constexpr float kRadius = 150.0f, kSpacing = 120.0f;
  std::vector<Eigen::Vector3f> line;
  for (int i = 0; i <= 472; ++i) {  // anticlockwise, 2 m apart, closed
    const float a = 2.0f * 3.14159265f * static_cast<float>(i) / 472.0f;
    line.emplace_back(kRadius * std::cos(a), kRadius * std::sin(a), 1.0f);
  }
  TracksideCameras cams(line, kSpacing, 14.0f, 5.0f);
  ASSERT_EQ(cams.positions().size(), 8u) << "942 m of line at 120 m, the first 60 m in";
  for (const Eigen::Vector3f& c : cams.positions()) {
    EXPECT_NEAR(c.head<2>().norm(), kRadius + 14.0f, 0.5f) << "outside the (left-hand) bend";
    EXPECT_NEAR(c.z(), 6.0f, 1e-4f);
  }
  CameraRig rig;
  rig.set_trackside(&cams);
  rig.set_mode(CameraRig::Mode::kTrackside);
  EXPECT_STREQ(rig.mode_name(), "trackside");
  const float v = 40.0f, dt = 1.0f / 60.0f;
  int switches = 0, last = -1, zoomed = 0;
  for (int f = 0; f * v * dt < 2.0f * 3.14159265f * kRadius; ++f) {
    const float a = f * v * dt / kRadius;
    CameraSubject s;
    s.position = Eigen::Vector3f(kRadius * std::cos(a), kRadius * std::sin(a), 1.5f);
    s.velocity = v * Eigen::Vector3f(-std::sin(a), std::cos(a), 0.0f);
    s.orientation = Eigen::Quaternionf(Eigen::AngleAxisf(a + 1.5707963f, Eigen::Vector3f::UnitZ()));
    const CameraPose p = rig.update(dt, s, {});
    const Eigen::Vector3f to_car = s.position - p.eye;
    const float d = to_car.norm();
    ASSERT_LT(d, kSpacing) << "frame " << f << ": the live camera is near the car";
    const float off = std::acos(std::clamp(to_car.normalized().dot((p.target - p.eye).normalized()), -1.0f, 1.0f));
    EXPECT_LT(off * 57.29578f, 2.0f) << "frame " << f << ": looking at the car";
    if (p.fov_deg > TracksideCameras::kMinFov + 1e-3f && p.fov_deg < TracksideCameras::kMaxFov - 1e-3f) {
      const float framed = 2.0f * (p.target - p.eye).norm() * std::tan(0.5f * p.fov_deg / 57.29578f);
      EXPECT_NEAR(framed, TracksideCameras::kFramedHeight, 0.01f * TracksideCameras::kFramedHeight) << "frame " << f;
      ++zoomed;
    }
    if (cams.live() != last) {
      if (last >= 0) {
        EXPECT_EQ(cams.live(), (last + 1) % 8) << "frame " << f << ": on to the next camera";
        ++switches;
      }
      last = cams.live();
    }
  }
  EXPECT_GE(switches, 7) << "every camera in turn over a lap";
  EXPECT_LE(switches, 8);
  EXPECT_GT(zoomed, 100) << "the zoom held the size over most of the lap";
}

// Contract: a camera stands `height` above the line or above the ground beside it, whichever is higher: on a
// hillside rising 0.5 m per metre away from a level road (a road cut into a hill), 14 m out it stands 5 m above
// the ground there, not 7 m inside it; where the ground is lower than the road, or there is none, at the road's
// height plus 5 m.
TEST(Camera, TracksideCamerasStandAboveAHillsideBesideTheRoad) {
  std::vector<Eigen::Vector3f> line;
  for (int i = 0; i <= 200; ++i) line.emplace_back(2.0f * static_cast<float>(i), 0.0f, 10.0f);  // east, straight
  // Left of travel (+y) a hillside rising from the road's edge; to the right none (NaN).
  const auto hill = [](float, float y, float z) {
    const float h = 10.0f + 0.5f * std::max(y, 0.0f);
    return y >= 0.0f && h <= z ? h : std::nanf("");
  };
  const TracksideCameras on_hill(line, 120.0f, 14.0f, 5.0f, hill);
  ASSERT_FALSE(on_hill.empty());
  for (const Eigen::Vector3f& c : on_hill.positions()) {
    EXPECT_NEAR(c.y(), 14.0f, 1e-4f) << "the left on a straight";
    EXPECT_NEAR(c.z(), 10.0f + 7.0f + 5.0f, 1e-4f) << "5 m above the hillside, not inside it";
  }
  const auto none = [](float, float, float) { return std::nanf(""); };
  const auto low = [](float, float, float) { return 4.0f; };  // a valley floor below the road
  for (const TracksideCameras& cams : {TracksideCameras(line, 120.0f, 14.0f, 5.0f, none),
                                       TracksideCameras(line, 120.0f, 14.0f, 5.0f, low)})
    for (const Eigen::Vector3f& c : cams.positions()) EXPECT_NEAR(c.z(), 15.0f, 1e-4f);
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

}  // namespace
}  // namespace apex
