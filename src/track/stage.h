// A point-to-point track (a hill climb, a rally stage: an open centreline) is timed from a start line to a finish
// line apart from it, one run at a time; a sidecar may give both ([start_finish] as the start, [finish]), and what
// it leaves out is placed here the way such events are timed: the start line just ahead of where the car stands
// (the clock starts when it goes, not while it waits), the finish before the road's end.
#pragma once

#include "track/track.h"

namespace apex {

/// [m] from the spawn's foot on the centreline to the placed start line, along the line.
inline constexpr double kStageStartAhead = 1.0;
/// [m] from the centreline's end back to the placed finish line (where the driver model's lookahead runs out;
/// `apex run --driver lap` times a point-to-point run to the same place).
inline constexpr double kStageFinishBeforeEnd = 10.0;

/// For a track with an open centreline of 3 or more points: the start line (when the track has no start/finish
/// gate) across the line kStageStartAhead past the spawn's foot on it, and the finish line (when it has none)
/// kStageFinishBeforeEnd before its end (none on a shorter line), both the road's width there wide and square to
/// the line, travel in the line's direction. Marks what it placed (Track::start_placed, finish_placed). Does
/// nothing on a closed line.
void place_stage_gates(Track& track);

}  // namespace apex
