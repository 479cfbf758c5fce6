#include "app/drive_ghost.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace apex {

DriveGhost::DriveGhost(LapRecorder* laps, int car) : laps_(laps) {
  if (!laps_ || car < 0) return;
  const std::optional<GhostRecord> g = laps_->ghost(car);
  if (!g) return;
  try {
    lap_.samples = decode_ghost(g->samples);
    lap_.lap_time = g->lap_time_s;
    lap_.sample_hz = g->sample_hz;
    lap_.valid = true;
    stored_ = true;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "apex: warning: the ghost of lap %lld is unreadable (%s): no ghost this session\n",
                 static_cast<long long>(g->lap_id), e.what());
    lap_ = GhostLap{};
  }
}

bool DriveGhost::after_step(const SimSnapshot& prev, const SimSnapshot& cur, const LapTimer& timer, int64_t lap_id) {
  // The driver's last crossing of the line: a lap's end, the first crossing after an out-lap (the timer's lap
  // start), or a standing start's crossing of the line just ahead of the grid (the timer skips it; within a step).
  const bool timing = timer.timing(), before = timer.before_line();
  if (!timing) start_.reset();
  else if (timer.laps().size() > laps_seen_) start_ = timer.laps().back().end;
  else if (!was_timing_ && !before) start_ = cur.time - timer.current(cur.time);
  else if (was_timing_ && was_before_line_ && !before) start_ = cur.time;
  laps_seen_ = timer.laps().size(), was_timing_ = timing, was_before_line_ = before;
  std::optional<GhostLap> done = recorder_.update(prev, cur, timer);
  if (!done || !done->valid || done->empty()) return false;  // an invalid lap never becomes the ghost
  if (has_ghost() && done->lap_time >= lap_.lap_time) return false;
  stored_ = laps_ && laps_->save_ghost(lap_id, done->sample_hz, encode_ghost(*done));
  lap_ = std::move(*done);
  return true;
}

std::optional<GhostSample> DriveGhost::at(double t) const {
  if (!has_ghost() || !start_) return std::nullopt;
  return lap_.at(t - *start_);
}

std::string DriveGhost::label() const {
  if (!has_ghost()) return "";
  char b[96];
  const double t = lap_.lap_time;
  std::snprintf(b, sizeof b, "ghost: %d:%06.3f (%s)", static_cast<int>(t / 60.0), std::fmod(t, 60.0),
                stored_ ? "best on this car and track" : "best of this session");
  return b;
}

}  // namespace apex
