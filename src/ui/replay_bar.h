// The replay bar of apex drive --replay: a panel at the top left of the frame with the playback's time and
// duration, its speed (or PAUSED), a progress line, the followed car's lap and name, and the camera.
#pragma once
#include <string>

namespace apex {

struct ReplayBarInfo {
  double time = 0.0;      ///< [s] of the recording now
  double start = 0.0;     ///< [s] its first keyframe
  double end = 0.0;       ///< [s] its end
  double speed = 1.0;     ///< [-] multiple of real time
  bool paused = false;
  bool at_end = false;
  int lap = 0;            ///< the followed car's lap under way; 0 before its first crossing
  int laps = 0;           ///< the laps it starts in the recording
  int race_laps = 0;      ///< a race's distance in laps (0: not a race): a lap past it is the in-lap after the flag
  std::string car;        ///< the followed car's name
  int car_index = 0, cars = 1;
  std::string camera;     ///< the camera's name
};

/// "1:23.4" for a time [s].
std::string format_replay_time(double seconds);
/// "1/4x", "1x", "2x".
std::string format_replay_speed(double speed);
/// The bar's lap: "out-lap" before the first crossing; in a race "lap N/RACE_LAPS", then "in-lap" after the flag;
/// otherwise "lap N/LAPS" of the laps the recording starts.
std::string format_replay_lap(int lap, int laps, int race_laps);
/// The bar over a w x h [px] frame.
void draw_replay_bar(const ReplayBarInfo& info, float w, float h);

}  // namespace apex
