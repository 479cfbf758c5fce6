// Watching a recording: a ReplayPlayback with a clock. Real time goes in, scaled by the chosen speed (slow motion
// 1/8 .. 2x) or held by pause; the recorded world steps as that replay time allows, so a frame of 1/60 s at 1/4
// speed advances it 1/240 s. Seeks go to a time or to the start of a car's lap (its crossings of the start/finish
// gate, found on the keyframes). Plain logic on the world: what `apex drive --replay` drives (app/drive_playback).
#pragma once
#include <functional>
#include <vector>

#include "sim/replay.h"
#include "track/track.h"

namespace apex {

/// The speeds a playback runs at, slowest first (multiples of real time).
inline constexpr double kReplaySpeeds[] = {0.125, 0.25, 0.5, 1.0, 2.0};
inline constexpr int kReplaySpeedCount = static_cast<int>(sizeof kReplaySpeeds / sizeof kReplaySpeeds[0]);
inline constexpr int kReplayRealTime = 3;  ///< index of 1x

/// [s] the time the recording reaches when played to its last recorded input: what a playback can show.
double replay_end_time(const ReplayData& data, double dt);

/// The times [s] car `car` starts each of its laps in the recording: its crossings of `start_finish` forward
/// (LapTimer on the chassis positions of the keyframes, the crossing interpolated between two of them), and the
/// start itself when the car stood on the grid just behind the line. Index 0 is lap 1.
std::vector<double> replay_lap_starts(const ReplayData& data, CarId car, const Gate& start_finish);
/// The lap (1, 2, ...) under way at time t [s] by those starts; 0 before the first.
int replay_lap_at(const std::vector<double>& lap_starts, double t);

class ReplayPlayer {
 public:
  /// `world` is built from data's header (replay_world_on); put into the first keyframe. Both must outlive it.
  ReplayPlayer(World& world, const ReplayData& data);

  /// Advances by frame_dt [s] of real time at speed(): steps while a whole step of replay time has accumulated,
  /// calling after_step() after each. Nothing while paused, and nothing (at_end() true) past the last input.
  /// Returns the steps taken.
  int advance(double frame_dt, const std::function<void()>& after_step = {});
  /// [0, 1) the fraction of the next step accumulated: the pose to draw between the last two steps.
  double alpha() const { return acc_ / world_.dt(); }

  /// Goes to time t [s], clamped to the recording (ReplayPlayback::seek: the keyframe at or before, then the inputs).
  void seek(double t);
  double time() const { return world_.time(); }          ///< [s] of the recorded world now
  double start_time() const { return start_; }           ///< [s] of the first keyframe
  double end_time() const { return end_; }               ///< [s] replay_end_time
  bool at_end() const { return at_end_; }

  bool paused() const { return paused_; }
  void toggle_pause() { paused_ = !paused_; }
  double speed() const { return kReplaySpeeds[speed_]; }  ///< [-] multiple of real time
  void slower() { speed_ = speed_ > 0 ? speed_ - 1 : 0; }
  void faster() { speed_ = speed_ + 1 < kReplaySpeedCount ? speed_ + 1 : speed_; }
  void set_speed_index(int i) { speed_ = i < 0 ? 0 : i >= kReplaySpeedCount ? kReplaySpeedCount - 1 : i; }

 private:
  World& world_;
  const ReplayData& data_;
  ReplayPlayback playback_;
  double start_ = 0.0, end_ = 0.0, acc_ = 0.0;
  int speed_ = kReplayRealTime;
  bool paused_ = false, at_end_ = false;
};

}  // namespace apex
