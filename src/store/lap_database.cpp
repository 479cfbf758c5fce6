#include "store/lap_database.h"

#include <cstdlib>
#include <sstream>

#include "store/sqlite.h"

namespace apex {
namespace {

// The migration steps, in order: step i takes a database at version i to version i + 1 (version 0 is an empty
// file). A released step is never edited: a change to the layout is a new step at the end, and kSchemaVersion
// moves with it. docs/database.md lists what each version holds.
struct Migration {
  int to_version;
  const char* sql;
};
constexpr Migration kMigrations[] = {
    {1, R"sql(
CREATE TABLE cars (
  id INTEGER PRIMARY KEY,
  hash TEXT NOT NULL UNIQUE,
  name TEXT NOT NULL,
  file TEXT NOT NULL,
  tire_files TEXT NOT NULL
);
CREATE TABLE tracks (
  id INTEGER PRIMARY KEY,
  hash TEXT NOT NULL UNIQUE,
  name TEXT NOT NULL,
  file TEXT NOT NULL
);
CREATE TABLE sessions (
  id INTEGER PRIMARY KEY,
  kind TEXT NOT NULL CHECK (kind IN ('practice', 'time_trial', 'race', 'run')),
  started_at TEXT NOT NULL,
  track_id INTEGER NOT NULL REFERENCES tracks(id),
  rate_hz REAL NOT NULL,
  solver TEXT NOT NULL,
  apex_version TEXT NOT NULL
);
CREATE TABLE laps (
  id INTEGER PRIMARY KEY,
  session_id INTEGER NOT NULL REFERENCES sessions(id),
  car_id INTEGER NOT NULL REFERENCES cars(id),
  driver TEXT NOT NULL,
  number INTEGER NOT NULL,
  time_s REAL NOT NULL,
  recorded_at TEXT NOT NULL
);
)sql"},
    // Version 2: sector splits, the lap's validity (track limits), the substeps of a session, race results, and
    // the indexes the best-lap query walks.
    {2, R"sql(
ALTER TABLE sessions ADD COLUMN substeps INTEGER NOT NULL DEFAULT 1;
ALTER TABLE laps ADD COLUMN valid INTEGER NOT NULL DEFAULT 1 CHECK (valid IN (0, 1));
CREATE TABLE sectors (
  lap_id INTEGER NOT NULL REFERENCES laps(id),
  number INTEGER NOT NULL,
  time_s REAL NOT NULL,
  PRIMARY KEY (lap_id, number)
);
CREATE TABLE results (
  session_id INTEGER NOT NULL REFERENCES sessions(id),
  car_id INTEGER NOT NULL REFERENCES cars(id),
  position INTEGER NOT NULL,
  driver TEXT NOT NULL,
  finished INTEGER NOT NULL CHECK (finished IN (0, 1)),
  laps INTEGER NOT NULL,
  total_time_s REAL NOT NULL,
  best_lap_s REAL,
  gap_s REAL NOT NULL,
  distance_m REAL NOT NULL,
  resets INTEGER NOT NULL,
  PRIMARY KEY (session_id, position)
);
CREATE INDEX laps_by_session ON laps(session_id);
CREATE INDEX laps_by_car ON laps(car_id);
CREATE INDEX sessions_by_track ON sessions(track_id);
)sql"},
    // Version 3: the ghost of each car on each track, the sampled trajectory of its fastest valid lap that has one
    // (apex drive samples the laps it times; sim/ghost.h holds the samples' layout).
    {3, R"sql(
CREATE TABLE ghosts (
  car_id INTEGER NOT NULL REFERENCES cars(id),
  track_id INTEGER NOT NULL REFERENCES tracks(id),
  lap_id INTEGER NOT NULL UNIQUE REFERENCES laps(id),
  sample_hz REAL NOT NULL CHECK (sample_hz > 0),
  samples BLOB NOT NULL,
  PRIMARY KEY (car_id, track_id)
);
)sql"},
    // Version 4: each result's time penalties (a jump start, docs/racing.md), which total_time_s and gap_s already
    // have in them. NULL in the rows of an older file: their penalty was not kept.
    {4, R"sql(
ALTER TABLE results ADD COLUMN penalty_s REAL CHECK (penalty_s >= 0);
)sql"},
};
static_assert(sizeof kMigrations / sizeof kMigrations[0] == LapDatabase::kSchemaVersion,
              "one migration step per schema version");

int pragma_int(sqlite::Connection& db, const char* name) {
  sqlite::Statement s = db.prepare(std::string("PRAGMA ") + name);
  return s.step() ? static_cast<int>(s.integer(0)) : 0;
}

// The filter's two parameters, ?1 the car's hash and ?2 the track's, each "" for all.
constexpr const char* kFilter = "(?1 = '' OR cars.hash = ?1) AND (?2 = '' OR tracks.hash = ?2)";

std::vector<double> parse_list(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) v.push_back(std::strtod(item.c_str(), nullptr));
  return v;
}

// "2026-12-17T21:40:05Z" -> "2026-12-17 21:40".
std::string minute(const std::string& iso) {
  std::string s = iso.substr(0, 16);
  if (s.size() > 10 && s[10] == 'T') s[10] = ' ';
  return s;
}

}  // namespace

