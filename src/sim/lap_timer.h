// Lap and sector timing from gates: a lap ends when the car's reference point (the chassis CG, like a transponder)
// crosses the start/finish gate's segment in the direction of travel, at the time interpolated within the step. On
// a point-to-point track (a finish line of its own) a run goes from crossing the start line to crossing the finish.
// Plain geometry on the horizontal plane; knows nothing of the physics.
#pragma once
#include <optional>
#include <vector>

#include "sim/track_limits.h"
#include "track/track.h"

namespace apex {

struct LapTime {
  int number = 0;                ///< 1, 2, ... (the out-lap before the first crossing is not a lap)
  double time = 0.0;             ///< [s]
  double end = 0.0;              ///< [s] simulation time at the crossing
  std::vector<double> sectors;   ///< [s] split of each sector gate passed, in order, then the last sector
  bool valid = true;             ///< it counts (no rule of the session broken: sim/track_limits.h)
  LapInvalid invalid = LapInvalid::kNone;  ///< the first rule broken, for an invalid lap
};

class LapTimer {
 public:
  /// Sector gates, in the order they are passed, end sectors 1..n; the start/finish gate ends the last one.
  /// `finish`: a point-to-point track's finish line (track/stage.h). With one, `start_finish` is only the start: a
  /// run is timed from crossing it to crossing the finish, and the next run from the next crossing of the start.
  explicit LapTimer(const Gate& start_finish, std::vector<Gate> sectors = {}, const std::optional<Gate>& finish = {});

  /// Before the first update (or after relocate(): a restart): a standing start at time t with the reference point
  /// at p. When p lies inside the
  /// gate's span, at most `grid_depth` [m] behind it or `overlap` [m] past it (a car standing on the line), lap 1
  /// is timed from t, and the crossing of the line just ahead of a grid slot does not end it (a race start);
  /// otherwise timing starts at the first crossing (an out-lap). Point to point, a car behind the start line is
  /// timed from its crossing (the clock starts when it goes); one on it, at most `overlap` past, from t.
  void start(double t, const Vec3& p, double grid_depth = 50.0, double overlap = 5.0);
  /// Before the first update, at a race's start (the lights went out at t): lap 1 is timed from t wherever the car
  /// is. `covered` [m] is its distance along the track from the line (negative behind it); a car behind the line
  /// does not end lap 1 at its crossing of the line ahead, and one that jumped the start and is already past the
  /// line, however far, ends lap 1 at its next crossing: it does not lose a lap to an out-lap. Within 5 m of the
  /// line the gate itself says which side the car is on (a distance along a path and a gate can differ by that).
  void start_race(double t, const Vec3& p, double covered);
  /// After each step: the reference point moved to p at time t. Returns the lap this step completed, if any.
  std::optional<LapTime> update(double t, const Vec3& p);
  /// The car was put somewhere else (a reset): the lap under way is abandoned, no crossing is counted for the
  /// jump, and timing starts again at the next crossing. Completed laps are kept.
  void relocate(double t, const Vec3& p);
  /// The lap under way breaks a rule: it is completed as an invalid lap (still timed and kept, never the best).
  /// The first reason stays. Nothing happens when no lap is under way (the out-lap is not timed).
  void invalidate(LapInvalid why);
  bool current_valid() const { return current_invalid_ == LapInvalid::kNone; }  ///< the lap under way counts so far
  LapInvalid current_invalid() const { return current_invalid_; }
  /// [s] splits of the sectors the lap under way has completed.
  const std::vector<double>& current_sectors() const { return splits_; }
  size_t sector_count() const { return sectors_.size() + 1; }  ///< sectors a lap has (1 without sector gates)
  /// The lap under way (laps().size() + 1) when timing, else 0.
  int lap_number() const { return timing_ ? static_cast<int>(laps_.size()) + 1 : 0; }

  bool timing() const { return timing_; }               ///< a lap is under way
  bool point_to_point() const { return end_.has_value(); }  ///< runs from the start line to a finish line
  /// Not over the line yet: not timing, or started on the grid behind it with the first crossing still ahead.
  bool before_line() const { return !timing_ || skip_next_; }
  double current(double t) const { return timing_ ? t - lap_start_ : 0.0; }  ///< [s] into the lap under way
  const std::vector<LapTime>& laps() const { return laps_; }
  std::optional<double> best() const;                    ///< [s] the fastest valid completed lap
  const LapTime* best_lap() const;                       ///< the fastest valid completed lap, or null
  std::optional<double> last() const;                    ///< [s] the last completed lap, valid or not

 private:
  struct Line {
    Vec2 a, b;   ///< the gate's left and right ends
    Vec2 fwd;    ///< unit direction of travel across it (the left end on the left)
  };
  static Line line(const Gate& g);
  /// The fraction u in [0, 1] along p0 -> p1 where it crosses the line forward (+1) or backward (-1), else 0.
  static int crossing(const Line& l, const Vec2& p0, const Vec2& p1, double& u);
  /// Ends the lap under way at time tc [s] (kept in laps_); the next one starts there.
  LapTime complete(double tc);

  Line finish_;               ///< the start/finish line; point to point, the start line
  std::optional<Line> end_;   ///< point to point, the finish line (none: a lap ends where it starts)
  std::vector<Line> sectors_;
  bool have_prev_ = false, timing_ = false, skip_next_ = false;
  Vec2 prev_{0, 0};
  double prev_t_ = 0.0, lap_start_ = 0.0, sector_start_ = 0.0;
  int backward_ = 0;       ///< net backward crossings of the finish line still to be undone
  size_t next_sector_ = 0; ///< the sector gate expected next
  LapInvalid current_invalid_ = LapInvalid::kNone;
  std::vector<double> splits_;
  std::vector<LapTime> laps_;
};

/// A gate across a path at its vertex i, `width` [m] wide, for a track whose sidecar has none.
Gate gate_across_path(const std::vector<Vec2>& path, size_t i, double width, double z, bool closed = true);

/// The start/finish gate to time laps at: the track's own (its sidecar's, or across the extracted centreline's
/// start), else one across `ground`'s path at the vertex nearest its spawn (the track's road width, or 12 m, wide).
/// `from` (optional) gets words saying which. The ground must have a path.
Gate start_finish_gate(const Track& track, const GroundMesh& ground, const char** from = nullptr);

}  // namespace apex
