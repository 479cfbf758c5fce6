#include "app/drive_support.h"

#include <algorithm>
#include <ctime>

#include "core/error.h"

namespace apex {

CameraRig::Mode camera_mode(const std::string& name) {
  if (name == "chase") return CameraRig::Mode::kChase;
  if (name == "bumper") return CameraRig::Mode::kBumper;
  if (name == "orbit") return CameraRig::Mode::kOrbit;
  if (name == "free") return CameraRig::Mode::kFree;
  if (name == "trackside") return CameraRig::Mode::kTrackside;
  throw InputError(Error{"", 0, "--camera", "expected chase, bumper, orbit, free or trackside, got \"" + name + "\""});
}

std::vector<Eigen::Vector3f> trackside_line(const Track& track, const GroundMesh& ground) {
  std::vector<Eigen::Vector3f> line;
  if (track.centerline.size() >= 3) {
    for (const Vec3& p : track.centerline) line.push_back(p.cast<float>());
  } else if (ground.path.size() >= 3) {
    for (const Vec2& p : ground.path) line.emplace_back(p.x(), p.y(), ground.spawn_position.z());
  }
  return line;
}

void race_hud(const Race& race, CarId me, int laps, RaceGaps& gaps, HudInfo& hi) {
  const std::vector<RaceStanding> st = race.standings();
  std::vector<double> distance(st.size(), 0.0);
  for (const RaceStanding& s : st) distance.at(static_cast<size_t>(s.car)) = s.distance;
  gaps.update(race.race_time(), distance);
  const auto it = std::find_if(st.begin(), st.end(), [me](const RaceStanding& s) { return s.car == me; });
  const size_t i = static_cast<size_t>(it - st.begin());
  hi.race_cars = static_cast<int>(st.size());
  hi.race_position = it->position;
  hi.race_laps = laps;
  // [s] how long ago `from` was at distance d; within a car's length, side by side: 0. Before a car has been
  // anywhere (the grid), the distance over 10 m/s.
  constexpr double kAlongside = 5.0;  // [m]
  const auto gap = [&](const RaceStanding& ahead, const RaceStanding& behind) {
    const double d = ahead.distance - behind.distance;
    if (d < kAlongside) return 0.0;
    return gaps.since(ahead.car, behind.distance).value_or(d / 10.0);
  };
  hi.gap_ahead = i > 0 ? gap(st[i - 1], *it) : -1.0;
  hi.gap_behind = i + 1 < st.size() ? gap(*it, st[i + 1]) : -1.0;
  hi.race_over = race.over();
}

std::string timestamp_name(const std::string& dir, int n) {
  char b[64];
  const std::time_t t = std::time(nullptr);
  std::strftime(b, sizeof b, "apex_%Y%m%d_%H%M%S", std::localtime(&t));
  return dir + "/" + b + "_" + std::to_string(n) + ".png";
}

// SDL keycodes per action from keyboard.toml; an unknown name is an error at its line.
std::array<std::vector<SDL_Keycode>, kNumKeyActions> resolve_keys(const KeyBindings& b) {
  std::array<std::vector<SDL_Keycode>, kNumKeyActions> out;
  for (int a = 0; a < kNumKeyActions; ++a)
    for (size_t i = 0; i < b.keys[a].size(); ++i) {
      const SDL_Keycode k = SDL_GetKeyFromName(b.keys[a][i].c_str());
      if (k == SDLK_UNKNOWN) {
        throw InputError(Error{b.file, b.lines[a][i], std::string("keys.") + kKeyActionNames[a],
                               "unknown key name \"" + b.keys[a][i] + "\" (SDL key names: \"Up\", \"Space\", \"A\", ...)"});
      }
      out[a].push_back(k);
    }
  return out;
}

// The slow preset's quality keys over `rs` (the effects stay as they are).
void apply_slow_quality(RenderSettings& rs) {
  const RenderSettings s = RenderSettings::slow_machine();
  rs.shadow_map_size = s.shadow_map_size, rs.reflection_size = s.reflection_size;
  rs.reflection_interval = s.reflection_interval, rs.bloom_passes = s.bloom_passes;
  rs.motion_blur_samples = s.motion_blur_samples, rs.sky_samples = s.sky_samples, rs.render_scale = s.render_scale;
  rs.shadow_extent = s.shadow_extent, rs.anisotropy = s.anisotropy;  // llvmpipe pays 15-60x for anisotropic filtering
  rs.terrain_detail_distance = s.terrain_detail_distance;
}

bool software_renderer(const std::string& gl_renderer) {
  for (const char* sw : {"llvmpipe", "softpipe", "Software Rasterizer", "SWR"})
    if (gl_renderer.find(sw) != std::string::npos) return true;
  return false;
}

}  // namespace apex
