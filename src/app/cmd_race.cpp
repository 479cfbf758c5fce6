// apex race: a headless race of AI cars on a track from a standing start on the lights; one line per car at the
// end (`P1 NAME TOTAL BEST LAPS PENALTY`) and a results CSV, penalties applied.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>

#include "app/commands.h"
#include "app/interrupt.h"
#include "app/lap_recorder.h"
#include "app/live_options.h"
#include "app/paths.h"
#include "app/progress.h"
#include "app/replay_setup.h"
#include "app/sim_options.h"
#include "app/track_options.h"
#include "app/session_options.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/car_loader.h"
#include "io/racing_line_file.h"
#include "io/replay_recorder.h"
#include "io/telemetry_csv.h"
#include "sim/race.h"
#include "sim/watchdog.h"

namespace apex {
namespace {

struct RaceOptions {
  SimOptions sim;
  TrackOptions track;
  int opponents = 5, laps = 3;
  std::string grid = "fastest-first", results, out, record;  ///< results "": new_data_file("results", ...)
  std::vector<std::string> opponent_cars;  ///< the opponents' car files, taken in turn (none: --car)
  double keyframe_interval = 1.0;  ///< [s] between a replay's keyframes
  SessionOptions session;  ///< the track limits: the rules file's [race] unless --session says otherwise
  uint64_t seed = 1;
  LiveOptions live;  ///< sends the first car on the grid (NAME-1)
  DatabaseOptions database;  ///< every car's laps and the results
};

/// The results table, one row per car in finishing order; written whole.
void write_results(const std::string& path, const std::vector<RaceStanding>& st) {
  std::string text = "position,name,finished,laps,total_time_s,best_lap_s,gap_s,distance_m,resets,longest_off_road_s,"
                     "laps_down,penalty_s,penalties\n";
  char b[512];
  // A car that did not finish has no total time and no gap, and one without a valid lap no best lap: those fields
  // are empty (a 0.000 there read as the fastest lap, or a DNF ahead on time).
  const auto field = [](bool has, double v) {
    char f[32] = "";
    if (has) std::snprintf(f, sizeof f, "%.3f", v);
    return std::string(f);
  };
  for (const RaceStanding& s : st) {
    std::snprintf(b, sizeof b, "%d,%s,%d,%d,%s,%s,%s,%.1f,%d,%.3f,%d,%.3f,%s\n", s.position, s.name.c_str(),
                  s.finished ? 1 : 0, s.laps, field(s.finished, s.total_time).c_str(),
                  field(s.best_lap.has_value(), s.best_lap.value_or(0.0)).c_str(), field(s.finished, s.gap).c_str(),
                  s.distance, s.resets, s.longest_off, s.laps_down, s.penalty, s.jump_start ? "jump start" : "");
    text += b;
  }
  write_file_atomically(path, text, "--results");
}

std::string clock_text(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "%d:%06.3f", static_cast<int>(t / 60.0), std::fmod(t, 60.0));
  return b;
}

int race(const RaceOptions& o) {
  const CarParams car = load_car(o.sim.car);
  // Where the results go, known writable before the race is run (it is written whole at the end).
  const std::string results = o.results.empty() ? new_data_file("results", "race", "csv", "--results") : o.results;
  const ClaimedFile claimed(o.results.empty() ? results : std::string());  // not left empty if the race fails
  if (const std::string why = file_unwritable(results); !why.empty())
    throw InputError(Error{results, 0, "--results", "cannot write it: " + why});
  const std::unique_ptr<LiveTelemetry> live = o.live.open(car, "apex race");  // a bad destination before the track
  RealtimePacer pacer(o.live.realtime);
  TrackOptions to = o.track;
  if (to.file.empty()) to.file = default_track_path();
  LoadedTrack lt = to.load();
  const Track& track = lt.track;
  if (!track.ground.path_closed || track.ground.path.size() < 3)
    throw InputError(Error{to.file, 0, "--track", "has no closed centreline to race on (apex track centreline FILE)"});
  const GridOrder order = o.grid == "fastest-first" ? GridOrder::kFastestFirst : GridOrder::kFastestLast;
  // The field: the first car in --car, the opponents in the --opponent-car files in turn (or --car too).
  const auto stem = [](const std::string& f) { return std::filesystem::path(f).stem().string(); };
  std::vector<FieldCar> others;
  for (const std::string& f : o.opponent_cars) others.push_back({load_car(f), stem(f)});
  std::vector<FieldCar> cars{{car, stem(o.sim.car)}};
  for (int k = 0; k < o.opponents; ++k) cars.push_back(others.empty() ? cars.front() : others[k % others.size()]);
  std::vector<RaceEntry> field = make_field(cars, o.seed, order);
  double margin = 0.0;  // the racing line keeps the widest car's margin from the edges
  std::string models;   // "Chevrolet Corvette C5 x2, Heavier C5 x1"
  {
    std::vector<std::pair<std::string, int>> count;
    for (const FieldCar& c : cars) {
      margin = std::max(margin, racing_line_margin(c.car));
      auto it = std::find_if(count.begin(), count.end(), [&](const auto& n) { return n.first == c.car.name; });
      if (it == count.end()) count.emplace_back(c.car.name, 1);
      else ++it->second;
    }
    for (const auto& [name, n] : count)
      models += (models.empty() ? "" : ", ") + name + (count.size() > 1 ? " x" + std::to_string(n) : "");
  }
  std::string cache;
  auto line = std::make_shared<const RacingLine>(cached_racing_line(to.file, track_corridor(track), margin, &cache));
  RaceSettings rs;
  rs.laps = o.laps;
  const RulesBook rules = o.session.book();
  rs.rules = rules.of(o.session.type(SessionType::kRace));
  rs.procedure = rules.race_procedure;
  rs.seed = o.seed;
  std::shared_ptr<const GroundMesh> ground = std::make_shared<const GroundMesh>(std::move(lt.track.ground));
  Race race(ground, std::move(lt.index), lt.track, line, o.sim.settings(), field, rs);
  // The lap's length is the centreline's (as apex track info gives it); the racing line, cutting the corners, is
  // shorter.
  double lap_length = 0.0;
  for (size_t i = 0; i < ground->path.size(); ++i)
    lap_length += (ground->path[(i + 1) % ground->path.size()] - ground->path[i]).norm();
  std::printf("race: %d car%s (%s), %d lap%s of %s (%.0f m; the racing line %.0f m), %.0f Hz x %d substeps, %s; "
              "racing line %s\n",
              race.world().car_count(), race.world().car_count() == 1 ? "" : "s", models.c_str(), o.laps,
              o.laps == 1 ? "" : "s", ground->name.c_str(), lap_length,
              line->path.length(), o.sim.hz, o.sim.substeps, o.sim.solver.c_str(),
              cache.empty() ? "computed (no folder to cache it in)" : cache.c_str());
  std::printf("start: five red lights one a second, out at %.3f s (a hold of %.3f s); a jump start (more than "
              "%.2f m before then) costs %.1f s\n", race.lights().out_time(), race.lights().hold(),
              rs.procedure.jump_start_distance, rs.procedure.jump_start_penalty);
  std::vector<std::unique_ptr<TelemetryWriter>> telemetry;
  if (!o.out.empty()) {
    if (const std::string why = make_folder(o.out); !why.empty())
      throw InputError(Error{"", 0, "--out", o.out + ": cannot make the folder: " + why});
    for (const RaceEntry& e : field) telemetry.push_back(open_telemetry(o.out + "/" + e.name + ".csv"));
  }
  std::unique_ptr<ReplayRecorder> replay;
  if (!o.record.empty()) {
    replay = std::make_unique<ReplayRecorder>(
        o.record, make_replay_header("race", o.sim, to, car, race.world(), field, o.seed, o.laps), race.world(),
        o.keyframe_interval);
    std::printf("recording: %s\n", o.record.c_str());
  }
  std::fflush(stdout);
  // The session into the lap database as it goes: each car's laps as they complete, the results at the end.
  LapRecorder laps_db(o.database, session_record("race", o.sim), TrackSource{to.file, ground->name});
  std::vector<int> car_ids;  // each car's handle in the lap database, one a car file
  std::map<std::string, int> handle_of_file;
  for (CarId k = 0; k < race.world().car_count(); ++k) {
    const CarParams& c = race.entry(k).car;
    auto it = handle_of_file.find(c.source_file);
    if (it == handle_of_file.end()) it = handle_of_file.emplace(c.source_file, laps_db.car(c)).first;
    car_ids.push_back(it->second);
  }
  std::vector<size_t> recorded(static_cast<size_t>(race.world().car_count()), 0);
  const auto record_laps = [&] {
    for (CarId k = 0; k < race.world().car_count(); ++k)
      for (const std::vector<LapTime>& laps = race.timer(k).laps(); recorded[k] < laps.size(); ++recorded[k])
        laps_db.lap(car_ids[static_cast<size_t>(k)], race.entry(k).name, laps[recorded[k]]);
  };
  const InterruptScope interrupt;
  // Progress: the race distance every car has covered, each counted up to the full distance.
  const double race_distance = o.laps * line->path.length();
  Progress progress("race", race.world().car_count() * race_distance);
  int leader_laps = 0;
  for (;;) {
    const bool going = race.step();
    if (replay) replay->after_step();  // the last step too (the one that ends the race)
    if (!going) break;
    if (live) live->on_step(race.world().car(0).snapshot());
    pacer.wait(race.time());
    for (CarId k = 0; k < static_cast<CarId>(telemetry.size()); ++k) telemetry[k]->write(race.world().car(k).snapshot());
    record_laps();
    size_t most = 0;
    for (CarId k = 0; k < race.world().car_count(); ++k) most = std::max(most, race.timer(k).laps().size());
    if (static_cast<int>(most) > leader_laps) {
      const RaceStanding lead = race.standings().front();
      leader_laps = static_cast<int>(most);
      progress.clear();
      // At the leader's own crossing of the line (interpolated, as the classification times it), not this step's.
      std::printf("lap %d/%d: %s leads at %s\n", leader_laps, o.laps, lead.name.c_str(),
                  clock_text(lead.laps > 0 ? lead.total_time - lead.penalty : race.race_time()).c_str());
      std::fflush(stdout);
    }
    if (progress.shown()) {
      double covered = 0.0;
      for (CarId k = 0; k < race.world().car_count(); ++k) covered += std::clamp(race.distance(k), 0.0, race_distance);
      progress.update(covered, "lap " + std::to_string(std::min(leader_laps + 1, o.laps)) + "/" + std::to_string(o.laps) +
                                ", race time " + clock_text(std::max(race.race_time(), 0.0)));
    }
    if (InterruptScope::requested()) break;
  }
  progress.clear();
  record_laps();  // the step that ended the race completed laps too
  bool telemetry_failed = false;
  for (auto& t : telemetry) {
    t->close();
    if (t->failed()) {
      std::fprintf(stderr, "apex race: telemetry: %s\n", t->error().c_str());
      telemetry_failed = true;
    }
  }
  bool replay_failed = false;
  if (replay) {
    replay->close(InterruptScope::requested() ? "interrupted" : race.end_reason());
    if (replay->failed()) {
      std::fprintf(stderr, "apex race: replay: %s\n", replay->error().c_str());
      replay_failed = true;
    }
  }
  const std::vector<RaceStanding> st = race.standings();
  std::printf("%s after %s\n", InterruptScope::requested() ? "interrupted" : race.end_reason().c_str(),
              clock_text(std::max(race.race_time(), 0.0)).c_str());
  // TOTAL with the penalty in it, and the penalty last (0.0 for none): the order is the classification. DNF for a
  // car that did not take the flag, - for no valid lap (as apex drive's results).
  for (const RaceStanding& s : st) {
    char total[32] = "DNF", best[32] = "-";
    if (s.finished) std::snprintf(total, sizeof total, "%.3f", s.total_time);
    if (s.best_lap) std::snprintf(best, sizeof best, "%.3f", *s.best_lap);
    std::printf("P%d %s %s %s %d %.1f\n", s.position, s.name.c_str(), total, best, s.laps, s.penalty);
  }
  for (const RaceStanding& s : st)
    if (s.jump_start) std::printf("penalty: %s jump start +%.1f s\n", s.name.c_str(), s.penalty);
  write_results(results, st);
  laps_db.results(car_ids, st);
  std::printf("results: %s%s\n", results.c_str(), o.out.empty() ? "" : (", telemetry: " + o.out + "/").c_str());
  if (replay && !replay_failed)
    std::printf("replay: %s (%.1f MB; apex replay FILE --verify re-simulates it)\n", o.record.c_str(),
                static_cast<double>(replay->bytes()) / 1e6);
  if (live) std::printf("%s", live->summary().c_str());
  for (const Race::Incident& i : race.incidents())
    std::printf("watchdog: %s at %s: %s (the car was reset)\n", race.entry(i.car).name.c_str(),
                clock_text(i.time - race.start_time()).c_str(), i.what.c_str());
  if (InterruptScope::requested()) return InterruptScope::exit_code();
  return telemetry_failed || replay_failed ? 1 : 0;
}

}  // namespace

