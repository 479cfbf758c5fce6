// The lap database's schema migrations: a file of each released older schema, as that apex left it, opens as the
// current version with its rows (store/lap_database.cpp's steps; a released step is never edited).
#include <gtest/gtest.h>

#include <filesystem>
#include <initializer_list>

#include "lap_database_fixtures.h"
#include "store/lap_database.h"

namespace apex {
namespace {

using namespace lapdb_test;

// Contract: a database of schema version 1 is migrated on open, in one transaction, to the current version; its
// rows survive (and read as valid laps), user_version is current, and the new tables take rows.
TEST(LapDatabase, Version1DatabaseMigratesWithItsRows) {
  TempDir d;
  const fs::path path = older_database(d, "old.sqlite", {kVersion1});
  {
    LapDatabase db(path.string());
    EXPECT_EQ(db.schema_version(), LapDatabase::kSchemaVersion);
    const std::vector<LapRow> laps = db.laps({});
    ASSERT_EQ(laps.size(), 1u);
    EXPECT_EQ(laps[0].car_name, "Old Car");
    EXPECT_EQ(laps[0].track_name, "Old Track");
    EXPECT_DOUBLE_EQ(laps[0].time_s, 88.125);
    EXPECT_TRUE(laps[0].valid);
    const std::vector<SessionRow> s = db.sessions({}, 5);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(s[0].substeps, 1);
    EXPECT_EQ(s[0].started_at, "2026-01-02 03:04");
    LapRecord l = lap(2, 87.5);
    l.sectors = {40.0, 47.5};
    db.add_lap(1, 1, l);
    db.add_results(1, 1, {ResultRecord{1, "you", true, 2, 175.625, 87.5, 0.0, 7400.0, 0}});
  }
  RawDb raw(path);
  EXPECT_EQ(raw.integer("PRAGMA user_version"), LapDatabase::kSchemaVersion);
  EXPECT_EQ(raw.integer("SELECT count(*) FROM laps"), 2);
  EXPECT_EQ(raw.integer("SELECT count(*) FROM sectors"), 2);
  EXPECT_EQ(raw.integer("SELECT count(*) FROM results"), 1);
}

// Contract: a database of schema version 2 migrates to the current version with its rows (an invalid lap stays
// invalid), and the ghosts table version 3 added takes the ghost of its valid lap and refuses its invalid one.
TEST(LapDatabase, Version2DatabaseMigratesToGhosts) {
  TempDir d;
  const fs::path path = older_database(d, "v2.sqlite", {kVersion1, kVersion2Step});
  LapDatabase db(path.string());
  EXPECT_EQ(db.schema_version(), LapDatabase::kSchemaVersion);
  const std::vector<LapRow> laps = db.laps({});
  ASSERT_EQ(laps.size(), 2u);
  EXPECT_TRUE(laps[0].valid);
  EXPECT_FALSE(laps[1].valid);
  EXPECT_FALSE(db.ghost("0123456789abcdef", "fedcba9876543210").has_value()) << "no ghost before one is saved";
  EXPECT_FALSE(db.save_ghost(2, 30.0, "abcd")) << "the invalid lap";
  EXPECT_TRUE(db.save_ghost(1, 30.0, "abcd"));
  const std::optional<GhostRecord> g = db.ghost("0123456789abcdef", "fedcba9876543210");
  ASSERT_TRUE(g.has_value());
  EXPECT_DOUBLE_EQ(g->lap_time_s, 88.125);
  EXPECT_EQ(g->samples, "abcd");
  EXPECT_EQ(RawDb(path).integer("PRAGMA user_version"), LapDatabase::kSchemaVersion);
}

// Contract: a database of schema version 3 migrates to version 4 with its results, whose penalty reads as unknown
// (NULL, not 0: it was not kept), and the results of a race after the migration keep their penalties.
TEST(LapDatabase, Version3DatabaseMigratesToResultPenalties) {
  TempDir d;
  const fs::path path = older_database(d, "v3.sqlite", {kVersion1, kVersion2Step, kVersion3Step});
  {
    LapDatabase db(path.string());
    EXPECT_EQ(db.schema_version(), 4);
    const int64_t race = db.begin_session(session("race"), 1);
    ResultRecord clean{1, "corvette_c5-2", true, 2, 176.5, 87.75, 0.0, 7400.0, 0};
    ResultRecord jumped{2, "you", true, 2, 181.25, 87.25, 4.75, 7400.0, 0};
    jumped.penalty_s = 5.0;
    db.add_results(race, 1, {clean, jumped});
  }
  RawDb raw(path);
  EXPECT_EQ(raw.integer("PRAGMA user_version"), LapDatabase::kSchemaVersion);
  EXPECT_EQ(raw.integer("SELECT count(*) FROM results WHERE session_id = 1 AND total_time_s = 180.625"), 1);
  EXPECT_FALSE(raw.real("SELECT penalty_s FROM results WHERE session_id = 1").has_value()) << "unknown, not 0";
  // Written and read as the same double: exact.
  EXPECT_EQ(raw.real("SELECT penalty_s FROM results WHERE session_id = 2 AND position = 1"), 0.0);
  EXPECT_EQ(raw.real("SELECT penalty_s FROM results WHERE session_id = 2 AND position = 2"), 5.0);
}

}  // namespace
}  // namespace apex
