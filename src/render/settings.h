// Renderer settings: every effect can be switched off here (and by key while driving); a preset for slow
// machines. Loaded from TOML (params/render/*.toml) with the strict reader: unknown keys are errors.
#pragma once
#include <string>

namespace apex {

enum class ToneMapper { kAces, kReinhard };

struct RenderSettings {
  bool vsync = true;
  bool shadows = true;
  int shadow_map_size = 2048;        ///< [px]
  float shadow_extent = 70.0f;       ///< [m] half-size of the sun's shadow box around the camera's focus
  bool normal_mapping = true;
  bool reflections = true;           ///< dynamic cube map from the car for paint and glass
  int reflection_size = 128;         ///< [px] cube face
  int reflection_interval = 2;       ///< [frames] between cube-map updates (faces all at once)
  bool bloom = true;
  float bloom_threshold = 1.2f;      ///< [-] luminance above which light blooms (after exposure)
  float bloom_strength = 0.12f;      ///< [-]
  int bloom_passes = 3;              ///< separable Gaussian passes at half resolution
  bool motion_blur = true;
  float motion_blur_strength = 1.0f; ///< [-] fraction of the frame's motion that is smeared (shutter)
  int motion_blur_samples = 10;
  ToneMapper tone_mapper = ToneMapper::kAces;
  float exposure = 1.0f;             ///< [-] multiplies the HDR image before tone mapping
  bool auto_exposure = true;         ///< eye adaptation to the sky's brightness (up to 6x at night)
  bool sky_scattering = true;        ///< O'Neil sky; off: a flat gradient
  int sky_samples = 5;               ///< integration samples along each view ray
  float time_of_day = 14.0f;         ///< [h] local solar time
  float day_speed = 0.0f;            ///< [sim hours per real second]; 0 = time stands still
  bool headlights = true;            ///< at night (sun below 4 deg)
  float fov_deg = 60.0f;             ///< vertical field of view
  bool mirror = true;                ///< rear-view mirror in the HUD (drawn only while the HUD is shown)
  float mirror_width = 0.3f;         ///< [-] mirror width as a fraction of the window width (3:1 aspect)
  float mirror_fov_deg = 15.0f;      ///< vertical field of view of the mirror (about 43 deg across)
  float render_scale = 1.0f;         ///< scene resolution relative to the window
  int anisotropy = 8;                ///< texture anisotropic filtering (1 = off: trilinear with a sharpening
                                     ///< LOD bias; llvmpipe pays ~5x frame time for 8)
  float terrain_detail_distance = 120.0f;  ///< [m] a height-map terrain is drawn at full detail this near, one
                                          ///< level coarser each time the distance doubles (render/terrain_lod.h)
  float terrain_view_distance = 3000.0f;   ///< [m] terrain chunks farther than this are not drawn

  /// The preset for slow machines (software rendering): small shadow map, reflections every 8 frames at 64 px,
  /// bloom with one pass, fewer sky and blur samples, 75 % resolution, no anisotropic filtering, terrain detail
  /// halved.
  static RenderSettings slow_machine();
};

/// Reads a settings file over `base` (keys not in the file keep base's values); `preset = "slow"` at the top
/// starts from slow_machine(). Throws InputError "file:line: key: message".
RenderSettings load_render_settings(const std::string& path, const RenderSettings& base = {});

}  // namespace apex
