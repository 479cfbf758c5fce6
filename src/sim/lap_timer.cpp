#include "sim/lap_timer.h"

#include <algorithm>
#include <cmath>

namespace apex {

LapTimer::LapTimer(const Gate& start_finish, std::vector<Gate> sectors, const std::optional<Gate>& finish)
    : finish_(line(start_finish)) {
  if (finish) end_ = line(*finish);
  for (const Gate& g : sectors) sectors_.push_back(line(g));
}

LapTimer::Line LapTimer::line(const Gate& g) {
  Line l{g.left.head<2>(), g.right.head<2>(), Vec2(0, 0)};
  const Vec2 d = l.b - l.a;  // left to right; travel is this turned a quarter counter-clockwise
  l.fwd = d.norm() > 0.0 ? Vec2(-d.y(), d.x()).normalized() : Vec2(1, 0);
  return l;
}

int LapTimer::crossing(const Line& l, const Vec2& p0, const Vec2& p1, double& u) {
  const double d0 = (p0 - l.a).dot(l.fwd), d1 = (p1 - l.a).dot(l.fwd);
  // A side is "behind" for d < 0 and "ahead" for d >= 0: a point exactly on the line has crossed it.
  if ((d0 < 0.0) == (d1 < 0.0)) return 0;
  u = d0 / (d0 - d1);
  const Vec2 x = p0 + u * (p1 - p0), ab = l.b - l.a;
  const double along = (x - l.a).dot(ab) / std::max(ab.squaredNorm(), 1e-12);
  if (along < 0.0 || along > 1.0) return 0;  // passed beside the gate
  return d1 >= 0.0 ? 1 : -1;
}

void LapTimer::start(double t, const Vec3& p, double grid_depth, double overlap) {
  have_prev_ = true;
  prev_ = p.head<2>();
  prev_t_ = t;
  const Vec2 ab = finish_.b - finish_.a;
  const double behind = -(prev_ - finish_.a).dot(finish_.fwd);
  const double along = (prev_ - finish_.a).dot(ab) / std::max(ab.squaredNorm(), 1e-12);
  if (end_) {  // point to point: no grid behind the line, the crossing starts the clock
    if (behind <= 0.0 && behind >= -overlap && along >= 0.0 && along <= 1.0) timing_ = true, lap_start_ = t;
    sector_start_ = lap_start_;
    return;
  }
  if (behind >= -overlap && behind <= grid_depth && along >= 0.0 && along <= 1.0) {
    timing_ = true;
    lap_start_ = sector_start_ = t;
    skip_next_ = behind > 0.0;  // the line ahead of the grid is crossed at the start, not at the end of a lap
  }
}

void LapTimer::start_race(double t, const Vec3& p, double covered) {
  have_prev_ = true;
  prev_ = p.head<2>();
  prev_t_ = t;
  timing_ = true;
  lap_start_ = sector_start_ = t;
  const double behind = -(prev_ - finish_.a).dot(finish_.fwd);
  skip_next_ = std::fabs(covered) > 5.0 ? covered < 0.0 : behind > 0.0;
}

std::optional<LapTime> LapTimer::update(double t, const Vec3& p3) {
  const Vec2 p = p3.head<2>();
  if (!have_prev_) {
    have_prev_ = true;
    prev_ = p;
    prev_t_ = t;
    return std::nullopt;
  }
  std::optional<LapTime> done;
  double u = 0.0;
  if (timing_ && next_sector_ < sectors_.size()) {
    if (crossing(sectors_[next_sector_], prev_, p, u) > 0) {
      const double tc = prev_t_ + u * (t - prev_t_);
      splits_.push_back(tc - sector_start_);
      sector_start_ = tc;
      ++next_sector_;
    }
  }
  if (end_) {  // point to point: the start line starts a run, the finish line ends it
    if (!timing_ && crossing(finish_, prev_, p, u) > 0) {
      timing_ = true;
      lap_start_ = sector_start_ = prev_t_ + u * (t - prev_t_);
      current_invalid_ = LapInvalid::kNone;
    } else if (timing_ && crossing(*end_, prev_, p, u) > 0) {
      done = complete(prev_t_ + u * (t - prev_t_));
      timing_ = false;
    }
  } else if (const int dir = crossing(finish_, prev_, p, u); dir != 0) {
    const double tc = prev_t_ + u * (t - prev_t_);
    if (dir < 0) {
      ++backward_;  // reversed over the line: the next forward crossing only undoes it
    } else if (backward_ > 0) {
      --backward_;
    } else if (skip_next_) {
      skip_next_ = false;
    } else if (!timing_) {
      timing_ = true;
      lap_start_ = sector_start_ = tc;
      current_invalid_ = LapInvalid::kNone;
    } else {
      done = complete(tc);
    }
  }
  prev_ = p;
  prev_t_ = t;
  return done;
}

LapTime LapTimer::complete(double tc) {
  LapTime lap;
  lap.number = static_cast<int>(laps_.size()) + 1;
  lap.time = tc - lap_start_;
  lap.end = tc;
  lap.sectors = splits_;
  lap.sectors.push_back(tc - sector_start_);
  lap.valid = current_invalid_ == LapInvalid::kNone;
  lap.invalid = current_invalid_;
  current_invalid_ = LapInvalid::kNone;
  laps_.push_back(lap);
  lap_start_ = sector_start_ = tc;
  splits_.clear();
  next_sector_ = 0;
  return lap;
}

void LapTimer::relocate(double t, const Vec3& p) {
  have_prev_ = true;
  prev_ = p.head<2>();
  prev_t_ = t;
  timing_ = skip_next_ = false;
  backward_ = 0;
  next_sector_ = 0;
  splits_.clear();
  current_invalid_ = LapInvalid::kNone;
}

void LapTimer::invalidate(LapInvalid why) {
  if (timing_ && why != LapInvalid::kNone && current_invalid_ == LapInvalid::kNone) current_invalid_ = why;
}

const LapTime* LapTimer::best_lap() const {
  const LapTime* best = nullptr;
  for (const LapTime& l : laps_)
    if (l.valid && (!best || l.time < best->time)) best = &l;
  return best;
}

std::optional<double> LapTimer::best() const {
  if (const LapTime* b = best_lap()) return b->time;
  return std::nullopt;
}

std::optional<double> LapTimer::last() const {
  if (laps_.empty()) return std::nullopt;
  return laps_.back().time;
}

Gate gate_across_path(const std::vector<Vec2>& path, size_t i, double width, double z, bool closed) {
  const size_t n = path.size();
  // A closed path's neighbours wrap; an open one's ends take their one neighbour (a hill climb's foot is not
  // aimed at its summit).
  const Vec2 next = closed || i + 1 < n ? path[(i + 1) % n] : path[i];
  const Vec2 prev = closed || i > 0 ? path[(i + n - 1) % n] : path[i];
  const Vec2 d = (next - prev).normalized();
  const Vec2 left(-d.y(), d.x());
  const Vec2 a = path[i] + 0.5 * width * left, b = path[i] - 0.5 * width * left;
  return Gate{"start/finish", Vec3(a.x(), a.y(), z), Vec3(b.x(), b.y(), z)};
}

Gate start_finish_gate(const Track& track, const GroundMesh& g, const char** from) {
  if (track.has_start_finish) {
    if (from) *from = track.start_finish_extracted ? "across the extracted centreline" : "from the sidecar";
    return track.start_finish;
  }
  size_t nearest = 0;
  for (size_t i = 0; i < g.path.size(); ++i)
    if ((g.path[i] - g.spawn_position.head<2>()).squaredNorm() <
        (g.path[nearest] - g.spawn_position.head<2>()).squaredNorm())
      nearest = i;
  if (from) *from = "across the centreline at the spawn";
  return gate_across_path(g.path, nearest, track.road_width > 0.0 ? track.road_width : 12.0, g.spawn_position.z(),
                          g.path_closed);
}

}  // namespace apex
