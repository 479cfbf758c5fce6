// apex drive's command line: what the driving window is asked to do (the loop itself is app/cmd_drive.cpp).
#pragma once
#include <string>
#include <vector>

#include "app/drive_playback.h"
#include "app/lap_recorder.h"
#include "app/live_options.h"
#include "app/session_options.h"
#include "app/sim_options.h"
#include "app/track_options.h"

namespace CLI {
class App;
}

namespace apex {

/// apex drive's options, as parsed.
struct DriveOptions {
  SimOptions sim;
  TrackOptions track;
  std::string settings, screenshot_dir, camera = "chase", keys, wheel;
  bool offscreen = false, slow = false, no_vsync = false, fullscreen = false, bench = false, hud = true, mph = false;
  bool telemetry = false, mirror = true, no_record = false;
  std::string record;  ///< replay file; "" = a new one in the data directory
  std::string replay;  ///< play this replay back instead of driving
  int replay_car = 0;  ///< the car the camera follows in it
  PlaybackOptions playback;  ///< --from, --lap
  int frames = 0, every = 0, width = 1280, height = 720, opponents = 0, laps = 3;
  std::vector<std::string> opponent_cars;  ///< the opponents' car files, taken in turn (none: --car)
  double time_of_day = -1, day_speed = -1000, throttle = 0, speed_kmh = 0, steer_deg = 0;
  LiveOptions live;  ///< sends the driver's car
  DatabaseOptions database;  ///< the driver's laps
  SessionOptions session;  ///< practice alone, a race with --opponents, unless --session says otherwise
};

/// The options of `apex drive` on its subcommand, into `o`.
void add_drive_options(CLI::App& cmd, DriveOptions& o);

}  // namespace apex
