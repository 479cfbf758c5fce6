// Time gaps between cars as a timing screen gives them: the time since the car ahead passed the point where this
// car is now (and since this car passed where the one behind is). Each car's race distance is sampled against
// time as the race goes; a gap is read off the other car's (or one's own) history, so it is right whatever the
// cars' speeds: a car stopped 100 m behind a moving one is as many seconds behind as the other took to cover
// those 100 m, not 100 m over its own speed of zero.
#pragma once
#include <optional>
#include <vector>

namespace apex {

class RaceGaps {
 public:
  /// Records where each car is at race time t [s] (distance [m] along the race, car id = index). Call every step
  /// or frame; a car is sampled every 2 m it moves forward (a car going backwards adds nothing).
  void update(double t, const std::vector<double>& distance);
  /// [s] how long ago car `from` was at distance d [m]: now minus the time its distance first reached d; nullopt
  /// when it has not been there (or is unknown).
  std::optional<double> since(int from, double d) const;

 private:
  struct Sample {
    double d, t;
  };
  std::vector<std::vector<Sample>> history_;  // per car, increasing distance
  double now_ = 0.0;
};

}  // namespace apex