LapDatabase::LapDatabase(const std::string& path, bool read_only, int busy_ms)
    : db_(std::make_unique<sqlite::Connection>(path, read_only, busy_ms)) {
  migrate();
  db_->exec("PRAGMA foreign_keys = ON");
}

LapDatabase::~LapDatabase() = default;

const std::string& LapDatabase::path() const { return db_->path(); }
bool LapDatabase::read_only() const { return db_->read_only(); }

void LapDatabase::migrate() {
  // Read before anything is written: a file from a newer apex, or another program's, is left exactly as it is.
  const auto check = [this](int version, int app_id) {
    if (app_id != 0 && app_id != kApplicationId)
      throw DatabaseError(path(), "not an apex lap database (its application_id is " + std::to_string(app_id) +
                                      "): not touched");
    if (version > kSchemaVersion)
      throw DatabaseError(path(), "written by a newer apex (schema version " + std::to_string(version) +
                                      "; this apex knows versions up to " + std::to_string(kSchemaVersion) +
                                      "): not touched");
  };
  version_ = pragma_int(*db_, "user_version");
  check(version_, pragma_int(*db_, "application_id"));
  if (version_ == kSchemaVersion) return;
  if (version_ == 0) {
    sqlite::Statement tables = db_->prepare("SELECT count(*) FROM sqlite_master");
    if (tables.step() && tables.integer(0) > 0 && pragma_int(*db_, "application_id") != kApplicationId)
      throw DatabaseError(path(), "not an apex lap database (it has tables but no apex schema version): not touched");
  }
  if (db_->read_only())
    throw DatabaseError(path(), "schema version " + std::to_string(version_) + " needs migrating to " +
                                    std::to_string(kSchemaVersion) + ", and the file is open read-only");
  sqlite::Transaction tx(*db_);
  // Again under the write lock: another apex may have migrated it between the first read and the lock.
  version_ = pragma_int(*db_, "user_version");
  check(version_, pragma_int(*db_, "application_id"));
  for (const Migration& m : kMigrations) {
    if (m.to_version <= version_) continue;
    try {
      db_->exec(m.sql);
    } catch (const DatabaseError& e) {
      throw DatabaseError(path(), "migrating schema version " + std::to_string(m.to_version - 1) + " to " +
                                      std::to_string(m.to_version) + ": " + e.reason(), e.busy());
    }
  }
  db_->exec("PRAGMA user_version = " + std::to_string(kSchemaVersion));
  db_->exec("PRAGMA application_id = " + std::to_string(kApplicationId));
  tx.commit();
  version_ = kSchemaVersion;
}

