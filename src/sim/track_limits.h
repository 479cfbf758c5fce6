// Track limits: the rules of a session type (practice, time trial, race) that make a lap invalid, and the judge
// that applies them to each step's contacts. The track is its road-kind surfaces (params/surfaces.toml kind
// "road": asphalt, concrete, curbs); grass, gravel, sand (kind "runoff") and walls (kind "barrier") are off it. A
// lap is invalid when the set number of wheels (all four by default) are off the track together, for at least the
// set time, and, where the rules say so, when the body or a tire touches a wall. Plain logic on the snapshot.
#pragma once
#include <array>
#include <optional>
#include <string>

#include "sim/race_start.h"
#include "sim/snapshot.h"

namespace apex {

/// Why a lap does not count.
enum class LapInvalid { kNone, kTrackLimits, kWallContact };

/// "track limits", "wall contact" ("" for kNone): what `apex run` and the HUD print.
const char* lap_invalid_name(LapInvalid r);

enum class SessionType { kPractice, kTimeTrial, kRace };

/// "practice", "time_trial", "race" (the rules file's table names).
const char* session_type_name(SessionType t);
/// The type of a name as session_type_name() writes it, or none.
std::optional<SessionType> session_type_from_name(const std::string& name);

/// One session type's rules (params/rules/default.toml).
struct SessionRules {
  bool invalidate_on_track_limits = true;  ///< leaving the track makes the lap invalid
  bool invalidate_on_wall_contact = true;  ///< touching a wall makes the lap invalid
  int wheels_off_to_invalidate = 4;        ///< [-] 1..4 wheels off the track at once count as leaving it
  double min_off_time = 0.0;               ///< [s] ... for at least this long without a break
};

/// The rules of every session type, as one rules file gives them (the built-in ones: params/rules/default.toml's).
struct RulesBook {
  std::string file;  ///< where they were read ("" for the built-in ones)
  SessionRules practice, time_trial;
  SessionRules race{true, false, 4, 0.0};  ///< a wall touched in a race is racing
  RaceRules race_procedure;  ///< [race]'s start and finish: lights, jump start, the finish window
  const SessionRules& of(SessionType t) const {
    return t == SessionType::kRace ? race : t == SessionType::kTimeTrial ? time_trial : practice;
  }
};

/// Applies a session's rules to a car step by step. A wheel counts as off the track while its tire touches a
/// surface that is not road-kind; a wheel in the air keeps the state it had when it last touched the ground (a
/// car jumping a curb stays on the track; one flying over the grass stays off it).
class TrackLimits {
 public:
  explicit TrackLimits(const SessionRules& rules = {}) : rules_(rules) {}
  /// After each step of `dt` [s]: the rule this step broke (kNone when none). Leaving the track is reported once
  /// per excursion, when the off time reaches the rules' minimum; a wall contact on every step it lasts.
  LapInvalid update(const SimSnapshot& s, double dt);
  /// The car was put somewhere else: the wheels' memory and the excursion under way are forgotten.
  void reset();
  int wheels_off() const;        ///< wheels off the track after the last update
  /// Off the track by the rules after the last update (enough wheels off for long enough, the rule on): a lap
  /// that starts now starts invalid.
  bool off_track() const { return reported_ && rules_.invalidate_on_track_limits; }
  double off_time() const { return off_time_; }  ///< [s] of the excursion under way (0 when on the track)
  const SessionRules& rules() const { return rules_; }

 private:
  SessionRules rules_;
  std::array<bool, kNumWheels> off_{};
  double off_time_ = 0.0;
  bool reported_ = false;  ///< the excursion under way has been reported
};

}  // namespace apex