Command add_race_command(CLI::App& app) {
  auto o = std::make_shared<RaceOptions>();
  CLI::App* cmd = app.add_subcommand("race", "headless race of AI cars from a standing start; results CSV");
  o->sim.add_to(*cmd);
  o->track.add_to(*cmd);
  cmd->add_option("--opponent-car", o->opponent_cars,
                  "car file(s) for the opponents, taken in turn (repeat it, or separate with commas; default --car)")
      ->delimiter(',');
  cmd->add_option("--opponents", o->opponents, "AI cars besides the first (the field is N + 1)")
      ->capture_default_str()->check(CLI::Range(0, 39));
  cmd->add_option("--laps", o->laps, "race distance in laps")->capture_default_str()->check(CLI::Range(1, 1000));
  cmd->add_option("--grid", o->grid, "grid order by driver skill: fastest-first (as after qualifying) or fastest-last")
      ->capture_default_str()->check(CLI::IsMember({"fastest-first", "fastest-last"}));
  cmd->add_option("--seed", o->seed, "the field's skills (same seed, same field)")->capture_default_str()
      ->check(CLI::Validator(
          [](std::string& v) {  // -1 and 2^64 were taken as 2^64 - 1
            const bool digits = !v.empty() && v.size() <= 18 && v.find_first_not_of("0123456789") == std::string::npos;
            return digits ? std::string() : "must be a whole number from 0 to 999999999999999999, got " + v;
          },
          ""));
  cmd->add_option("--results", o->results,
                  "results CSV to write (default: a new race-DATE-TIME.csv in ~/.local/share/apex/results)");
  cmd->add_option("--out", o->out, "folder for one telemetry CSV per car (NAME.csv)");
  cmd->add_option("--record", o->record, "record the race into this replay file (.apexreplay; apex replay reads it)");
  cmd->add_option("--keyframe-interval", o->keyframe_interval, "[s] between the replay's keyframes")
      ->capture_default_str()->check(CLI::Range(0.001, 3600.0));
  o->session.add_to(*cmd, "every car (default race: best laps count valid laps only)");
  o->live.add_to(*cmd, true);
  o->database.add_to(*cmd);
  return [cmd, o] {
    for (const char* f : {"--spawn", "--area"})
      if (cmd->count(f) > 0) throw InputError(Error{"", 0, f, "not used by a race (the cars start on the grid)"});
    return race(*o);
  };
}

}  // namespace apex
