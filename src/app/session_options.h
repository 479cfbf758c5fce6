// The session options that apex drive and apex run --driver lap share: --session (practice, time_trial, race)
// and --rules (the track-limits rules file, params/rules/default.toml by default).
#pragma once
#include <string>

#include "sim/track_limits.h"

namespace CLI {
class App;
}

namespace apex {

struct SessionOptions {
  std::string session;  ///< "" until given: the verb's default
  std::string rules;    ///< the rules file; "" for the shipped one

  /// Registers the options; `what` says what the session times (for the help text).
  void add_to(CLI::App& cmd, const std::string& what);
  /// The session type given, else `fallback`.
  SessionType type(SessionType fallback) const;
  /// The rules of that type from the rules file. Throws InputError (exit 2) for a bad file.
  SessionRules load(SessionType fallback) const;
  /// The whole rules file (every session type's track limits and the race's start and finish).
  RulesBook book() const;
};

}  // namespace apex
