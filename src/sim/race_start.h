// The start and finish procedure of a race (params/rules/default.toml [race]): the five red lights coming on one a
// second and going out together after a random hold, the jump start (a car that leaves its grid spot before the
// lights go out) and its time penalty, and how long the field has to finish after the winner. Plain data and logic.
#pragma once
#include <cstdint>

namespace apex {

/// The race's start and finish rules ([race] in a rules file; the built-in values are the shipped file's).
struct RaceRules {
  /// [m] a car whose reference point (its CG) is further than this from where it stood on the grid, on the
  /// ground's plane, before the lights go out has jumped the start. Well above what the car's body moves on its
  /// springs while held on the brakes (centimetres), well below a car length.
  double jump_start_distance = 0.5;
  double jump_start_penalty = 10.0;  ///< [s] added to a jump starter's race time
  /// [s] the lights go out this long after the fifth comes on: drawn uniformly from [min, max] from the race's seed.
  double lights_hold_min = 0.2, lights_hold_max = 3.0;
  /// [s] after the winner takes the flag, how long the others have to finish their lap; then the race is over and
  /// the rest are classified where they are, as not finished.
  double finish_window = 120.0;
};

/// [s] an AI driver's reaction to the lights going out, before its own lag (AiSkill::reaction, 0 to 0.15 s in a
/// field) is added: a simple reaction to a light, about 0.2 s for an alert, practised person (racing drivers'
/// starts are timed at 0.2 to 0.3 s from lights out to the car moving).
inline constexpr double kStartReaction = 0.2;

/// The start lights: light k (1 to 5) comes on at k x interval of race-clock time, all go out `hold` after the fifth.
class StartLights {
 public:
  static constexpr int kLights = 5;
  static constexpr double kInterval = 1.0;  ///< [s] between lights coming on (the FIA's one second)

  explicit StartLights(double hold = 1.0) : hold_(hold) {}
  /// The hold drawn from `seed` uniformly in [min, max]: the same seed, the same hold, on every platform.
  static double draw_hold(uint64_t seed, double min, double max);

  /// [s] when the lights go out (and the race starts).
  double out_time() const { return kLights * kInterval + hold_; }
  double hold() const { return hold_; }
  /// How many red lights are on at time t [s]: 0 before the first, 1..5 as they come on, 0 again once out.
  int lit(double t) const;
  bool out(double t) const { return t >= out_time(); }

 private:
  double hold_;
};

}  // namespace apex