int64_t LapDatabase::car(const CarRecord& c) {
  sqlite::Statement s = db_->prepare(
      "INSERT INTO cars (hash, name, file, tire_files) VALUES (?1, ?2, ?3, ?4) "
      "ON CONFLICT (hash) DO UPDATE SET name = excluded.name, file = excluded.file, tire_files = excluded.tire_files "
      "RETURNING id");
  s.bind(1, c.hash).bind(2, c.name).bind(3, c.file).bind(4, c.tire_files);
  if (!s.step()) throw DatabaseError(path(), "no id returned for car " + c.name);
  const int64_t id = s.integer(0);
  s.run();
  return id;
}

int64_t LapDatabase::track(const TrackRecord& t) {
  sqlite::Statement s = db_->prepare(
      "INSERT INTO tracks (hash, name, file) VALUES (?1, ?2, ?3) "
      "ON CONFLICT (hash) DO UPDATE SET name = excluded.name, file = excluded.file RETURNING id");
  s.bind(1, t.hash).bind(2, t.name).bind(3, t.file);
  if (!s.step()) throw DatabaseError(path(), "no id returned for track " + t.name);
  const int64_t id = s.integer(0);
  s.run();
  return id;
}

int64_t LapDatabase::begin_session(const SessionRecord& r, int64_t track_id) {
  sqlite::Statement s = db_->prepare(
      "INSERT INTO sessions (kind, started_at, track_id, rate_hz, substeps, solver, apex_version) "
      "VALUES (?1, strftime('%Y-%m-%dT%H:%M:%SZ', 'now'), ?2, ?3, ?4, ?5, ?6)");
  s.bind(1, r.kind).bind(2, track_id).bind(3, r.rate_hz).bind(4, r.substeps).bind(5, r.solver).bind(6, r.apex_version);
  s.run();
  return db_->last_insert_id();
}

int64_t LapDatabase::add_lap(int64_t session, int64_t car_id, const LapRecord& lap) {
  sqlite::Transaction tx(*db_);
  sqlite::Statement s = db_->prepare(
      "INSERT INTO laps (session_id, car_id, driver, number, time_s, valid, recorded_at) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))");
  s.bind(1, session).bind(2, car_id).bind(3, lap.driver).bind(4, lap.number).bind(5, lap.time_s)
      .bind(6, lap.valid ? 1 : 0);
  s.run();
  const int64_t lap_id = db_->last_insert_id();
  sqlite::Statement sec = db_->prepare("INSERT INTO sectors (lap_id, number, time_s) VALUES (?1, ?2, ?3)");
  for (size_t i = 0; i < lap.sectors.size(); ++i) {
    sec.reset();
    sec.bind(1, lap_id).bind(2, static_cast<int64_t>(i + 1)).bind(3, lap.sectors[i]);
    sec.run();
  }
  tx.commit();
  return lap_id;
}

bool LapDatabase::save_ghost(int64_t lap_id, double sample_hz, const std::string& samples) {
  // Inserted for a valid lap; over the pair's ghost only when the lap is faster (the WHERE of the upsert).
  sqlite::Transaction tx(*db_);
  sqlite::Statement s = db_->prepare(R"sql(
INSERT INTO ghosts (car_id, track_id, lap_id, sample_hz, samples)
SELECT laps.car_id, sessions.track_id, laps.id, ?2, ?3
FROM laps JOIN sessions ON sessions.id = laps.session_id WHERE laps.id = ?1 AND laps.valid
ON CONFLICT (car_id, track_id) DO UPDATE SET lap_id = excluded.lap_id, sample_hz = excluded.sample_hz,
                                             samples = excluded.samples
WHERE (SELECT time_s FROM laps WHERE id = excluded.lap_id) < (SELECT time_s FROM laps WHERE id = ghosts.lap_id))sql");
  s.bind(1, lap_id).bind(2, sample_hz).bind_blob(3, samples);
  s.run();
  const bool saved = db_->changes() > 0;
  tx.commit();
  return saved;
}

