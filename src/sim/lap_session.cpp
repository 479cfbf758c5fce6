#include "sim/lap_session.h"

#include <algorithm>
#include <cstdio>

namespace apex {

std::string lap_line(const LapTime& lap, bool run) {
  char b[96];
  std::snprintf(b, sizeof b, "%s %d: %.3f s%s%s%s\n", run ? "run" : "lap", lap.number, lap.time,
                lap.valid ? "" : " (invalid: ",
                lap_invalid_name(lap.invalid), lap.valid ? "" : ")");
  return b;
}

LapSession::LapSession(const Gate& start_finish, std::vector<Gate> sectors, const SessionRules& rules,
                       const std::vector<Vec2>& path, const std::optional<Gate>& finish)
    : timer_(start_finish, std::move(sectors), finish), limits_(rules), distance_(start_finish, path) {}

void LapSession::start(const SimSnapshot& s, double grid_depth, double overlap) {
  grid_depth_ = grid_depth, overlap_ = overlap;
  timer_.start(s.time, s.chassis.position, grid_depth, overlap);
  begin(s);
}

void LapSession::start_race(const SimSnapshot& s, double covered) {
  timer_.start_race(s.time, s.chassis.position, covered);
  begin(s);
}

void LapSession::begin(const SimSnapshot& s) {
  prev_t_ = s.time;
  started_ = true;
  distance_.start(s.chassis.position.head<2>());
  trace_.begin_lap();
  if (timer_.timing()) trace_.record(distance_.distance(), 0.0);
}

std::optional<LapTime> LapSession::update(const SimSnapshot& s) {
  const double dt = started_ ? s.time - prev_t_ : 0.0;
  started_ = true;
  prev_t_ = s.time;
  const Vec2 p = s.chassis.position.head<2>();
  const bool was_timing = timer_.timing();
  const size_t laps_before = timer_.laps().size();
  const std::optional<LapTime> done = timer_.update(s.time, s.chassis.position);
  distance_.update(p);
  const bool lap_started = done || (!was_timing && timer_.timing());
  if (done) {
    // The ended lap's last sample is this step's (distance and time at the same instant, just past the line), so
    // the reference reaches the line; the new lap starts from the gate.
    const LapTime* best = timer_.best_lap();
    trace_.end_lap(distance_.distance(), s.time - (done->end - done->time), best && best->number == done->number);
    distance_.start(p);
  } else if (!was_timing && timer_.timing() && timer_.laps().size() == laps_before) {
    distance_.start(p);  // the first crossing after an out-lap (or a reset): timing starts
    trace_.begin_lap();
  }
  // The rules judge this step's contacts; a step that completed a lap counts for the new one.
  const bool was_off = limits_.off_track();
  const LapInvalid why = limits_.update(s, dt);
  if (why != LapInvalid::kNone) timer_.invalidate(why);
  // A lap begun off the track (the excursion reported in the lap before, still going on) is invalid too.
  if (lap_started && was_off && limits_.off_track()) timer_.invalidate(LapInvalid::kTrackLimits);
  delta_.reset();
  if (timer_.timing() && !timer_.before_line()) {
    const double into = timer_.current(s.time);
    trace_.record(distance_.distance(), into);
    delta_ = trace_.delta(distance_.distance(), into);
  } else if (timer_.timing()) {
    trace_.record(distance_.distance(), timer_.current(s.time));  // a standing start's lap 1, behind the line
  }
  return done;
}

void LapSession::relocate(const SimSnapshot& s) {
  timer_.relocate(s.time, s.chassis.position);
  limits_.reset();
  trace_.begin_lap();
  distance_.start(s.chassis.position.head<2>());
  delta_.reset();
  prev_t_ = s.time;
}

void LapSession::restart(const SimSnapshot& s) {
  relocate(s);
  timer_.start(s.time, s.chassis.position, grid_depth_, overlap_);
  if (timer_.timing()) trace_.record(distance_.distance(), 0.0);
}

std::vector<double> LapSession::best_sectors() const {
  std::vector<double> best(timer_.sector_count(), -1.0);
  for (const LapTime& l : timer_.laps()) {
    if (!l.valid || l.sectors.size() != best.size()) continue;
    for (size_t i = 0; i < best.size(); ++i)
      if (best[i] < 0.0 || l.sectors[i] < best[i]) best[i] = l.sectors[i];
  }
  return best;
}

SplitMark LapSession::mark(double time, size_t i, bool valid, const std::vector<double>& best) const {
  if (!valid) return SplitMark::kNotCounted;
  // A valid split is the personal best when no valid lap did that sector faster (the first lap's are all bests).
  return best[i] < 0.0 || time <= best[i] + 1e-9 ? SplitMark::kPersonalBest : SplitMark::kSlower;
}

std::vector<SectorSplit> LapSession::splits(double t) const {
  const std::vector<double> best = best_sectors();
  std::vector<SectorSplit> out(timer_.sector_count());
  const std::vector<LapTime>& laps = timer_.laps();
  if (!laps.empty() && t - laps.back().end < kSplitHold && timer_.current_sectors().empty()) {
    const LapTime& l = laps.back();
    for (size_t i = 0; i < out.size() && i < l.sectors.size(); ++i)
      out[i] = SectorSplit{l.sectors[i], mark(l.sectors[i], i, l.valid, best)};
    return out;
  }
  if (!timer_.timing()) return out;
  const std::vector<double>& cur = timer_.current_sectors();
  for (size_t i = 0; i < out.size() && i < cur.size(); ++i)
    out[i] = SectorSplit{cur[i], mark(cur[i], i, timer_.current_valid(), best)};
  return out;
}

}  // namespace apex
