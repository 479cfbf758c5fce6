// A car's timed session: lap and sector times at the track's gates (LapTimer), the session type's track-limits
// rules applied to each step (TrackLimits: an invalid lap is kept and marked, never the best), the live delta to
// the best valid lap by lap distance (LapDelta), and the sector splits marked against the personal bests: what
// `apex run --driver lap` prints and the HUD's lap panel shows. Plain logic on the snapshots.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "sim/lap_delta.h"
#include "sim/lap_timer.h"
#include "sim/track_limits.h"

namespace apex {

/// How a sector split compares (the HUD colours: green, yellow, grey).
enum class SplitMark {
  kPending,       ///< not reached yet
  kPersonalBest,  ///< the best of the session's valid laps in that sector, this one included
  kSlower,        ///< slower than that best
  kNotCounted,    ///< of an invalid lap: it never becomes a best
};

struct SectorSplit {
  double time = -1.0;  ///< [s]; < 0 while pending
  SplitMark mark = SplitMark::kPending;
};

/// The line `apex run --driver lap` and `apex drive` print for a lap, newline included: "lap 1: 123.456 s" for a valid
/// one (the exact form scripts read), "lap 2: 101.002 s (invalid: track limits)" for one that does not count.
/// Point to point (`run`): "run 1: 93.224 s".
std::string lap_line(const LapTime& lap, bool run = false);

class LapSession {
 public:
  /// [s] after a lap ends, the splits shown are still that lap's (its last sector's mark would otherwise vanish
  /// with the crossing).
  static constexpr double kSplitHold = 5.0;

  /// `path`: the track's centreline for the lap distance (GroundMesh::path; empty: an odometer, LapDistance).
  /// `finish`: a point-to-point track's finish line (LapTimer).
  explicit LapSession(const Gate& start_finish, std::vector<Gate> sectors = {}, const SessionRules& rules = {},
                      const std::vector<Vec2>& path = {}, const std::optional<Gate>& finish = {});

  /// Before the first update: as LapTimer::start (a standing start on or behind the line, else an out-lap).
  void start(const SimSnapshot& s, double grid_depth = 50.0, double overlap = 5.0);
  /// Before the first update, for a flying start (a time trial): an out lap wherever the car is, lap 1 timed from
  /// its first crossing of the line (no span behind or past the line counts as a standing start).
  void start_flying(const SimSnapshot& s) { start(s, -1.0, -1.0); }
  /// Before the first update, at a race's start: as LapTimer::start_race (lap 1 from now, wherever the car is).
  void start_race(const SimSnapshot& s, double covered);
  /// After each step: times the gates, applies the rules to the step's contacts, records the delta trace.
  /// Returns the lap this step completed, if any.
  std::optional<LapTime> update(const SimSnapshot& s);
  /// The car was put somewhere else (a reset): the lap under way is abandoned (LapTimer::relocate).
  void relocate(const SimSnapshot& s);
  /// The car was put back where the session started: the lap under way is abandoned and the car is timed as it
  /// was at start() (on the grid: lap 1 from now; else an out-lap). The laps done stay.
  void restart(const SimSnapshot& s);

  const LapTimer& timer() const { return timer_; }
  const TrackLimits& limits() const { return limits_; }
  /// [s] at the last update: the time into the lap minus the best valid lap's at the same lap distance (positive:
  /// slower); none before a best lap or while no lap is under way.
  std::optional<double> delta() const { return delta_; }
  double lap_distance() const { return distance_.distance(); }  ///< [m] into the lap under way
  /// The splits to show at time t [s]: the lap under way's (pending ones not reached), or the last lap's for
  /// kSplitHold after it ended; one per sector.
  std::vector<SectorSplit> splits(double t) const;
  /// The fastest valid time of each sector over the completed laps; < 0 where none.
  std::vector<double> best_sectors() const;

 private:
  void begin(const SimSnapshot& s);  // what every start shares after the timer's
  SplitMark mark(double time, size_t sector, bool valid, const std::vector<double>& best) const;
  LapTimer timer_;
  TrackLimits limits_;
  LapDistance distance_;
  LapDelta trace_;
  std::optional<double> delta_;
  double prev_t_ = 0.0;
  bool started_ = false;
  double grid_depth_ = 50.0, overlap_ = 5.0;  ///< [m] as start() was given them, for restart()
};

}  // namespace apex
