// The driving window's small helpers (apex drive, app/cmd_drive.cpp): the camera by name, the race rows of the HUD,
// screenshot names, the keyboard's SDL keycodes, the effect toggles and the slow preset's quality.
#pragma once
#include <SDL.h>

#include <array>
#include <string>
#include <vector>

#include "io/keyboard_loader.h"
#include "render/camera.h"
#include "render/settings.h"
#include "sim/race.h"
#include "track/track.h"
#include "sim/race_gaps.h"
#include "ui/hud.h"

namespace apex {

/// --camera NAME: chase, bumper, orbit, free or trackside (InputError otherwise).
CameraRig::Mode camera_mode(const std::string& name);
/// The line the trackside cameras stand along: the track's 3D centreline, else the ground's path at the spawn's
/// height; empty (no trackside camera) when neither has three points.
std::vector<Eigen::Vector3f> trackside_line(const Track& track, const GroundMesh& ground);
/// Position, laps and the gaps to the cars just ahead and behind for the HUD: how long ago the car ahead was where
/// the driver is, and the driver where the car behind is (`gaps`, updated here each call with every car's
/// distance). Side by side (within a car's length) the gap is 0.
void race_hud(const Race& race, CarId me, int laps, RaceGaps& gaps, HudInfo& hi);
/// DIR/apex_YYYYmmdd_HHMMSS_N.png
std::string timestamp_name(const std::string& dir, int n);
/// SDL keycodes per action from keyboard.toml; an unknown name is an error at its line.
std::array<std::vector<SDL_Keycode>, kNumKeyActions> resolve_keys(const KeyBindings& b);

/// The number keys that toggle effects.
struct Toggle {
  SDL_Keycode key;
  bool RenderSettings::*flag;
  const char* name;
};
inline constexpr Toggle kToggles[] = {{SDLK_1, &RenderSettings::shadows, "shadows"},
                                      {SDLK_2, &RenderSettings::normal_mapping, "normal mapping"},
                                      {SDLK_3, &RenderSettings::reflections, "reflections"},
                                      {SDLK_4, &RenderSettings::bloom, "bloom"},
                                      {SDLK_5, &RenderSettings::motion_blur, "motion blur"},
                                      {SDLK_6, &RenderSettings::sky_scattering, "sky scattering"},
                                      {SDLK_7, &RenderSettings::headlights, "headlights"},
                                      {SDLK_m, &RenderSettings::mirror, "mirror"}};

/// The slow preset's quality keys over `rs` (the effects stay as they are).
void apply_slow_quality(RenderSettings& rs);
/// The GL renderer string names a software rasterizer (llvmpipe, ...).
bool software_renderer(const std::string& gl_renderer);

}  // namespace apex
