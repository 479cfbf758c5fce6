#include "io/rules_loader.h"

#include <cmath>

#include "io/toml_reader.h"

namespace apex {
namespace {

SessionRules read_session(const TomlTable& t) {
  SessionRules r;
  r.invalidate_on_track_limits = t.boolean("invalidate_on_track_limits");
  r.invalidate_on_wall_contact = t.boolean("invalidate_on_wall_contact");
  const double wheels = t.number("wheels_off_to_invalidate", Range::closed(1.0, 4.0));
  if (std::isfinite(wheels) && wheels != std::floor(wheels))
    t.fail("wheels_off_to_invalidate", "must be a whole number of wheels (1 to 4)");
  r.wheels_off_to_invalidate = std::isfinite(wheels) ? static_cast<int>(wheels) : 4;
  r.min_off_time = t.number("min_off_time_s", Range::closed(0.0, 60.0));
  return r;
}

// [race]'s start and finish procedure (sim/race_start.h).
RaceRules read_race(const TomlTable& t) {
  RaceRules r;
  r.jump_start_distance = t.number("jump_start_distance_m", Range::left_open(0.0, 10.0));
  r.jump_start_penalty = t.number("jump_start_penalty_s", Range::closed(0.0, 600.0));
  r.lights_hold_min = t.number("lights_hold_min_s", Range::closed(0.0, 10.0));
  r.lights_hold_max = t.number("lights_hold_max_s", Range::closed(0.0, 10.0));
  r.finish_window = t.number("finish_window_s", Range::closed(0.0, 3600.0));
  return r;
}

}  // namespace

RulesBook load_rules(const std::string& path) {
  const TomlTable root = TomlTable::load(path);
  RulesBook b;
  b.file = path;
  b.practice = read_session(root.sub("practice"));
  b.time_trial = read_session(root.sub("time_trial"));
  const TomlTable race = root.sub("race");
  b.race = read_session(race);
  b.race_procedure = read_race(race);
  root.finish();
  // Checks that relate two keys, after finish() (which reports missing keys first).
  if (b.race_procedure.lights_hold_max < b.race_procedure.lights_hold_min)
    race.fail("lights_hold_max_s", "must be >= lights_hold_min_s");
  return b;
}

}  // namespace apex
