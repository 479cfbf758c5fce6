#include "app/drive_playback.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>

#include "app/replay_setup.h"
#include "core/error.h"
#include "sim/keyboard_driver.h"
#include "sim/lap_timer.h"
#include "ui/replay_bar.h"

namespace apex {

void PlaybackOptions::add_to(CLI::App& cmd, CLI::Option* replay) {
  cmd.add_option("--from", from, "with --replay: start at this time [s] of the recording")
      ->check(CLI::Range(0.0, 1e9))->needs(replay);
  cmd.add_option("--lap", lap, "with --replay: start at the followed car's lap N (wins over --from)")
      ->check(CLI::Range(1, 100000))->needs(replay);
}

DrivePlayback::DrivePlayback(const std::string& file, int car, const PlaybackOptions& options)
    : file_(file), options_(options), read_(read_replay(file)), car_(car) {
  if (!read_.stopped.empty()) std::printf("apex drive: %s\n", read_.stopped.c_str());
  if (read_.data.keyframes.empty()) throw InputError(Error{file, 0, "--replay", "it holds no keyframe"});
  if (car < 0 || static_cast<size_t>(car) >= read_.data.header.cars.size())
    throw InputError(Error{file, 0, "--replay-car", "no car " + std::to_string(car) + " in the replay (it has " +
                                                        std::to_string(read_.data.header.cars.size()) + ")"});
}

const std::string& DrivePlayback::car_file() const { return read_.data.header.cars[static_cast<size_t>(car_)].car_file; }

TrackOptions DrivePlayback::track_options() const { return replay_track_options(read_.data.header); }

void DrivePlayback::start(std::shared_ptr<const GroundMesh> ground, std::unique_ptr<GroundIndex> index,
                          const Track& track) {
  have_gate_ = track.has_start_finish || (ground->path_closed && ground->path.size() >= 3);  // laps need a loop
  if (have_gate_) gate_ = start_finish_gate(track, *ground);
  world_ = replay_world_on(read_.data.header, ground, std::move(index));
  player_ = std::make_unique<ReplayPlayer>(*world_, read_.data);
  follow(0);
  const double end = player_->end_time();
  if (options_.from > end) {
    char b[128];
    std::snprintf(b, sizeof b, "%.3f s is past the recording's end at %.3f s", options_.from, end);
    throw InputError(Error{file_, 0, "--from", b});
  }
  if (options_.lap > 0) {
    if (options_.lap > static_cast<int>(lap_starts_.size()))
      throw InputError(Error{file_, 0, "--lap", "car " + std::to_string(car_) + " (" +
                                                    read_.data.header.cars[static_cast<size_t>(car_)].name +
                                                    ") starts " + std::to_string(lap_starts_.size()) +
                                                    " laps in the recording, not " + std::to_string(options_.lap)});
    seek(lap_start(options_.lap));
  } else if (options_.from >= 0.0) {
    seek(options_.from);
  }
  std::printf("apex drive: playing back %s (%.1f s, %zu cars) from %.1f s\n", file_.c_str(), end,
              read_.data.header.cars.size(), player_->time());
}

void DrivePlayback::follow(int step) {
  const int n = world_->car_count();
  car_ = static_cast<CarId>(((car_ + step) % n + n) % n);
  lap_starts_ = have_gate_ ? replay_lap_starts(read_.data, car_, gate_) : std::vector<double>{};
}

void DrivePlayback::seek(double t) {
  player_->seek(t);
  end_said_ = false;
}

void DrivePlayback::advance(double frame_dt, const std::function<void()>& after_step) {
  player_->advance(frame_dt, after_step);
  if (player_->at_end() && !end_said_) {
    std::printf("apex drive: the replay ends at %.3f s\n", player_->time());
    end_said_ = true;
  }
}

double DrivePlayback::lap_start(int lap) const {
  // A step past the crossing: a seek lands on the last step at or before a time, and the lap is under way after it.
  return lap_starts_[static_cast<size_t>(lap - 1)] + world_->dt();
}

int DrivePlayback::lap() const { return replay_lap_at(lap_starts_, player_->time()); }

bool DrivePlayback::key(const std::function<bool(int)>& is) {
  ReplayPlayer& p = *player_;
  if (is(kActReplayPause)) p.toggle_pause();
  if (is(kActReplaySlower)) p.slower();
  if (is(kActReplayFaster)) p.faster();
  const double now = p.time();
  std::optional<double> to;
  if (is(kActReplayBack)) to = now - 5.0;
  if (is(kActReplayForward)) to = now + 5.0;
  if (is(kActReplayBackLong)) to = now - 30.0;
  if (is(kActReplayForwardLong)) to = now + 30.0;
  if (is(kActReplayPreviousLap) || is(kActReplayNextLap)) {
    // Back: the start of the lap under way, or of the one before when that start is under 2 s ago (as a
    // player's previous-track key); on: the start of the next lap, if it has one.
    const int lap = replay_lap_at(lap_starts_, now);
    int target = is(kActReplayNextLap) ? lap + 1 : lap;
    if (is(kActReplayPreviousLap) && lap > 0 && now - lap_starts_[static_cast<size_t>(lap - 1)] < 2.0) --target;
    if (target >= 1 && target <= static_cast<int>(lap_starts_.size())) to = lap_start(target);
    else if (target < 1) to = p.start_time();
  }
  const bool other_car = is(kActReplayPreviousCar) || is(kActReplayNextCar);
  if (to) seek(std::max(*to, p.start_time()));
  else if (other_car) follow(is(kActReplayNextCar) ? 1 : -1);
  if (!to && !other_car) return false;
  std::printf("apex drive: replay at %.3f s (lap %d), following car %d (%s)\n", p.time(), lap(), car_,
              read_.data.header.cars[static_cast<size_t>(car_)].name.c_str());
  std::fflush(stdout);
  return true;
}

void DrivePlayback::draw_bar(const char* camera, float w, float h) const {
  ReplayBarInfo b;
  b.time = player_->time();
  b.start = player_->start_time();
  b.end = player_->end_time();
  b.speed = player_->speed();
  b.paused = player_->paused();
  b.at_end = player_->at_end();
  b.lap = lap();
  b.laps = static_cast<int>(lap_starts_.size());
  b.race_laps = read_.data.header.laps;  // 0 unless the recording is of a race
  b.car = read_.data.header.cars[static_cast<size_t>(car_)].name;
  b.car_index = car_;
  b.cars = world_->car_count();
  b.camera = camera;
  draw_replay_bar(b, w, h);
}

}  // namespace apex