std::optional<GhostRecord> LapDatabase::ghost(const std::string& car_hash, const std::string& track_hash) const {
  sqlite::Statement s = db_->prepare(R"sql(
SELECT ghosts.lap_id, laps.time_s, ghosts.sample_hz, ghosts.samples
FROM ghosts JOIN laps ON laps.id = ghosts.lap_id JOIN cars ON cars.id = ghosts.car_id
     JOIN tracks ON tracks.id = ghosts.track_id
WHERE cars.hash = ?1 AND tracks.hash = ?2 AND laps.valid)sql");
  s.bind(1, car_hash).bind(2, track_hash);
  if (!s.step()) return std::nullopt;
  GhostRecord g;
  g.lap_id = s.integer(0);
  g.lap_time_s = s.real(1);
  g.sample_hz = s.real(2);
  g.samples = s.blob(3);
  return g;
}

void LapDatabase::add_results(int64_t session, int64_t car_id, const std::vector<ResultRecord>& results) {
  sqlite::Transaction tx(*db_);
  sqlite::Statement s = db_->prepare(
      "INSERT INTO results (session_id, car_id, position, driver, finished, laps, total_time_s, best_lap_s, gap_s, "
      "distance_m, resets, penalty_s) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12)");
  for (const ResultRecord& r : results) {
    s.reset();
    s.bind(1, session).bind(2, car_id).bind(3, r.position).bind(4, r.driver).bind(5, r.finished ? 1 : 0)
        .bind(6, r.laps).bind(7, r.total_time_s).bind(8, r.best_lap_s).bind(9, r.gap_s).bind(10, r.distance_m)
        .bind(11, r.resets).bind(12, r.penalty_s);
    s.run();
  }
  tx.commit();
}

