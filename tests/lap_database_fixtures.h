// What the lap database tests share (tests/test_lap_database*.cpp): a temporary folder, raw SQLite access as
// another program would have, and the records the tests write.
#pragma once
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <string>

#include "store/lap_database.h"

namespace apex {
namespace lapdb_test {
namespace fs = std::filesystem;

inline std::string source_path(const std::string& rel) { return std::string(APEX_SOURCE_DIR) + "/" + rel; }

inline std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct TempDir {
  fs::path path;
  TempDir() {
    char tmpl[] = "/tmp/apex_lapdb_XXXXXX";
    path = mkdtemp(tmpl);
  }
  ~TempDir() {
    std::error_code ec;
    fs::permissions(path, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path, ec);
  }
};

// Raw SQLite, as another program (or another apex) would hold the file.
struct RawDb {
  sqlite3* db = nullptr;
  explicit RawDb(const fs::path& p) { EXPECT_EQ(sqlite3_open(p.c_str(), &db), SQLITE_OK); }
  ~RawDb() { sqlite3_close(db); }
  void exec(const std::string& sql) {
    char* err = nullptr;
    EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err), SQLITE_OK) << sql << ": " << (err ? err : "");
    sqlite3_free(err);
  }
  int integer(const std::string& sql) {
    sqlite3_stmt* s = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr), SQLITE_OK) << sql;
    const int v = sqlite3_step(s) == SQLITE_ROW ? sqlite3_column_int(s, 0) : -1;
    sqlite3_finalize(s);
    return v;
  }
  /// The first column of the first row; nullopt for NULL or no row.
  std::optional<double> real(const std::string& sql) {
    sqlite3_stmt* s = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr), SQLITE_OK) << sql;
    std::optional<double> v;
    if (sqlite3_step(s) == SQLITE_ROW && sqlite3_column_type(s, 0) != SQLITE_NULL) v = sqlite3_column_double(s, 0);
    sqlite3_finalize(s);
    return v;
  }
};

inline SessionRecord session(const char* kind = "run") {
  SessionRecord s;
  s.kind = kind;
  s.rate_hz = 250.0;
  s.solver = "world";
  s.apex_version = "test";
  return s;
}

inline CarRecord some_car(const std::string& hash) {
  return CarRecord{hash, "Test Car", "/cars/test.toml", "front=a rear=b"};
}

inline LapRecord lap(int n, double t) {
  LapRecord l;
  l.driver = "lap driver";
  l.number = n;
  l.time_s = t;
  return l;
}


// ---- Released schemas, as copies (tests/test_lap_database_migration.cpp) ----

// The version-1 layout exactly as the first apex lap database wrote it (a copy, on purpose: the test must fail if
// the code's version-1 step were ever edited instead of a new step added).
inline constexpr const char* kVersion1 = R"sql(
CREATE TABLE cars (id INTEGER PRIMARY KEY, hash TEXT NOT NULL UNIQUE, name TEXT NOT NULL, file TEXT NOT NULL,
                   tire_files TEXT NOT NULL);
CREATE TABLE tracks (id INTEGER PRIMARY KEY, hash TEXT NOT NULL UNIQUE, name TEXT NOT NULL, file TEXT NOT NULL);
CREATE TABLE sessions (id INTEGER PRIMARY KEY,
                       kind TEXT NOT NULL CHECK (kind IN ('practice', 'time_trial', 'race', 'run')),
                       started_at TEXT NOT NULL, track_id INTEGER NOT NULL REFERENCES tracks(id),
                       rate_hz REAL NOT NULL, solver TEXT NOT NULL, apex_version TEXT NOT NULL);
CREATE TABLE laps (id INTEGER PRIMARY KEY, session_id INTEGER NOT NULL REFERENCES sessions(id),
                   car_id INTEGER NOT NULL REFERENCES cars(id), driver TEXT NOT NULL, number INTEGER NOT NULL,
                   time_s REAL NOT NULL, recorded_at TEXT NOT NULL);
INSERT INTO cars VALUES (1, '0123456789abcdef', 'Old Car', '/old/car.toml', 'front=f rear=r');
INSERT INTO tracks VALUES (1, 'fedcba9876543210', 'Old Track', '/old/track.gltf');
INSERT INTO sessions VALUES (1, 'practice', '2026-01-02T03:04:05Z', 1, 60.0, 'quick:20', '0.0.9');
INSERT INTO laps VALUES (1, 1, 1, 'you', 1, 88.125, '2026-01-02T03:05:33Z');
PRAGMA application_id = 1634760812;
PRAGMA user_version = 1;
)sql";

// A file of an older schema, as that apex left it: `steps` (kVersion1, then the released steps' copies) in order.
inline fs::path older_database(const TempDir& d, const char* name, std::initializer_list<const char*> steps) {
  const fs::path path = d.path / name;
  RawDb raw(path);
  for (const char* sql : steps) raw.exec(sql);
  return path;
}

// The version 2 step as released (its own copy, like kVersion1: a released step is never edited).
inline constexpr const char* kVersion2Step = R"sql(
ALTER TABLE sessions ADD COLUMN substeps INTEGER NOT NULL DEFAULT 1;
ALTER TABLE laps ADD COLUMN valid INTEGER NOT NULL DEFAULT 1 CHECK (valid IN (0, 1));
CREATE TABLE sectors (lap_id INTEGER NOT NULL REFERENCES laps(id), number INTEGER NOT NULL, time_s REAL NOT NULL,
                      PRIMARY KEY (lap_id, number));
CREATE TABLE results (session_id INTEGER NOT NULL REFERENCES sessions(id), car_id INTEGER NOT NULL REFERENCES cars(id),
                      position INTEGER NOT NULL, driver TEXT NOT NULL, finished INTEGER NOT NULL CHECK (finished IN (0, 1)),
                      laps INTEGER NOT NULL, total_time_s REAL NOT NULL, best_lap_s REAL, gap_s REAL NOT NULL,
                      distance_m REAL NOT NULL, resets INTEGER NOT NULL, PRIMARY KEY (session_id, position));
CREATE INDEX laps_by_session ON laps(session_id);
CREATE INDEX laps_by_car ON laps(car_id);
CREATE INDEX sessions_by_track ON sessions(track_id);
INSERT INTO laps VALUES (2, 1, 1, 'you', 2, 87.25, '2026-01-02T03:07:00Z', 0);
PRAGMA user_version = 2;
)sql";

// The version 3 step as released (its own copy), and a race result of that version (a penalty only in its total
// and gap: no column of its own).
inline constexpr const char* kVersion3Step = R"sql(
CREATE TABLE ghosts (car_id INTEGER NOT NULL REFERENCES cars(id), track_id INTEGER NOT NULL REFERENCES tracks(id),
                     lap_id INTEGER NOT NULL UNIQUE REFERENCES laps(id), sample_hz REAL NOT NULL CHECK (sample_hz > 0),
                     samples BLOB NOT NULL, PRIMARY KEY (car_id, track_id));
INSERT INTO results VALUES (1, 1, 1, 'you', 1, 2, 180.625, 87.25, 0.0, 7400.0, 0);
PRAGMA user_version = 3;
)sql";

}  // namespace lapdb_test
}  // namespace apex
