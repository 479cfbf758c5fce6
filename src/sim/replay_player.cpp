#include "sim/replay_player.h"

#include <algorithm>

#include "sim/lap_timer.h"

namespace apex {

double replay_end_time(const ReplayData& data, double dt) {
  if (data.keyframes.empty()) return 0.0;
  const WorldState& last = data.keyframes.back();
  const uint64_t steps = data.last_step();
  return steps > last.steps ? last.time + static_cast<double>(steps - last.steps) * dt : last.time;
}

std::vector<double> replay_lap_starts(const ReplayData& data, CarId car, const Gate& start_finish) {
  std::vector<double> starts;
  const size_t k = static_cast<size_t>(car);
  if (data.keyframes.empty() || k >= data.keyframes.front().cars.size()) return starts;
  const auto at = [&](const WorldState& w) {
    const auto& p = w.cars[k].body.bodies[0].position;
    return Vec3(p[0], p[1], p[2]);
  };
  LapTimer timer(start_finish);
  const WorldState& first = data.keyframes.front();
  timer.start(first.time, at(first));
  if (timer.timing()) starts.push_back(first.time);  // standing on the grid: lap 1 from the start
  for (size_t i = 1; i < data.keyframes.size(); ++i) {
    const bool was_timing = timer.timing();
    const double t = data.keyframes[i].time;
    const std::optional<LapTime> lap = timer.update(t, at(data.keyframes[i]));
    if (lap) starts.push_back(lap->end);
    else if (!was_timing && timer.timing()) starts.push_back(t - timer.current(t));  // the out-lap's crossing
  }
  return starts;
}

int replay_lap_at(const std::vector<double>& lap_starts, double t) {
  return static_cast<int>(std::upper_bound(lap_starts.begin(), lap_starts.end(), t) - lap_starts.begin());
}

ReplayPlayer::ReplayPlayer(World& world, const ReplayData& data)
    : world_(world), data_(data), playback_(world, data, 0) {
  start_ = data.keyframes.front().time;
  end_ = replay_end_time(data, world.dt());
}

int ReplayPlayer::advance(double frame_dt, const std::function<void()>& after_step) {
  if (paused_ || at_end_) return 0;
  acc_ += frame_dt * speed();
  const double dt = world_.dt();
  int n = 0;
  while (acc_ >= dt) {
    if (!playback_.step()) {
      at_end_ = true;
      acc_ = 0.0;
      break;
    }
    acc_ -= dt;
    ++n;
    if (after_step) after_step();
  }
  return n;
}

void ReplayPlayer::seek(double t) {
  playback_.seek(std::clamp(t, start_, end_));
  acc_ = 0.0;
  at_end_ = false;
}

}  // namespace apex
