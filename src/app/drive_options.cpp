#include "app/drive_options.h"

#include <CLI/CLI.hpp>

namespace apex {

void add_drive_options(CLI::App& cmd, DriveOptions& o) {
  o.sim.add_to(cmd);
  o.track.add_to(cmd);
  cmd.add_option("--settings", o.settings, "render settings TOML (default params/render/default.toml)");
  cmd.add_flag("--slow", o.slow, "the slow-machine preset (software rendering)");
  cmd.add_flag("--offscreen", o.offscreen, "no window: SDL offscreen driver (EGL); needs --frames");
  cmd.add_option("--frames", o.frames, "render this many frames, then exit")->check(CLI::Range(1, 1000000));
  cmd.add_option("--screenshot", o.screenshot_dir, "folder for PNGs (the last frame, and F12 presses)");
  cmd.add_option("--every", o.every, "also write every K-th frame")->check(CLI::Range(1, 1000000));
  cmd.add_option("--width", o.width, "window width [px]")->capture_default_str()->check(CLI::Range(64, 16384));
  cmd.add_option("--height", o.height, "window height [px]")->capture_default_str()->check(CLI::Range(64, 16384));
  cmd.add_flag("--fullscreen", o.fullscreen, "start fullscreen (F11 toggles)");
  cmd.add_flag("--no-vsync", o.no_vsync, "do not wait for the display's refresh");
  cmd.add_option("--time", o.time_of_day, "time of day [h], 0..24")->check(CLI::Range(0.0, 24.0));
  cmd.add_option("--day-speed", o.day_speed, "day-night cycle speed [h per s of real time]")
      ->check(CLI::Range(-3600.0, 3600.0));
  cmd.add_option("--camera", o.camera, "chase, bumper, orbit, free or trackside")->capture_default_str();
  cmd.add_option("--throttle", o.throttle, "constant throttle 0..1 (offscreen runs)")->check(CLI::Range(0.0, 1.0));
  cmd.add_option("--opponents", o.opponents, "race N AI cars from a standing start (you start at the back)")
      ->capture_default_str()->check(CLI::Range(0, 39));
  cmd.add_option("--opponent-car", o.opponent_cars,
                  "with --opponents: car file(s) for the opponents, taken in turn (repeat it, or separate with commas; "
                  "default --car)")
      ->delimiter(',');
  cmd.add_option("--laps", o.laps, "with --opponents: race distance in laps")->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd.add_option("--steer-deg", o.steer_deg, "constant road-wheel steer [deg] added (offscreen runs)")
      ->check(CLI::Range(-90.0, 90.0));
  cmd.add_option("--speed-kmh", o.speed_kmh, "start rolling at this speed [km/h] in 3rd gear")
      ->check(CLI::Range(0.0, 500.0));  // below the watchdog's runaway speed (540 km/h)
  cmd.add_option("--keys", o.keys, "keyboard bindings (default params/input/keyboard.toml)");
  cmd.add_option("--wheel", o.wheel, "wheel mapping (default params/input/wheel.toml; used when the device is plugged in)");
  cmd.add_flag("!--no-hud", o.hud, "no speedometer and tachometer (F2 toggles)");
  cmd.add_flag("!--no-mirror", o.mirror, "no rear-view mirror (M toggles)");
  cmd.add_flag("--mph", o.mph, "speedometer in mph");
  cmd.add_flag("--telemetry-overlay", o.telemetry, "start with the telemetry overlay open (F1 toggles)");
  cmd.add_flag("--bench", o.bench, "glFinish each frame and print the mean frame time");
  cmd.add_option("--record", o.record, "replay file (default: a new one in $XDG_DATA_HOME/apex/replays)");
  cmd.add_flag("--no-record", o.no_record, "no replay of this drive");
  CLI::Option* replay =
      cmd.add_option("--replay", o.replay, "play this replay back (its track and cars) instead of driving");
  cmd.add_option("--replay-car", o.replay_car, "with --replay: the car the camera follows (0 = the first)")
      ->capture_default_str();
  o.playback.add_to(cmd, replay);
  o.session.add_to(cmd, "the lap panel (default practice, race with --opponents)");
  o.live.add_to(cmd, false);
  o.database.add_to(cmd);
}

}  // namespace apex
