// The lap database: best laps, sessions and race results in one SQLite file (docs/database.md). Cars and tracks
// are identified by the content hash of their files (store/content_hash.h); each lap is committed as it is
// recorded, so a crash loses nothing finished. The schema is versioned (PRAGMA user_version) and migrated on open
// by a list of steps applied in one transaction; a file from a newer apex is refused and left as it is.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "store/database_error.h"

namespace apex {

namespace sqlite {
class Connection;
}

struct CarRecord {
  std::string hash;        ///< ContentHasher::hex of the car file and every tyre file it names
  std::string name;        ///< the car file's `name`
  std::string file;        ///< the car file's path as given (the one it was last recorded from)
  std::string tire_files;  ///< the tyre files, resolved, "front=PATH rear=PATH" (and the .tir a tyre TOML names)
};

struct TrackRecord {
  std::string hash;  ///< of the mesh file, its sidecar and a glTF's buffer; of the name for a built-in ground
  std::string name;
  std::string file;  ///< the mesh's path as given; "" for a built-in ground
};

struct SessionRecord {
  std::string kind;          ///< "practice", "time_trial", "race" or "run" (the column checks it)
  double rate_hz = 0.0;      ///< [Hz] physics step rate
  int substeps = 1;
  std::string solver;        ///< as given, e.g. "world", "quick:50"
  std::string apex_version;  ///< e.g. "0.1.0"
};

struct LapRecord {
  std::string driver;           ///< who drove it: the car's name, a race entry's ("corvette_c5-3"), "you"
  int number = 0;               ///< 1, 2, ... within the session, per driver
  double time_s = 0.0;          ///< [s]
  std::vector<double> sectors;  ///< [s] each sector's split, in order; empty without sector gates
  bool valid = true;            ///< counts for the best lap (track limits kept)
};

struct ResultRecord {
  int position = 0;
  std::string driver;
  bool finished = false;
  int laps = 0;
  double total_time_s = 0.0;
  std::optional<double> best_lap_s;
  double gap_s = 0.0;
  double distance_m = 0.0;
  int resets = 0;
  double penalty_s = 0.0;  ///< [s] time penalties (a jump start), already in total_time_s and gap_s
};

/// A ghost: the trajectory of a valid lap, kept for its car and track (one per pair: the fastest stored).
struct GhostRecord {
  int64_t lap_id = 0;
  double lap_time_s = 0.0;  ///< [s] the lap's time (its laps row)
  double sample_hz = 0.0;   ///< [Hz] the samples' rate
  std::string samples;      ///< the poses, as sim/ghost.h encodes them (the store does not read them)
};

/// Which laps a query covers: "" matches every car (track).
struct LapFilter {
  std::string car_hash, track_hash;
};

/// One car (with its tyres) on one track.
struct BestLapRow {
  std::string car_name, car_hash, car_file, track_name, track_hash;
  std::optional<double> best_s;  ///< the fastest valid lap; nullopt when none is valid
  std::string best_at;           ///< UTC "YYYY-MM-DD HH:MM" of that lap
  std::string best_driver;
  int64_t best_session = 0;
  int laps = 0;                  ///< every lap recorded, valid or not
};

struct SessionRow {
  int64_t id = 0;
  std::string kind, started_at, track_name, track_hash, solver, apex_version;
  double rate_hz = 0.0;
  int substeps = 1;
  int laps = 0, cars = 0, results = 0;
  std::optional<double> best_s;  ///< the session's fastest valid lap
};

/// One car's line of a race's classification.
struct RaceResultRow {
  int position = 0;
  std::string driver, car_name;
  bool finished = false;
  int laps = 0;
  double total_time_s = 0.0;      ///< [s] penalties included
  std::optional<double> best_lap_s;
  double gap_s = 0.0;             ///< [s] to the winner
  double distance_m = 0.0;
  int resets = 0;
  std::optional<double> penalty_s;  ///< [s]; nullopt for results kept before penalties were (schema version < 4)
};

struct LapRow {
  int64_t session = 0;
  std::string kind, recorded_at, car_name, car_hash, track_name, track_hash, driver;
  int number = 0;
  double time_s = 0.0;
  std::vector<double> sectors;
  bool valid = true;
};

class LapDatabase {
 public:
  /// The version this apex writes; user_version of a file it has opened for writing.
  static constexpr int kSchemaVersion = 4;
  /// PRAGMA application_id of an apex lap database ("apxl"): another program's SQLite file is refused.
  static constexpr int kApplicationId = 0x6170786c;
  /// Opens (creating when absent) and migrates to kSchemaVersion. `read_only`: never writes; the file must exist
  /// and be at most kSchemaVersion (an older one is read as it is when its queries allow, else refused).
  /// `busy_ms`: how long a statement waits for another connection's lock. Throws DatabaseError.
  LapDatabase(const std::string& path, bool read_only = false, int busy_ms = 2000);
  ~LapDatabase();
  LapDatabase(const LapDatabase&) = delete;
  LapDatabase& operator=(const LapDatabase&) = delete;

  const std::string& path() const;
  int schema_version() const { return version_; }
  /// The file could only be opened for reading (its permissions, a read-only mount, mode=ro): writes will fail.
  bool read_only() const;

  /// The id of the car (track) with this hash, inserted when new; its name and path are updated to these.
  int64_t car(const CarRecord& c);
  int64_t track(const TrackRecord& t);
  /// A new session on a track, started now (UTC); its id.
  int64_t begin_session(const SessionRecord& s, int64_t track_id);
  /// One lap and its sectors, committed before it returns; the lap's id.
  int64_t add_lap(int64_t session, int64_t car_id, const LapRecord& lap);
  /// Keeps `samples` (at sample_hz [Hz]) as the ghost of lap `lap_id`'s car and track when the lap is valid and
  /// faster than the ghost kept for them, which it replaces; true when it did. Committed before it returns.
  bool save_ghost(int64_t lap_id, double sample_hz, const std::string& samples);
  /// The ghost of the car with hash `car_hash` on the track with hash `track_hash`, if one is kept.
  std::optional<GhostRecord> ghost(const std::string& car_hash, const std::string& track_hash) const;
  /// A race's classification, committed as one.
  void add_results(int64_t session, int64_t car_id, const std::vector<ResultRecord>& results);

  /// The best lap of each car on each track (fastest first within a track).
  std::vector<BestLapRow> best_laps(const LapFilter& f) const;
  /// The newest sessions first, at most `limit`.
  std::vector<SessionRow> sessions(const LapFilter& f, int limit) const;
  /// Every lap, oldest first.
  std::vector<LapRow> laps(const LapFilter& f) const;
  /// A race session's classification, by position (empty for a session without results).
  std::vector<RaceResultRow> results(int64_t session) const;

 private:
  void migrate();
  std::unique_ptr<sqlite::Connection> db_;
  int version_ = 0;
};

}  // namespace apex
