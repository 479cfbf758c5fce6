// The lap database (issue 16): laps persist and the best is the fastest; a changed car file is another car; a
// newer schema, or another program's file, is refused and left untouched; and a locked, read-only or unplaceable
// database costs `apex run --driver lap` one warning line, not its laps or its exit code. Older schemas'
// migrations: test_lap_database_migration.cpp.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <sstream>

#include "app/lap_recorder.h"
#include "io/car_loader.h"
#include "lap_database_fixtures.h"
#include "store/content_hash.h"
#include "store/lap_database.h"

namespace apex {
namespace {

using namespace lapdb_test;

TrackRecord skidpad() { return track_record(TrackSource{"", "skidpad"}); }

// Contract: laps written by one opening are there for the next (each committed as recorded), and the best lap of a
// car on a track is its fastest, not its latest, with the count of every lap.
TEST(LapDatabase, LapsPersistAndTheBestIsTheFastest) {
  TempDir d;
  const std::string path = (d.path / "laps.sqlite").string();
  {
    LapDatabase db(path);
    const int64_t s = db.begin_session(session(), db.track(skidpad()));
    const int64_t car = db.car(some_car("00000000000000aa"));
    db.add_lap(s, car, lap(1, 21.5));
    LapRecord with_sectors = lap(2, 20.25);
    with_sectors.sectors = {10.0, 10.25};
    db.add_lap(s, car, with_sectors);
  }
  {
    LapDatabase db(path);
    const int64_t s = db.begin_session(session(), db.track(skidpad()));
    db.add_lap(s, db.car(some_car("00000000000000aa")), lap(1, 22.0));  // slower, and the latest
  }
  const LapDatabase db(path);
  const std::vector<BestLapRow> best = db.best_laps({});
  ASSERT_EQ(best.size(), 1u);
  ASSERT_TRUE(best[0].best_s.has_value());
  EXPECT_DOUBLE_EQ(*best[0].best_s, 20.25);
  EXPECT_EQ(best[0].laps, 3);
  EXPECT_EQ(best[0].best_session, 1);
  EXPECT_EQ(best[0].track_name, "skidpad");
  const std::vector<LapRow> all = db.laps({});
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[1].sectors, (std::vector<double>{10.0, 10.25}));
  EXPECT_TRUE(all[0].sectors.empty());
  const std::vector<SessionRow> sessions = db.sessions({}, 10);
  ASSERT_EQ(sessions.size(), 2u);
  EXPECT_EQ(sessions[0].id, 2);  // newest first
  EXPECT_EQ(sessions[1].laps, 2);
}

// Contract: a car is its files' bytes (the car file and every tyre file it names, resolved): one value changed in
// a copy is another car with its own best lap, and the same bytes at another path are the same car.
TEST(LapDatabase, ChangedCarFileIsAnotherCar) {
  TempDir d;
  fs::create_directories(d.path / "cars");
  fs::create_directory_symlink(source_path("params/tires"), d.path / "tires");
  const std::string original = read_file(source_path("params/cars/corvette_c5.toml"));
  std::ofstream(d.path / "cars" / "same.toml") << original;
  std::string changed = original;
  const size_t at = changed.find("total_mass_kg = 1470");
  ASSERT_NE(at, std::string::npos);
  changed.replace(at, 20, "total_mass_kg = 1480");
  std::ofstream(d.path / "cars" / "changed.toml") << changed;

  const CarRecord c5 = car_record(load_car(source_path("params/cars/corvette_c5.toml")));
  const CarRecord same = car_record(load_car((d.path / "cars" / "same.toml").string()));
  const CarRecord heavier = car_record(load_car((d.path / "cars" / "changed.toml").string()));
  EXPECT_EQ(c5.hash, same.hash) << "the same files at another path are the same car";
  EXPECT_NE(c5.hash, heavier.hash) << "a changed value is another car";
  EXPECT_NE(c5.tire_files.find("c5_front.tir"), std::string::npos) << c5.tire_files;  // the .tir the TOML names

  // The .tir the front tyre TOML names, one byte changed in a copy of the tyre folder: another car too.
  const fs::path other = d.path / "other";
  fs::create_directories(other / "cars");
  fs::copy(source_path("params/tires"), other / "tires");
  std::ofstream(other / "cars" / "c5.toml") << original;
  EXPECT_EQ(car_record(load_car((other / "cars" / "c5.toml").string())).hash, c5.hash);
  std::ofstream(other / "tires" / "c5_front.tir", std::ios::app) << "! edited\n";
  EXPECT_NE(car_record(load_car((other / "cars" / "c5.toml").string())).hash, c5.hash) << "a changed .tir";

  const std::string path = (d.path / "laps.sqlite").string();
  LapDatabase db(path);
  const int64_t s = db.begin_session(session(), db.track(skidpad()));
  db.add_lap(s, db.car(c5), lap(1, 20.0));
  db.add_lap(s, db.car(same), lap(2, 19.5));
  db.add_lap(s, db.car(heavier), lap(3, 20.5));
  const std::vector<BestLapRow> best = db.best_laps({});
  ASSERT_EQ(best.size(), 2u);
  EXPECT_EQ(best[0].car_hash, c5.hash);
  EXPECT_DOUBLE_EQ(*best[0].best_s, 19.5);
  EXPECT_EQ(best[0].laps, 2);
  EXPECT_EQ(best[1].car_hash, heavier.hash);
  EXPECT_EQ(db.best_laps(LapFilter{heavier.hash, ""}).size(), 1u);
}

// Contract: a track is its mesh, its sidecar and a glTF's buffer: an edited sidecar is another track.
TEST(LapDatabase, ChangedSidecarIsAnotherTrack) {
  TempDir d;
  for (const char* f : {"apex_park.gltf", "apex_park.bin", "apex_park.toml"})
    fs::copy_file(source_path(std::string("tracks/apex_park/") + f), d.path / f);
  const TrackRecord park = track_record(TrackSource{source_path("tracks/apex_park/apex_park.gltf"), "Apex Park"});
  const TrackRecord copy = track_record(TrackSource{(d.path / "apex_park.gltf").string(), "Apex Park"});
  EXPECT_EQ(park.hash, copy.hash);
  std::ofstream(d.path / "apex_park.toml", std::ios::app) << "\n# edited\n";
  EXPECT_NE(track_record(TrackSource{(d.path / "apex_park.gltf").string(), "Apex Park"}).hash, park.hash);
  EXPECT_NE(skidpad().hash, track_record(TrackSource{"", "flat"}).hash);
}

// Contract: a terrain track (its sidecar given as the track) is also the road mesh and the height map the sidecar
// names: a changed height map is another track, so its best laps are kept apart.
TEST(LapDatabase, ChangedHeightMapIsAnotherTrack) {
  TempDir d;
  for (const char* f : {"hill_climb.toml", "hill_climb_height.png", "hill_climb_road.gltf", "hill_climb_road.bin"})
    fs::copy_file(source_path(std::string("tracks/hill_climb/") + f), d.path / f);
  const std::string side = (d.path / "hill_climb.toml").string();
  const TrackRecord hill = track_record(TrackSource{side, "Hill Climb"});
  EXPECT_EQ(hill.hash, track_record(TrackSource{source_path("tracks/hill_climb/hill_climb.toml"), "Hill Climb"}).hash);
  std::ofstream(d.path / "hill_climb_height.png", std::ios::app) << "x";
  EXPECT_NE(track_record(TrackSource{side, "Hill Climb"}).hash, hill.hash);
  fs::copy_file(source_path("tracks/hill_climb/hill_climb_height.png"), d.path / "hill_climb_height.png",
                fs::copy_options::overwrite_existing);
  EXPECT_EQ(track_record(TrackSource{side, "Hill Climb"}).hash, hill.hash);
  std::ofstream(d.path / "hill_climb_road.bin", std::ios::app) << "x";  // and so is a changed road
  EXPECT_NE(track_record(TrackSource{side, "Hill Climb"}).hash, hill.hash);
}

// Contract: results() reads a race's classification back by position, every column as it was written (the same
// doubles: exact), the car's name from its record, and a penalty kept before version 4 as unknown; a session
// without results gives none.
TEST(LapDatabase, RaceResultsReadBackByPosition) {
  TempDir d;
  const fs::path path = older_database(d, "v3.sqlite", {kVersion1, kVersion2Step, kVersion3Step});
  LapDatabase db(path.string());
  const int64_t race = db.begin_session(session("race"), 1);
  ResultRecord second{2, "you", true, 2, 181.25, 87.25, 4.75, 7400.0, 1};
  second.penalty_s = 5.0;
  ResultRecord third{3, "corvette_c5-3", false, 1, 95.5, std::nullopt, 85.75, 5100.0, 0};
  ResultRecord first{1, "corvette_c5-2", true, 2, 176.5, 87.75, 0.0, 7400.5, 0};
  db.add_results(race, 1, {second, third, first});
  const std::vector<RaceResultRow> r = db.results(race);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].position, 1);
  EXPECT_EQ(r[0].driver, "corvette_c5-2");
  EXPECT_EQ(r[0].total_time_s, 176.5);
  EXPECT_EQ(r[0].best_lap_s, 87.75);
  EXPECT_EQ(r[0].distance_m, 7400.5);
  EXPECT_EQ(r[0].penalty_s, 0.0);
  EXPECT_EQ(r[1].driver, "you");
  EXPECT_EQ(r[1].gap_s, 4.75);
  EXPECT_EQ(r[1].resets, 1);
  EXPECT_EQ(r[1].penalty_s, 5.0);
  EXPECT_FALSE(r[2].finished);
  EXPECT_EQ(r[2].laps, 1);
  EXPECT_FALSE(r[2].best_lap_s.has_value());
  const std::vector<RaceResultRow> before = db.results(1);  // the version-3 race
  ASSERT_EQ(before.size(), 1u);
  EXPECT_EQ(before[0].driver, "you");
  EXPECT_EQ(before[0].total_time_s, 180.625);
  EXPECT_FALSE(before[0].penalty_s.has_value()) << "not kept before version 4: unknown, not 0";
  EXPECT_FALSE(before[0].car_name.empty());
  EXPECT_TRUE(db.results(race + 1).empty());
}

