// apex drive --replay FILE: the recording played back in the window. Reads the file (and checks --replay-car,
// --from, --lap before the window opens), builds its world on the loaded track, and drives a ReplayPlayer
// (sim/replay_player.h) from the window's keys: pause, slow motion, jumps of 5 s and 30 s, the start of the
// followed car's previous or next lap, another car to follow. The replay bar at the bottom of the frame says where
// the playback is (ui/replay_bar.h). The keys are bindable (params/input/keyboard.toml, docs/input.md).
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/track_options.h"
#include "io/replay_codec.h"
#include "sim/replay_player.h"
#include "track/track.h"

namespace CLI {
class App;
class Option;
}

namespace apex {

struct PlaybackOptions {
  double from = -1.0;  ///< --from [s]: start there; < 0: the start
  int lap = 0;         ///< --lap N: start at the followed car's lap N; 0: not given

  /// --from and --lap, each needing `replay` (--replay FILE).
  void add_to(CLI::App& cmd, CLI::Option* replay);
};

class DrivePlayback {
 public:
  /// Reads `file`. Throws InputError (exit 2) for a file that cannot be used, one without a keyframe, or a car
  /// `car` it does not have.
  DrivePlayback(const std::string& file, int car, const PlaybackOptions& options);

  const ReplayData& data() const { return read_.data; }
  const std::string& car_file() const;          ///< the followed car's file
  TrackOptions track_options() const;           ///< the recording's track (replay_track_options)
  /// Builds the recording's world on the loaded track, finds the followed car's laps at the start/finish gate,
  /// and goes to --from or --lap. Throws InputError for a --from past the end or a --lap the car does not have.
  void start(std::shared_ptr<const GroundMesh> ground, std::unique_ptr<GroundIndex> index, const Track& track);

  World& world() { return *world_; }
  ReplayPlayer& player() { return *player_; }
  CarId followed() const { return car_; }

  /// One frame of frame_dt [s] of real time: the world steps as the speed allows, `after_step` after each step.
  void advance(double frame_dt, const std::function<void()>& after_step);
  /// A key press, `is(action)` telling whether it is bound to a KeyAction: true when it was a replay key that
  /// seeks or changes the followed car (the caller starts its interpolation and camera afresh).
  bool key(const std::function<bool(int)>& is);
  /// The replay bar over a w x h frame [px], with the camera's name.
  void draw_bar(const char* camera, float w, float h) const;
  /// [-] how fast the recorded world moves against real time now: the speed, 0 paused or at the end (what scales
  /// the followed car's velocity for the chase camera, which leads the car by it).
  double motion_scale() const { return player_->paused() || player_->at_end() ? 0.0 : player_->speed(); }
  /// The lap of the followed car under way now (1, 2, ...; 0 before its first crossing).
  int lap() const;

 private:
  void seek(double t);
  void follow(int step);
  double lap_start(int lap) const;  ///< [s] where a seek to the start of lap 1, 2, ... goes
  std::string file_;
  PlaybackOptions options_;
  ReplayRead read_;
  CarId car_ = 0;
  std::unique_ptr<World> world_;
  std::unique_ptr<ReplayPlayer> player_;
  Gate gate_;
  bool have_gate_ = false;
  std::vector<double> lap_starts_;  ///< of the followed car
  bool end_said_ = false;
};

}  // namespace apex
