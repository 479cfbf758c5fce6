#include "render/settings.h"

#include "io/toml_reader.h"

namespace apex {

RenderSettings RenderSettings::slow_machine() {
  RenderSettings s;
  s.shadow_map_size = 1024;
  s.shadow_extent = 50.0f;
  s.reflection_size = 64;
  s.reflection_interval = 8;
  s.bloom_passes = 1;
  s.motion_blur_samples = 6;
  s.sky_samples = 3;
  s.render_scale = 0.75f;
  s.anisotropy = 1;
  s.terrain_detail_distance = 60.0f;
  return s;
}

RenderSettings load_render_settings(const std::string& path, const RenderSettings& base) {
  const TomlTable t = TomlTable::load(path);
  RenderSettings s = base;
  if (auto p = t.optional_string_enum("preset", {"default", "slow"})) s = *p == "slow" ? RenderSettings::slow_machine() : RenderSettings{};
  auto b = [&](const char* k, bool& v) {
    if (auto o = t.optional_boolean(k)) v = *o;
  };
  auto f = [&](const char* k, float& v, Range r) {
    if (auto o = t.optional_number(k, r)) v = static_cast<float>(*o);
  };
  auto i = [&](const char* k, int& v, Range r) {
    if (auto o = t.optional_number(k, r)) v = static_cast<int>(*o);
  };
  b("vsync", s.vsync);
  b("shadows", s.shadows);
  i("shadow_map_size_px", s.shadow_map_size, Range::closed(256, 8192));
  f("shadow_extent_m", s.shadow_extent, Range::closed(5, 1000));
  b("normal_mapping", s.normal_mapping);
  b("reflections", s.reflections);
  i("reflection_size_px", s.reflection_size, Range::closed(16, 1024));
  i("reflection_interval_frames", s.reflection_interval, Range::closed(1, 1000));
  b("bloom", s.bloom);
  f("bloom_threshold", s.bloom_threshold, Range::at_least(0));
  f("bloom_strength", s.bloom_strength, Range::closed(0, 10));
  i("bloom_passes", s.bloom_passes, Range::closed(1, 16));
  b("motion_blur", s.motion_blur);
  f("motion_blur_strength", s.motion_blur_strength, Range::closed(0, 4));
  i("motion_blur_samples", s.motion_blur_samples, Range::closed(2, 64));
  if (auto o = t.optional_string_enum("tone_mapper", {"aces", "reinhard"}))
    s.tone_mapper = *o == "aces" ? ToneMapper::kAces : ToneMapper::kReinhard;
  f("exposure", s.exposure, Range::greater_than(0));
  b("auto_exposure", s.auto_exposure);
  b("sky_scattering", s.sky_scattering);
  i("sky_samples", s.sky_samples, Range::closed(1, 32));
  f("time_of_day_h", s.time_of_day, Range::closed(0, 24));
  f("day_speed_h_per_s", s.day_speed, Range::closed(-1000, 1000));
  b("headlights", s.headlights);
  f("fov_deg", s.fov_deg, Range::closed(10, 150));
  b("mirror", s.mirror);
  f("mirror_width", s.mirror_width, Range::closed(0.1, 0.8));
  f("mirror_fov_deg", s.mirror_fov_deg, Range::closed(5, 60));
  f("render_scale", s.render_scale, Range::closed(0.25, 2));
  i("anisotropy", s.anisotropy, Range::closed(1, 16));
  f("terrain_detail_distance_m", s.terrain_detail_distance, Range::closed(10, 2000));
  f("terrain_view_distance_m", s.terrain_view_distance, Range::closed(100, 4000));  // the far plane: 4 km
  t.finish();
  return s;
}

}  // namespace apex
