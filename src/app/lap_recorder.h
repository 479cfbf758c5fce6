// The lap database as the simulating verbs use it (apex run --driver lap, race, drive): where the file is
// (--database, $APEX_DATABASE, $XDG_DATA_HOME/apex/apex.sqlite), what identifies a car and a track, and a recorder
// that writes a session as it goes. A database that cannot be written (locked, read-only, a data folder that
// cannot be made, a file from a newer apex) costs one warning line on stderr and the session runs on unrecorded:
// never an exit code of its own.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/lap_timer.h"
#include "sim/race.h"
#include "store/lap_database.h"
#include "vehicle/car_params.h"

namespace CLI {
class App;
}

namespace apex {

struct SimOptions;

struct DatabaseOptions {
  std::string file;  ///< --database

  void add_to(CLI::App& cmd);
  /// --database, else $APEX_DATABASE, else $XDG_DATA_HOME/apex/apex.sqlite (an absolute XDG_DATA_HOME only, as
  /// the XDG spec says), else $HOME/.local/share/apex/apex.sqlite. `is_default` (optional) is set for the last two,
  /// whose folder apex creates. Throws DatabaseError when none applies (no HOME).
  std::string path(bool* is_default = nullptr) const;
};

/// What a track is made of: a mesh file (its sidecar and a glTF's STEM.bin go with it), or a built-in ground.
struct TrackSource {
  std::string mesh_file;  ///< "" for a built-in ground
  std::string name;       ///< the track's name (the loader's), or the built-in ground's ("skidpad")
};

/// A car's identity: the hash of its file and of each tyre file it names, resolved (and the .tir a tyre TOML
/// names). Throws DatabaseError when one of them cannot be read.
CarRecord car_record(const CarParams& car);
/// A track's identity: the hash of the mesh file, its sidecar and a glTF's buffer file, or, for a built-in ground,
/// of its name. Throws DatabaseError when a file cannot be read.
TrackRecord track_record(const TrackSource& track);
/// The session settings of a verb's simulation options.
SessionRecord session_record(const std::string& kind, const SimOptions& sim);

class LapRecorder {
 public:
  /// Opens (and migrates) the database and identifies the track; the session, track and car rows are written
  /// with the first lap (or the results), so a session that completes no lap leaves nothing behind. Any failure
  /// (a folder that cannot be made, a lock held past `busy_ms`, a read-only or newer file) prints one warning line
  /// ("apex: warning: PATH: REASON (laps of this session are not saved)") and the recorder records nothing.
  /// `busy_ms`: how long each write waits for another apex's lock (the window passes a short one: a frame must
  /// not wait two seconds).
  LapRecorder(const DatabaseOptions& options, const SessionRecord& session, const TrackSource& track,
              int busy_ms = 2000);
  ~LapRecorder();

  bool recording() const { return db_ != nullptr; }
  /// A handle of this car for lap() and results(); -1 when not recording (then those do nothing).
  int car(const CarParams& car);
  /// One completed lap, committed before it returns; its id in the database (0 when not recorded). A failure warns
  /// once and stops the recording.
  int64_t lap(int car, const std::string& driver, const LapTime& lap);
  /// The ghost kept for this car on the session's track (LapDatabase::ghost); none when there is none or the
  /// database cannot be read (a warning then).
  std::optional<GhostRecord> ghost(int car);
  /// LapDatabase::save_ghost for lap `lap_id` (from lap()); false when not kept. A failure warns and stops the
  /// recording like a lap's.
  bool save_ghost(int64_t lap_id, double sample_hz, const std::string& samples);
  /// A race's classification: `car_of[id]` is the handle of car `id`'s file (RaceStanding::car).
  void results(const std::vector<int>& car_of, const std::vector<RaceStanding>& standings);

 private:
  /// The session's id and the car's, their rows written on first use. Throws DatabaseError.
  int64_t car_id(int car);
  void stop(const DatabaseError& e, const std::string& lost);
  std::unique_ptr<LapDatabase> db_;
  SessionRecord session_record_;
  TrackRecord track_;
  int64_t session_ = 0;              ///< 0 until the first write
  std::vector<CarRecord> cars_;
  std::vector<int64_t> car_ids_;     ///< 0 until the car's first lap
};

}  // namespace apex
