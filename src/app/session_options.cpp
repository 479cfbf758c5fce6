#include "app/session_options.h"

#include <CLI/CLI.hpp>

#include "app/paths.h"
#include "core/error.h"
#include "io/rules_loader.h"

namespace apex {

void SessionOptions::add_to(CLI::App& cmd, const std::string& what) {
  cmd.add_option("--session", session,
                 "session type for the track limits of " + what + ": practice, time_trial or race (a wall touched "
                 "invalidates a lap in practice and time trial, not in a race; params/rules/default.toml)")
      ->check(CLI::IsMember({"practice", "time_trial", "race"}));
  cmd.add_option("--rules", rules, "track-limits rules file (default params/rules/default.toml)");
}

SessionType SessionOptions::type(SessionType fallback) const {
  if (session.empty()) return fallback;
  if (const auto t = session_type_from_name(session)) return *t;
  throw InputError(Error{"", 0, "--session", "expected practice, time_trial or race, got \"" + session + "\""});
}

RulesBook SessionOptions::book() const {
  return load_rules(rules.empty() ? data_path("params/rules/default.toml") : rules);
}

SessionRules SessionOptions::load(SessionType fallback) const { return book().of(type(fallback)); }

}  // namespace apex