// Contract: a database from a newer apex (user_version above ours) is refused with a message that says so, and its
// bytes are not changed; so is a SQLite file of another program.
TEST(LapDatabase, NewerVersionAndForeignFilesAreRefusedUntouched) {
  TempDir d;
  const fs::path newer = d.path / "newer.sqlite";
  {
    RawDb raw(newer);
    raw.exec("CREATE TABLE future (x); INSERT INTO future VALUES (1); PRAGMA application_id = 1634760812; "
             "PRAGMA user_version = " + std::to_string(LapDatabase::kSchemaVersion + 1));
  }
  const std::string before = read_file(newer);
  try {
    LapDatabase db(newer.string());
    FAIL() << "a newer schema was opened";
  } catch (const DatabaseError& e) {
    EXPECT_NE(std::string(e.what()).find("written by a newer apex (schema version " +
                                         std::to_string(LapDatabase::kSchemaVersion + 1)),
              std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not touched"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_file(newer), before);

  const fs::path foreign = d.path / "foreign.sqlite";
  RawDb(foreign).exec("CREATE TABLE photos (name TEXT)");
  const std::string foreign_before = read_file(foreign);
  EXPECT_THROW(LapDatabase db(foreign.string()), DatabaseError);
  EXPECT_EQ(read_file(foreign), foreign_before);
}

// Contract: another connection's exclusive lock makes an opening fail with "database is locked" after the busy
// timeout (not at once, and not forever).
TEST(LapDatabase, LockedDatabaseFailsAfterTheBusyTimeout) {
  TempDir d;
  const fs::path path = d.path / "laps.sqlite";
  { LapDatabase db(path.string()); }
  RawDb holder(path);
  holder.exec("BEGIN EXCLUSIVE");
  const auto t0 = std::chrono::steady_clock::now();
  try {
    LapDatabase db(path.string(), false, 300);
    db.begin_session(session(), db.track(skidpad()));
    FAIL() << "wrote through an exclusive lock";
  } catch (const DatabaseError& e) {
    EXPECT_TRUE(e.busy());
    EXPECT_NE(std::string(e.what()).find("database is locked"), std::string::npos) << e.what();
  }
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GT(waited, 0.25);
  EXPECT_LT(waited, 5.0);
  holder.exec("ROLLBACK");
}

// A scratch database file and the C5, for the recorder's tests.
struct RecorderSetup {
  TempDir dir;
  DatabaseOptions options;
  CarParams car = load_car(source_path("params/cars/corvette_c5.toml"));
  RecorderSetup() { options.file = (dir.path / "laps.sqlite").string(); }
};

// Contract: the recorder writes a session's rows with its first lap, so a session that completes no lap leaves
// none, and each lap is in the file, for any other connection, as soon as lap() returns (a crash loses nothing).
TEST(LapRecorder, SessionRowsComeWithTheFirstLapAndEachLapIsCommitted) {
  const RecorderSetup setup;
  const DatabaseOptions& o = setup.options;
  const CarParams& car = setup.car;
  {
    LapRecorder r(o, session("practice"), TrackSource{"", "skidpad"});
    EXPECT_TRUE(r.recording());
    EXPECT_EQ(r.car(car), 0);
  }
  EXPECT_EQ(RawDb(o.file).integer("SELECT count(*) FROM sessions"), 0);
  LapRecorder r(o, session("practice"), TrackSource{"", "skidpad"});
  const int c = r.car(car);
  LapTime t;
  t.number = 1;
  t.time = 30.5;
  t.sectors = {30.5};
  r.lap(c, "you", t);
  RawDb raw(o.file);  // another connection, while the recorder is still open
  EXPECT_EQ(raw.integer("SELECT count(*) FROM sessions"), 1);
  EXPECT_EQ(raw.integer("SELECT count(*) FROM laps WHERE driver = 'you' AND time_s = 30.5"), 1);
  EXPECT_EQ(raw.integer("SELECT count(*) FROM sectors"), 0);  // a lap's one "sector" is the lap: no gates
  t.number = 2;
  r.lap(c, "you", t);
  EXPECT_EQ(raw.integer("SELECT count(*) FROM laps"), 2);
  EXPECT_EQ(raw.integer("SELECT count(*) FROM sessions"), 1);
}

// Contract: a lap the session's track limits invalidated (LapTime::valid false) is kept in the database, marked
// invalid, and never the best lap, however fast.
TEST(LapRecorder, InvalidLapIsKeptMarkedAndNeverTheBest) {
  const RecorderSetup setup;
  const DatabaseOptions& o = setup.options;
  const CarParams& car = setup.car;
  {
    LapRecorder r(o, session("practice"), TrackSource{"", "skidpad"});
    const int c = r.car(car);
    LapTime fast_cut, slow;
    fast_cut.number = 1;
    fast_cut.time = 25.0;
    fast_cut.valid = false;
    fast_cut.invalid = LapInvalid::kTrackLimits;
    slow.number = 2;
    slow.time = 31.0;
    r.lap(c, "you", fast_cut);
    r.lap(c, "you", slow);
  }
  EXPECT_EQ(RawDb(o.file).integer("SELECT count(*) FROM laps WHERE valid = 0 AND time_s = 25.0"), 1);
  const LapDatabase db(o.file);
  const std::vector<BestLapRow> best = db.best_laps({});
  ASSERT_EQ(best.size(), 1u);
  ASSERT_TRUE(best[0].best_s.has_value());
  EXPECT_DOUBLE_EQ(*best[0].best_s, 31.0);  // the valid lap, not the faster invalid one
  EXPECT_EQ(best[0].laps, 2);
}

// Contract: a race's classification from the recorder (apex race, apex drive --opponents) keeps each car's time
// penalty: a jump start's 10 s (the default rules') reads back in penalty_s beside the total and gap that have it in
// them, and a clean car's is 0.
TEST(LapRecorder, JumpStartPenaltyIsStoredWithTheResult) {
  const RecorderSetup setup;
  const DatabaseOptions& o = setup.options;
  const CarParams& car = setup.car;
  {
    LapRecorder r(o, session("race"), TrackSource{"", "skidpad"});
    RaceStanding winner, jumped;
    winner.position = 1, winner.name = "corvette_c5-2", winner.finished = true, winner.laps = 2;
    winner.total_time = 61.5, winner.best_lap = 30.5, winner.distance = 800.0;
    jumped.position = 2, jumped.name = "you", jumped.finished = true, jumped.laps = 2;
    jumped.total_time = 71.0, jumped.penalty = 10.0, jumped.jump_start = true, jumped.best_lap = 30.25;
    jumped.gap = 9.5, jumped.distance = 800.0, jumped.car = 1;
    const int id = r.car(car);
    r.results({id, id}, {winner, jumped});
  }
  RawDb raw(o.file);
  // Written and read as the same doubles: exact.
  EXPECT_EQ(raw.real("SELECT penalty_s FROM results WHERE driver = 'you'"), 10.0);
  EXPECT_EQ(raw.real("SELECT total_time_s FROM results WHERE driver = 'you'"), 71.0);
  EXPECT_EQ(raw.real("SELECT gap_s FROM results WHERE driver = 'you'"), 9.5);
  EXPECT_EQ(raw.real("SELECT penalty_s FROM results WHERE driver = 'corvette_c5-2'"), 0.0);
}

struct CliRun {
  int rc = -1;
  std::string out, err;
};

// `apex ARGS` with stdout and stderr apart; `env` goes before it (VAR=value ..., or env -u VAR).
CliRun apex(const TempDir& d, const std::string& args, const std::string& env = "") {
  const fs::path out = d.path / "stdout", err = d.path / "stderr";
  const std::string cmd = env + " " + APEX_BINARY + " " + args + " > " + out.string() + " 2> " + err.string();
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

const std::string kOneLap = "run --ground skidpad --driver lap --laps 1 --hz 100";

// Contract (the run side of a locked database): `apex run --driver lap` into a database another connection holds
// exclusively prints one warning line naming the file and the reason, still drives and prints its lap, and exits 0.
TEST(LapDatabaseCli, LockedDatabaseWarnsAndTheRunGoesOn) {
  TempDir d;
  const fs::path path = d.path / "laps.sqlite";
  { LapDatabase db(path.string()); }
  RawDb holder(path);
  holder.exec("BEGIN EXCLUSIVE");
  const CliRun r = apex(d, kOneLap + " --database " + path.string());
  holder.exec("ROLLBACK");
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("\nlap 1: "), std::string::npos) << r.out;
  EXPECT_EQ(r.err, "apex: warning: " + path.string() + ": database is locked (laps of this session are not saved)\n");
  EXPECT_EQ(RawDb(path).integer("SELECT count(*) FROM laps"), 0);
}

// Contract (read-only database): a file the run may only read gives the warning, the lap and exit 0. As root
// (CI) permission bits do not stop a write, so the case every user has is tested with SQLite's own read-only
// opening (--database file:PATH?mode=ro, what a read-only mount gives); the 0444 file only when not root.
TEST(LapDatabaseCli, ReadOnlyDatabaseWarnsAndTheRunGoesOn) {
  TempDir d;
  const fs::path path = d.path / "laps.sqlite";
  { LapDatabase db(path.string()); }
  const std::string before = read_file(path);
  const CliRun r = apex(d, kOneLap + " --database 'file:" + path.string() + "?mode=ro'");
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("\nlap 1: "), std::string::npos) << r.out;
  EXPECT_EQ(r.err, "apex: warning: file:" + path.string() +
                       "?mode=ro: the database is read-only (laps of this session are not saved)\n");
  EXPECT_EQ(read_file(path), before);
  if (geteuid() != 0) {
    fs::permissions(path, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    const CliRun r2 = apex(d, kOneLap + " --database " + path.string());
    EXPECT_EQ(r2.rc, 0) << r2.err;
    EXPECT_NE(r2.out.find("\nlap 1: "), std::string::npos) << r2.out;
    EXPECT_EQ(r2.err, "apex: warning: " + path.string() +
                          ": the database is read-only (laps of this session are not saved)\n");
  }
}

// Contract (unwritable data directory): where the default file's folder cannot be made ($XDG_DATA_HOME under a
// regular file: ENOTDIR, which stops root too) the warning names the folder and the reason, and the run goes on.
TEST(LapDatabaseCli, UnwritableDataDirectoryWarnsAndTheRunGoesOn) {
  TempDir d;
  std::ofstream(d.path / "a_file") << "not a folder\n";
  const std::string xdg = (d.path / "a_file" / "share").string();
  const CliRun r = apex(d, kOneLap, "env -u APEX_DATABASE XDG_DATA_HOME=" + xdg);
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("\nlap 1: "), std::string::npos) << r.out;
  EXPECT_EQ(r.err, "apex: warning: " + xdg + "/apex/apex.sqlite: cannot create its folder " + xdg +
                       "/apex: Not a directory (laps of this session are not saved)\n");
}

// Contract (newer database, run side): the run warns that the file is from a newer apex, leaves it byte for byte,
// and goes on.
TEST(LapDatabaseCli, NewerDatabaseWarnsUntouchedAndTheRunGoesOn) {
  TempDir d;
  const fs::path path = d.path / "laps.sqlite";
  RawDb(path).exec("PRAGMA application_id = 1634760812; PRAGMA user_version = 99");
  const std::string before = read_file(path);
  const CliRun r = apex(d, kOneLap + " --database " + path.string());
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("\nlap 1: "), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("written by a newer apex (schema version 99"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(path), before);
}

}  // namespace
}  // namespace apex
