// apex laps: what the lap database holds. The best lap of each car (with its tyres) on each track and the newest
// sessions, with --all every lap, with --session N that session (a race's classification and its laps); --car and
// --track narrow the lists to one car file or track as they are now (by content hash: a changed file is another
// car). docs/database.md.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <system_error>

#include "app/commands.h"
#include "app/lap_recorder.h"
#include "core/error.h"
#include "io/file_bytes.h"
#include "io/car_loader.h"
#include "store/content_hash.h"
#include "track/ground.h"

namespace apex {
namespace {

struct LapsOptions {
  std::string car, track;
  bool all = false;
  int sessions = 10;
  int64_t session = 0;  ///< --session: this session's race classification
  DatabaseOptions database;
};

using Table = std::vector<std::vector<std::string>>;

// Columns padded to their widest cell, two spaces apart; the last column is not padded.
void print_table(const Table& t) {
  std::vector<size_t> w;
  for (const auto& row : t)
    for (size_t i = 0; i < row.size(); ++i) {
      if (w.size() <= i) w.push_back(0);
      w[i] = std::max(w[i], row[i].size());
    }
  for (const auto& row : t) {
    std::string line;
    for (size_t i = 0; i < row.size(); ++i) {
      line += row[i];
      if (i + 1 < row.size()) line += std::string(w[i] - row[i].size() + 2, ' ');
    }
    std::printf("%s\n", line.c_str());
  }
}

std::string seconds(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", t);
  return b;
}
std::string seconds(const std::optional<double>& t) { return t ? seconds(*t) : "-"; }

std::string sector_list(const std::vector<double>& s) {
  std::string out;
  for (double x : s) out += (out.empty() ? "" : " ") + seconds(x);
  return out.empty() ? "-" : out;
}

// --track: a mesh file, or a built-in ground's name where no file has it.
std::string track_hash(const std::string& track) {
  std::error_code ec;
  if (!std::filesystem::exists(track, ec)) {
    const std::vector<std::string> grounds = ground_names();
    if (std::find(grounds.begin(), grounds.end(), track) == grounds.end())
      throw InputError(Error{track, 0, "--track", "file not found (nor a built-in ground: flat, slope5, slope15, "
                                                  "skidpad, dragstrip)"});
    return track_record(TrackSource{"", track}).hash;
  }
  try {
    return track_record(TrackSource{track, ""}).hash;
  } catch (const DatabaseError& e) {
    throw InputError(Error{e.path(), 0, "--track", e.reason()});
  }
}

// Laps as a table, oldest first (--all, and a session's own under --session).
void print_laps(const std::vector<LapRow>& rows) {
  Table t{{"SESSION", "DATE (UTC)", "KIND", "TRACK", "TRACK#", "CAR", "CAR#", "DRIVER", "LAP", "TIME [s]", "VALID",
           "SECTORS [s]"}};
  for (const LapRow& r : rows)
    t.push_back({std::to_string(r.session), r.recorded_at, r.kind, r.track_name, short_hash(r.track_hash), r.car_name,
                 short_hash(r.car_hash), r.driver, std::to_string(r.number), seconds(r.time_s),
                 r.valid ? "yes" : "no", sector_list(r.sectors)});
  print_table(t);
}

// --session N: a race's classification as the race printed it and where its cars were when it ended, then the
// session's laps (a practice, time trial or run session has only those).
int print_session(const LapDatabase& db, int64_t session) {
  const std::vector<RaceResultRow> rows = db.results(session);
  std::vector<LapRow> laps;
  for (LapRow& r : db.laps({}))
    if (r.session == session) laps.push_back(std::move(r));
  if (rows.empty() && laps.empty())
    throw InputError(Error{"", 0, "--session", "no session " + std::to_string(session) + " in " + db.path() +
                                                   " (`apex laps` lists the sessions)"});
  if (!rows.empty()) {
    Table t{{"POS", "DRIVER", "CAR", "LAPS", "TIME [s]", "GAP [s]", "BEST [s]", "PENALTY [s]", "RESETS",
             "DISTANCE [m]", "STATUS"}};
    for (const RaceResultRow& r : rows) {
      char distance[32];
      std::snprintf(distance, sizeof distance, "%.0f", r.distance_m);
      // A car that did not take the flag: no time, no gap, DNF (the results are kept when the race ends).
      t.push_back({"P" + std::to_string(r.position), r.driver, r.car_name, std::to_string(r.laps),
                   r.finished ? seconds(r.total_time_s) : "-",
                   r.position == 1 || !r.finished ? "-" : seconds(r.gap_s), seconds(r.best_lap_s),
                   seconds(r.penalty_s), std::to_string(r.resets), distance, r.finished ? "finished" : "DNF"});
    }
    std::printf("\nrace results of session %lld:\n", static_cast<long long>(session));
    print_table(t);
  }
  if (!laps.empty()) {
    std::printf("\nlaps of session %lld, oldest first:\n", static_cast<long long>(session));
    print_laps(laps);
  }
  return 0;
}

int laps(const LapsOptions& o) {
  LapFilter f;
  std::string narrowed;
  if (!o.car.empty()) {
    const CarParams car = load_car(o.car);
    try {
      f.car_hash = car_record(car).hash;
    } catch (const DatabaseError& e) {
      throw InputError(Error{e.path(), 0, "--car", e.reason()});
    }
    narrowed += " for " + car.name + " (" + short_hash(f.car_hash) + ")";
  }
  if (!o.track.empty()) {
    f.track_hash = track_hash(o.track);
    narrowed += " on " + o.track + " (" + short_hash(f.track_hash) + ")";
  }
  std::string path;
  try {
    path = o.database.path();
  } catch (const DatabaseError& e) {
    std::fprintf(stderr, "apex laps: %s\n", e.what());
    return 1;
  }
  std::error_code ec;
  if (path.rfind("file:", 0) != 0 && !std::filesystem::exists(path, ec)) {
    std::printf("no laps recorded yet (%s does not exist)\n", path.c_str());
    return 0;
  }
  if (is_directory(path))
    throw InputError(Error{path, 0, "--database", "is a directory: give the database file (" + path + "/apex.sqlite?)"});
  std::unique_ptr<const LapDatabase> opened;
  try {
    opened = std::make_unique<const LapDatabase>(path);
  } catch (const DatabaseError& e) {  // not a lap database (or not SQLite at all): the file given is the problem
    if (e.busy()) {
      std::fprintf(stderr, "apex laps: %s\n", e.what());
      return 1;
    }
    throw InputError(Error{path, 0, "--database", "cannot open it as a lap database: " + e.reason()});
  }
  const LapDatabase& db = *opened;
  try {
    std::printf("lap database %s (schema version %d)\n", path.c_str(), db.schema_version());
    if (o.session > 0) return print_session(db, o.session);
    if (o.all) {
      const std::vector<LapRow> rows = db.laps(f);
      if (rows.empty()) {
        std::printf("no laps recorded yet%s\n", narrowed.c_str());
        return 0;
      }
      std::printf("\nevery lap%s, oldest first:\n", narrowed.c_str());
      print_laps(rows);
      return 0;
    }
    const std::vector<BestLapRow> best = db.best_laps(f);
    if (best.empty()) {
      std::printf("no laps recorded yet%s\n", narrowed.c_str());
    } else {
      Table t{{"TRACK", "TRACK#", "CAR", "CAR#", "BEST [s]", "LAPS", "DRIVER", "SESSION", "DATE (UTC)", "CAR FILE"}};
      for (const BestLapRow& r : best)
        t.push_back({r.track_name, short_hash(r.track_hash), r.car_name, short_hash(r.car_hash), seconds(r.best_s),
                     std::to_string(r.laps), r.best_driver, std::to_string(r.best_session), r.best_at,
                     std::filesystem::path(r.car_file).filename().string()});
      std::printf("\nbest laps%s (CAR# is the car file with its tyre files, TRACK# the track's files):\n",
                  narrowed.c_str());
      print_table(t);
    }
    const std::vector<SessionRow> sessions = db.sessions(f, o.sessions);
    if (!sessions.empty()) {
      Table t{{"SESSION", "STARTED (UTC)", "KIND", "TRACK", "TRACK#", "LAPS", "DRIVERS", "BEST [s]", "RESULTS",
               "STEP", "SOLVER", "APEX"}};
      for (const SessionRow& r : sessions) {
        char step[48];
        std::snprintf(step, sizeof step, "%.0f Hz x %d", r.rate_hz, r.substeps);
        t.push_back({std::to_string(r.id), r.started_at, r.kind, r.track_name, short_hash(r.track_hash),
                     std::to_string(r.laps), std::to_string(r.cars), seconds(r.best_s),
                     r.results > 0 ? std::to_string(r.results) + " cars" : "-", step, r.solver, r.apex_version});
      }
      std::printf("\nnewest sessions%s (a race's results: apex laps --session N):\n", narrowed.c_str());
      print_table(t);
    }
  } catch (const DatabaseError& e) {
    std::fprintf(stderr, "apex laps: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace

Command add_laps_command(CLI::App& app) {
  auto o = std::make_shared<LapsOptions>();
  CLI::App* cmd = app.add_subcommand("laps", "best laps, sessions and every lap from the lap database (SQLite)");
  cmd->add_option("--car", o->car, "only this car file (as it is now, with its tyre files)");
  cmd->add_option("--track", o->track, "only this track (mesh file as it is now, or a built-in ground's name)");
  CLI::Option* all = cmd->add_flag("--all", o->all, "every lap, oldest first, instead of the best laps and sessions");
  cmd->add_option("--session", o->session,
                  "this session (its number in the list): a race's classification, and its laps")
      ->check(CLI::Range(int64_t{1}, std::numeric_limits<int64_t>::max()));
  cmd->add_option("--sessions", o->sessions, "how many of the newest sessions to list")->capture_default_str()
      ->check(CLI::Range(0, 1000000))->excludes(all);
  o->database.add_to(*cmd);
  return [o, cmd] {
    // One session's classification is the whole of it: the lists' filters would be ignored without a word.
    if (cmd->count("--session"))
      for (const char* f : {"--car", "--track", "--all", "--sessions"})
        if (cmd->count(f)) throw InputError(Error{"", 0, f, "not used with --session (it shows that session whole)"});
    return laps(*o);
  };
}

}  // namespace apex