std::vector<BestLapRow> LapDatabase::best_laps(const LapFilter& f) const {
  // Per car and track, the laps ranked valid first, then by time (then the earliest): rank 1 is the best lap,
  // or, where no lap is valid, the fastest invalid one (shown without a best time).
  sqlite::Statement s = db_->prepare(std::string(R"sql(
WITH ranked AS (
  SELECT laps.*, sessions.track_id,
         ROW_NUMBER() OVER (PARTITION BY laps.car_id, sessions.track_id
                            ORDER BY laps.valid DESC, laps.time_s, laps.id) AS pos,
         COUNT(*) OVER (PARTITION BY laps.car_id, sessions.track_id) AS n
  FROM laps JOIN sessions ON sessions.id = laps.session_id)
SELECT cars.name, cars.hash, tracks.name, tracks.hash, CASE WHEN ranked.valid THEN ranked.time_s END,
       ranked.recorded_at, ranked.driver, ranked.session_id, ranked.n, cars.file
FROM ranked JOIN cars ON cars.id = ranked.car_id JOIN tracks ON tracks.id = ranked.track_id
WHERE ranked.pos = 1 AND )sql") + kFilter + R"sql(
ORDER BY tracks.name, tracks.hash, ranked.valid DESC, ranked.time_s, cars.name)sql");
  s.bind(1, f.car_hash).bind(2, f.track_hash);
  std::vector<BestLapRow> rows;
  while (s.step()) {
    BestLapRow r;
    r.car_name = s.text(0), r.car_hash = s.text(1), r.track_name = s.text(2), r.track_hash = s.text(3);
    r.best_s = s.maybe_real(4);
    r.best_at = minute(s.text(5));
    r.best_driver = s.text(6);
    r.best_session = s.integer(7);
    r.laps = static_cast<int>(s.integer(8));
    r.car_file = s.text(9);
    rows.push_back(std::move(r));
  }
  return rows;
}

std::vector<SessionRow> LapDatabase::sessions(const LapFilter& f, int limit) const {
  sqlite::Statement s = db_->prepare(R"sql(
SELECT sessions.id, sessions.kind, sessions.started_at, tracks.name, tracks.hash, sessions.solver,
       sessions.apex_version, sessions.rate_hz, sessions.substeps,
       (SELECT COUNT(*) FROM laps WHERE laps.session_id = sessions.id),
       (SELECT COUNT(DISTINCT laps.driver) FROM laps WHERE laps.session_id = sessions.id),
       (SELECT COUNT(*) FROM results WHERE results.session_id = sessions.id),
       (SELECT MIN(laps.time_s) FROM laps WHERE laps.session_id = sessions.id AND laps.valid)
FROM sessions JOIN tracks ON tracks.id = sessions.track_id
WHERE (?2 = '' OR tracks.hash = ?2)
  AND (?1 = '' OR EXISTS (SELECT 1 FROM laps JOIN cars ON cars.id = laps.car_id
                          WHERE laps.session_id = sessions.id AND cars.hash = ?1))
ORDER BY sessions.id DESC LIMIT ?3)sql");
  s.bind(1, f.car_hash).bind(2, f.track_hash).bind(3, limit);
  std::vector<SessionRow> rows;
  while (s.step()) {
    SessionRow r;
    r.id = s.integer(0);
    r.kind = s.text(1), r.started_at = minute(s.text(2)), r.track_name = s.text(3), r.track_hash = s.text(4);
    r.solver = s.text(5), r.apex_version = s.text(6);
    r.rate_hz = s.real(7);
    r.substeps = static_cast<int>(s.integer(8));
    r.laps = static_cast<int>(s.integer(9));
    r.cars = static_cast<int>(s.integer(10));
    r.results = static_cast<int>(s.integer(11));
    r.best_s = s.maybe_real(12);
    rows.push_back(std::move(r));
  }
  return rows;
}

std::vector<RaceResultRow> LapDatabase::results(int64_t session) const {
  sqlite::Statement s = db_->prepare(R"sql(
SELECT results.position, results.driver, cars.name, results.finished, results.laps, results.total_time_s,
       results.best_lap_s, results.gap_s, results.distance_m, results.resets, results.penalty_s
FROM results JOIN cars ON cars.id = results.car_id
WHERE results.session_id = ?1 ORDER BY results.position)sql");
  s.bind(1, session);
  std::vector<RaceResultRow> rows;
  while (s.step()) {
    RaceResultRow r;
    r.position = static_cast<int>(s.integer(0));
    r.driver = s.text(1), r.car_name = s.text(2);
    r.finished = s.integer(3) != 0;
    r.laps = static_cast<int>(s.integer(4));
    r.total_time_s = s.real(5);
    r.best_lap_s = s.maybe_real(6);
    r.gap_s = s.real(7);
    r.distance_m = s.real(8);
    r.resets = static_cast<int>(s.integer(9));
    r.penalty_s = s.maybe_real(10);
    rows.push_back(std::move(r));
  }
  return rows;
}

std::vector<LapRow> LapDatabase::laps(const LapFilter& f) const {
  sqlite::Statement s = db_->prepare(std::string(R"sql(
SELECT laps.session_id, sessions.kind, laps.recorded_at, cars.name, cars.hash, tracks.name, tracks.hash, laps.driver,
       laps.number, laps.time_s, laps.valid,
       (SELECT group_concat(time_s, ',') FROM (SELECT time_s FROM sectors WHERE sectors.lap_id = laps.id
                                               ORDER BY sectors.number))
FROM laps JOIN sessions ON sessions.id = laps.session_id JOIN cars ON cars.id = laps.car_id
     JOIN tracks ON tracks.id = sessions.track_id
WHERE )sql") + kFilter + " ORDER BY laps.id");
  s.bind(1, f.car_hash).bind(2, f.track_hash);
  std::vector<LapRow> rows;
  while (s.step()) {
    LapRow r;
    r.session = s.integer(0);
    r.kind = s.text(1), r.recorded_at = minute(s.text(2)), r.car_name = s.text(3), r.car_hash = s.text(4);
    r.track_name = s.text(5), r.track_hash = s.text(6), r.driver = s.text(7);
    r.number = static_cast<int>(s.integer(8));
    r.time_s = s.real(9);
    r.valid = s.integer(10) != 0;
    r.sectors = parse_list(s.text(11));
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace apex
