// The default circuit's races for the race tests (test_race.cpp, test_race_start.cpp): the track loaded once, its
// racing line computed once, a race over it with a field of the C5.
#pragma once
#include <memory>
#include <vector>

#include "sim/race.h"
#include "sim/racing_line.h"
#include "default_track.h"
#include "support.h"

namespace apex::race_test {

inline const LoadedTrack& park() { return test::default_track(); }

inline double margin() { return racing_line_margin(test::c5()); }

inline std::shared_ptr<const RacingLine> park_line() {
  static const auto line =
      std::make_shared<const RacingLine>(minimum_curvature_line(track_corridor(park().track), margin()));
  return line;
}

/// The race over the default circuit with `field`: a copy of the loaded ground for each race.
inline Race make_race(std::vector<RaceEntry> field, double hz, int laps, RaceSettings rs = {}) {
  rs.laps = laps;
  const Track& t = park().track;
  return Race(std::make_shared<const GroundMesh>(t.ground), nullptr, t, park_line(), test::at_rate(hz),
              std::move(field), rs);
}

/// A field of `cars` AI C5s (make_field, seed 1).
inline std::vector<RaceEntry> field(int cars, GridOrder order = GridOrder::kFastestFirst) {
  return make_field(test::c5(), "c5", cars, 1, order);
}

}  // namespace apex::race_test
