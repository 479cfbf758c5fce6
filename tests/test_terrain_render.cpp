// The hill climb's terrain in real frames (SDL offscreen, EGL + llvmpipe): drawn, splatted, and coarser far away.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "assets/mesh_import.h"
#include "assets/track_loader.h"
#include "platform/window.h"
#include "render/renderer.h"
#include "support.h"

namespace apex {
namespace {

TEST(TerrainRender, DrawnSplattedAndCoarserFarAway) {
  // Seen from the road's start the terrain covers the lower part of the frame beside the road in the grass layer's
  // green (splatting: flat, mid-height ground is grass), with the triangles of its levels, far fewer than every
  // sample's; from 1.2 km above, the whole map in view is drawn at coarse levels: under a tenth of its 1.18
  // million full-detail triangles.
  constexpr int kW = 256, kH = 144;
  WindowOptions wo;
  wo.width = kW, wo.height = kH, wo.offscreen = true, wo.vsync = false;
  Window window(wo);
  TrackLoadOptions to;
  to.render_data = true;
  to.surfaces_file = test::source_path("params/surfaces.toml");
  const LoadedTrack hc = load_track(test::source_path("tracks/hill_climb/hill_climb.toml"), to);
  ASSERT_TRUE(hc.track.ground.terrain);
  const Terrain& t = *hc.track.ground.terrain;
  const size_t full = 2u * (t.columns - 1) * (t.rows - 1);
  RenderSettings rs;
  rs.anisotropy = 1;
  rs.reflections = rs.mirror = rs.motion_blur = false;
  Renderer r(rs, test::source_path("shaders"), hc.mesh, import_mesh(test::source_path("models/apex_car/apex_car.gltf")),
             import_mesh(test::source_path("models/apex_car/wheel.gltf")), CarModelPlacement{});
  r.set_terrain(t);
  FrameView v;
  v.car.position = Eigen::Vector3f(0, 0, -500);  // out of sight
  v.time_of_day = 12.0f;
  const Vec3 p = hc.track.ground.spawn_position;
  const float h = static_cast<float>(hc.track.ground.spawn_heading);
  v.camera.eye = p.cast<float>() + Eigen::Vector3f(0, 0, 3.0f);
  v.camera.target = v.camera.eye + Eigen::Vector3f(std::cos(h), std::sin(h), -0.25f);
  r.render(v, kW, kH);
  const std::vector<uint8_t> px = window.read_back();  // RGBA, top row first
  window.swap();
  int green = 0;
  for (int y = kH / 2; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const uint8_t* q = &px[(static_cast<size_t>(y) * kW + x) * 4];
      green += q[1] > 1.15 * q[0] && q[1] > 1.15 * q[2];
    }
  const size_t near = r.stats().terrain_triangles;
  std::printf("terrain from the road: %zu triangles (shadow + scene), %.0f %% of the lower half grass-green\n", near,
              100.0 * green / (kW * kH / 2));
  EXPECT_GT(green, kW * kH / 2 / 10);
  EXPECT_GT(near, 10000u);
  EXPECT_LT(near, full);
  v.camera.eye = Eigen::Vector3f(0, 0, 1200);
  v.camera.target = Eigen::Vector3f(0, 0.01f, 0);
  r.render(v, kW, kH);
  window.swap();
  std::printf("terrain from above: %zu triangles of %zu\n", r.stats().terrain_triangles, full);
  EXPECT_GT(r.stats().terrain_triangles, 1000u);
  EXPECT_LT(r.stats().terrain_triangles, full / 10);
}

}  // namespace
}  // namespace apex
