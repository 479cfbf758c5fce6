#include "app/lap_recorder.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <system_error>

#include "app/sim_options.h"
#include "io/track_sidecar.h"
#include "store/content_hash.h"

#ifndef APEX_VERSION
#define APEX_VERSION "unknown"
#endif

namespace apex {
namespace {

namespace fs = std::filesystem;

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

// A path for the database's columns: absolute, so that a file recorded from one folder reads the same from another.
std::string absolute_text(const std::string& p) {
  std::error_code ec;
  const fs::path a = fs::absolute(p, ec);
  return ec ? p : a.lexically_normal().string();
}

bool is_uri(const std::string& p) { return p.rfind("file:", 0) == 0; }

// Makes the default file's folder; a folder that exists is fine. Throws DatabaseError with the system's reason.
void make_folder_for(const std::string& path) {
  const fs::path dir = fs::path(path).parent_path();
  std::error_code ec;
  if (dir.empty() || fs::is_directory(dir, ec)) return;
  fs::create_directories(dir, ec);
  if (ec) throw DatabaseError(path, "cannot create its folder " + dir.string() + ": " + ec.message());
}

}  // namespace

void DatabaseOptions::add_to(CLI::App& cmd) {
  cmd.add_option("--database", file,
                 "lap database (SQLite; default $APEX_DATABASE, else $XDG_DATA_HOME/apex/apex.sqlite, "
                 "~/.local/share/apex/apex.sqlite; docs/database.md)");
}

std::string DatabaseOptions::path(bool* is_default) const {
  if (is_default) *is_default = false;
  if (!file.empty()) return file;
  if (const std::string e = env("APEX_DATABASE"); !e.empty()) return e;
  if (is_default) *is_default = true;
  if (const std::string x = env("XDG_DATA_HOME"); !x.empty() && fs::path(x).is_absolute())
    return (fs::path(x) / "apex" / "apex.sqlite").string();
  if (const std::string h = env("HOME"); !h.empty())
    return (fs::path(h) / ".local" / "share" / "apex" / "apex.sqlite").string();
  throw DatabaseError("apex.sqlite", "neither HOME nor XDG_DATA_HOME is set, so the lap database has no home "
                                     "(--database FILE or APEX_DATABASE names one)");
}

CarRecord car_record(const CarParams& car) {
  CarRecord r;
  ContentHasher h;
  h.add_file("car", car.source_file);
  std::string tires;
  for (const char* axle : {"front", "rear"}) {
    const TireParams& t = std::string(axle) == "front" ? car.front_tire : car.rear_tire;
    h.add_file(std::string(axle) + " tire", t.source_file);
    if (!tires.empty()) tires += " ";
    tires += std::string(axle) + "=" + absolute_text(t.source_file);
    if (!t.tir_file.empty() && t.tir_file != t.source_file) {  // a tyre TOML naming a .tir: both make the tyre
      h.add_file(std::string(axle) + " tir", t.tir_file);
      tires += " (" + absolute_text(t.tir_file) + ")";
    }
  }
  r.hash = h.hex();
  r.name = car.name;
  r.file = absolute_text(car.source_file);
  r.tire_files = tires;
  return r;
}

TrackRecord track_record(const TrackSource& t) {
  TrackRecord r;
  r.name = t.name;
  ContentHasher h;
  if (t.mesh_file.empty()) {
    // Built-in grounds are made by code (track/ground.cpp): the name is all there is to tell them apart.
    h.add("built-in ground", t.name);
  } else {
    h.add_file("mesh", t.mesh_file);
    std::error_code ec;
    const std::string sidecar = sidecar_path(t.mesh_file);
    if (fs::is_regular_file(sidecar, ec)) h.add_file("sidecar", sidecar);
    // A .gltf keeps its geometry in a buffer file beside it (the shipped tracks' STEM.bin).
    const auto add_mesh_buffer = [&](const std::string& mesh) {
      fs::path bin = fs::path(mesh);
      if (bin.extension() == ".gltf" && fs::is_regular_file(bin.replace_extension(".bin"), ec))
        h.add_file("buffer", bin.string());
    };
    add_mesh_buffer(t.mesh_file);
    // What a sidecar names is part of the track: the road mesh of a sidecar given as the track, a terrain's height
    // map (a changed height map is a different track).
    if (fs::is_regular_file(sidecar, ec)) {
      const TrackSidecar s = load_track_sidecar(sidecar);
      if (!s.mesh.empty()) h.add_file("road mesh", s.mesh), add_mesh_buffer(s.mesh);
      if (s.terrain) h.add_file("height map", s.terrain->heightmap);
    }
    r.file = absolute_text(t.mesh_file);
  }
  r.hash = h.hex();
  return r;
}

SessionRecord session_record(const std::string& kind, const SimOptions& sim) {
  SessionRecord s;
  s.kind = kind;
  s.rate_hz = sim.hz;
  s.substeps = sim.substeps;
  s.solver = sim.solver;
  s.apex_version = APEX_VERSION;
  return s;
}

LapRecorder::LapRecorder(const DatabaseOptions& options, const SessionRecord& session, const TrackSource& track,
                         int busy_ms)
    : session_record_(session) {
  std::string path = options.file.empty() ? "apex.sqlite" : options.file;
  try {
    bool is_default = false;
    path = options.path(&is_default);
    if (is_default) make_folder_for(path);
    if (!is_default && !is_uri(path)) {
      // SQLite's own words for a missing folder are "unable to open database file".
      const fs::path dir = fs::path(path).parent_path();
      std::error_code ec;
      if (!dir.empty() && !fs::is_directory(dir, ec))
        throw DatabaseError(path, "its folder " + dir.string() + " does not exist");
    }
    track_ = track_record(track);
    // Opening reads the schema version under a shared lock (a lock held elsewhere shows here, after busy_ms) and
    // migrates an older file; a file this process may only read is reported now, before the session.
    db_ = std::make_unique<LapDatabase>(path, false, busy_ms);
    if (db_->read_only()) throw DatabaseError(path, "the database is read-only");
  } catch (const DatabaseError& e) {
    stop(e, "laps of this session are not saved");
  }
}

LapRecorder::~LapRecorder() = default;

void LapRecorder::stop(const DatabaseError& e, const std::string& lost) {
  std::fprintf(stderr, "apex: warning: %s (%s)\n", e.what(), lost.c_str());
  std::fflush(stderr);
  db_.reset();
}

int LapRecorder::car(const CarParams& car) {
  if (!db_) return -1;
  try {
    cars_.push_back(car_record(car));
    car_ids_.push_back(0);
    return static_cast<int>(cars_.size()) - 1;
  } catch (const DatabaseError& e) {
    stop(e, "laps of this session are not saved");
    return -1;
  }
}

int64_t LapRecorder::car_id(int car) {
  if (session_ == 0) session_ = db_->begin_session(session_record_, db_->track(track_));
  int64_t& id = car_ids_.at(static_cast<size_t>(car));
  if (id == 0) id = db_->car(cars_.at(static_cast<size_t>(car)));
  return id;
}

int64_t LapRecorder::lap(int car, const std::string& driver, const LapTime& lap) {
  if (!db_ || car < 0) return 0;
  LapRecord r;
  r.driver = driver;
  r.number = lap.number;
  r.time_s = lap.time;
  if (lap.sectors.size() > 1) r.sectors = lap.sectors;  // one "sector" is the lap itself: no sector gates
  r.valid = lap.valid;  // the session's track limits (sim/track_limits.h)
  try {
    const int64_t id = car_id(car);  // writes the session's row first when this is its first lap
    return db_->add_lap(session_, id, r);
  } catch (const DatabaseError& e) {
    stop(e, "lap " + std::to_string(lap.number) + " of " + driver + " and the laps after it are not saved");
    return 0;
  }
}

std::optional<GhostRecord> LapRecorder::ghost(int car) {
  if (!db_ || car < 0) return std::nullopt;
  try {
    return db_->ghost(cars_.at(static_cast<size_t>(car)).hash, track_.hash);
  } catch (const DatabaseError& e) {
    stop(e, "laps of this session are not saved");
    return std::nullopt;
  }
}

bool LapRecorder::save_ghost(int64_t lap_id, double sample_hz, const std::string& samples) {
  if (!db_ || lap_id <= 0) return false;
  try {
    return db_->save_ghost(lap_id, sample_hz, samples);
  } catch (const DatabaseError& e) {
    stop(e, "the ghost and the laps after it are not saved");
    return false;
  }
}

void LapRecorder::results(const std::vector<int>& car_of, const std::vector<RaceStanding>& standings) {
  if (!db_) return;
  std::map<int, std::vector<ResultRecord>> rows_of;  // by car file: the rows of its cars
  for (const RaceStanding& s : standings) {
    const size_t k = static_cast<size_t>(s.car);
    const int car = k < car_of.size() ? car_of[k] : -1;
    if (car < 0) return;  // not recording
    ResultRecord r;
    r.position = s.position;
    r.driver = s.name;
    r.finished = s.finished;
    r.laps = s.laps;
    r.total_time_s = s.total_time;
    r.best_lap_s = s.best_lap;
    r.gap_s = s.gap;
    r.distance_m = s.distance;
    r.resets = s.resets;
    r.penalty_s = s.penalty;
    rows_of[car].push_back(r);
  }
  try {
    for (const auto& [car, rows] : rows_of) {
      const int64_t id = car_id(car);
      db_->add_results(session_, id, rows);
    }
  } catch (const DatabaseError& e) {
    stop(e, "the race results are not saved");
  }
}

}  // namespace apex
