// Races on the shipped default circuit (tracks/apex_park): the racing line, AI drivers in traffic, the race's
// timing and classification, and that a race repeats bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "assets/track_loader.h"
#include "io/racing_line_file.h"
#include "sim/race.h"
#include "sim/race_gaps.h"
#include "sim/race_start.h"
#include "default_track.h"
#include "race_fixtures.h"
#include "support.h"
#include "track_fixtures.h"

namespace apex {
namespace {

using test::source_path;
using namespace race_test;

// The minimum-curvature line stays inside the road less the margin, is straighter than the centreline (its sum
// of squared curvature well below), and a lap on it at the same accelerations is planned faster.
TEST(RacingLine, InsideTheRoadStraighterAndFasterThanTheCentreline) {
  const Corridor c = track_corridor(park().track);
  const RacingLine& line = *park_line();
  const LoopPath centre(c.centre);
  for (size_t i = 0; i < line.path.size(); ++i) {
    const double half = 0.5 * 12.0 - margin();  // Apex Park: 12 m of road everywhere
    EXPECT_LE(std::fabs(line.offset[i]), half + 1e-9) << "point " << i;
    EXPECT_GE(line.room_left[i], -1e-9);
    EXPECT_GE(line.room_right[i], -1e-9);
    // The point lies at its offset from the centreline (within the resampling's chord error).
    const PathPosition p = centre.locate(line.path.points()[i]);
    EXPECT_NEAR(p.lateral, line.offset[i], 0.05) << "point " << i;
  }
  auto energy = [](const LoopPath& p) {
    double e = 0.0;
    for (double s = 0.0; s < p.length(); s += 5.0) e += std::pow(p.curvature(s), 2) * 5.0;
    return e;
  };
  EXPECT_LT(energy(line.path), 0.7 * energy(centre));
  const AccelLimits lim = car_accel_limits(test::c5(), 0.65);
  const double t_line = SpeedProfile(line.path.points(), true, lim).planned_time();
  const double t_centre = SpeedProfile(c.centre, true, lim).planned_time();
  EXPECT_LT(t_line, 0.97 * t_centre) << "racing line " << t_line << " s, centreline " << t_centre << " s";
}

// Cornering on a banked or crested circle at a constant lateral limit mu g matches the closed forms: banked,
// v^2 = g R (sin th + mu cos th) / (cos th - mu sin th); over a crest of vertical curvature kv < 0,
// v^2 = mu g / (1/R - mu kv).
TEST(SpeedProfile, BankAndVerticalCurvatureClosedForms) {
  const double R = 60.0, mu = 0.8, g = test::g0, th = 9.0 * M_PI / 180.0, kv = -0.004;
  std::vector<Vec2> circle;
  for (int i = 0; i < 720; ++i) circle.emplace_back(R * std::cos(i * M_PI / 360.0), R * std::sin(i * M_PI / 360.0));
  const AccelLimits lim = AccelLimits::constant(mu * g, 0.9 * g, 0.3 * g, 100.0);
  PathShape banked, crest;
  banked.bank.assign(circle.size(), th);  // counter-clockwise: a left turn, its outside edge high
  crest.vertical_curvature.assign(circle.size(), kv);
  const double flat = SpeedProfile(circle, true, lim).at(10.0);
  const double v_bank = SpeedProfile(circle, true, lim, banked).at(10.0);
  const double v_crest = SpeedProfile(circle, true, lim, crest).at(10.0);
  // The profile's curvature comes from a 10 m chord stencil on the polygon: compare with its own flat speed.
  const double R_eff = flat * flat / (mu * g);
  EXPECT_NEAR(R_eff, R, 0.01 * R);
  EXPECT_NEAR(v_bank * v_bank, g * R_eff * (std::sin(th) + mu * std::cos(th)) / (std::cos(th) - mu * std::sin(th)),
              0.002 * v_bank * v_bank);
  EXPECT_NEAR(v_crest * v_crest, mu * g / (1.0 / R_eff - mu * kv), 0.002 * v_crest * v_crest);
  EXPECT_GT(v_bank, 1.08 * flat);   // 9 degrees is worth about 10 % here
  EXPECT_LT(v_crest, 0.95 * flat);
}

// The road under Apex Park's racing line: the 9 degree banked turn shows as a bank of 9 degrees (within the
// mesh's faceting), and the height profile's curvature stays within what its 13.5 m of elevation allows.
TEST(RacingLine, RoadShapeOfTheDefaultCircuit) {
  const RacingLine& line = *park_line();
  std::vector<double> heights;
  const LoopPath centre(track_corridor(park().track).centre);
  for (const Vec2& p : line.path.points()) {
    const PathPosition c = centre.locate(p);
    heights.push_back(park().track.centerline[c.segment].z());
  }
  const PathShape shape = road_shape(line.path, GroundIndex(park().track.ground), heights);
  double bank = 0.0, kv = 0.0;
  for (double b : shape.bank) bank = std::max(bank, std::fabs(b));
  for (double k : shape.vertical_curvature) kv = std::max(kv, std::fabs(k));
  EXPECT_NEAR(bank * 180.0 / M_PI, 9.0, 1.5);
  EXPECT_GT(kv, 1e-5);
  EXPECT_LT(kv, 0.01);
}

// The cache: what is written reads back the same; another corridor's key does not read it; a read-only track
// folder puts it in the cache folder instead.
TEST(RacingLine, CacheRoundTripAndKey) {
  const Corridor c = track_corridor(park().track);
  const std::string dir = test::temp_dir("racing_line");
  const std::string f = dir + "/line.csv";
  const uint64_t key = racing_line_key(c, margin(), 5.0);
  ASSERT_TRUE(write_racing_line(f, key, *park_line()));
  const auto back = read_racing_line(f, key);
  ASSERT_TRUE(back.has_value());
  ASSERT_EQ(back->path.size(), park_line()->path.size());
  for (size_t i = 0; i < back->path.size(); ++i) {
    EXPECT_EQ(back->path.points()[i], park_line()->path.points()[i]);
    EXPECT_EQ(back->offset[i], park_line()->offset[i]);
  }
  EXPECT_FALSE(read_racing_line(f, racing_line_key(c, margin() + 0.1, 5.0)).has_value());
  Corridor wider = c;
  wider.width[10] += 1.0;
  EXPECT_NE(racing_line_key(wider, margin(), 5.0), key);
}

// A field of several car files: entry k is in the car it was given and named after it, and the drivers' skills
// are the single-car field's, driver for driver (the skills come from the seed alone, not the cars).
TEST(Field, EntriesKeepTheirOwnCarsAndTheSeedsSkills) {
  CarParams heavy = test::c5();
  heavy.chassis.total_mass += 330.0;
  heavy.name = "heavy";
  const std::vector<RaceEntry> same = make_field(test::c5(), "c5", 3, 7, GridOrder::kFastestLast);
  const std::vector<RaceEntry> mixed =
      make_field({{test::c5(), "c5"}, {heavy, "heavy"}, {heavy, "heavy"}}, 7, GridOrder::kFastestLast);
  ASSERT_EQ(mixed.size(), 3u);
  for (size_t i = 0; i < mixed.size(); ++i) {
    // The name's number is the entry's; the grid puts them in skill order either way.
    const bool first = mixed[i].name == "c5-1";
    EXPECT_EQ(first ? test::c5().name : std::string("heavy"), mixed[i].car.name) << mixed[i].name;
    EXPECT_EQ(mixed[i].car.chassis.total_mass, test::c5().chassis.total_mass + (first ? 0.0 : 330.0)) << mixed[i].name;
    EXPECT_EQ(mixed[i].skill.grip, same[i].skill.grip);  // bit for bit
    EXPECT_EQ(mixed[i].skill.reaction, same[i].skill.reaction);
    EXPECT_EQ(mixed[i].name.back(), same[i].name.back());
  }
}

void expect_clean(const Race& race, int laps) {
  EXPECT_EQ(race.status(), kStepOk) << "watchdog";
  EXPECT_EQ(race.end_reason(), "finished");
  for (const RaceStanding& s : race.standings()) {
    EXPECT_TRUE(s.finished) << s.name;
    EXPECT_EQ(s.laps, laps) << s.name;
    EXPECT_EQ(s.resets, 0) << s.name;
    EXPECT_LT(s.longest_off, 1.0) << s.name << " was off the road";
  }
}

// Five AI cars, three laps from a standing start, at 250 Hz and at 60 Hz: every car finishes on the road (never
// more than 1 s with all four tires off it), no watchdog flag, and the winner's best lap within 5 % of the same
// driver's best lap alone on the track.
class RaceAtRate : public ::testing::TestWithParam<double> {};

TEST_P(RaceAtRate, FiveCarsFinishThreeLapsCleanly) {
  const double hz = GetParam();
  Race race = make_race(field(5), hz, 3);
  while (race.step()) {
  }
  expect_clean(race, 3);
  const RaceStanding winner = race.standings().front();
  ASSERT_TRUE(winner.best_lap.has_value());
  Race alone = make_race({race.entry(winner.car)}, hz, 2);
  while (alone.step()) {
  }
  expect_clean(alone, 2);
  const double solo = *alone.standings().front().best_lap;
  EXPECT_NEAR(*winner.best_lap, solo, 0.05 * solo) << "in the race " << *winner.best_lap << " s, alone " << solo;
  // A clean start: every car held still on the grid until the lights went out (no penalty).
  for (const RaceStanding& s : race.standings()) {
    EXPECT_FALSE(s.jump_start) << s.name;
    EXPECT_EQ(s.penalty, 0.0) << s.name;
  }
  // Lap 1 from the standing start is the slowest lap (timed from rest; the field's laps all above 80 s on a
  // 3.7 km lap: no short-cut lap counted).
  for (CarId k = 0; k < race.world().car_count(); ++k) {
    const auto& laps = race.timer(k).laps();
    ASSERT_EQ(laps.size(), 3u);
    EXPECT_GT(laps[0].time, laps[1].time);
    for (const LapTime& l : laps) EXPECT_GT(l.time, 80.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Hz, RaceAtRate, ::testing::Values(250.0, 60.0));

// Same field, same track, same rate: the same race, bit for bit.
TEST(Race, SameRaceTwiceSameResult) {
  auto run = [] {
    Race race = make_race(field(6), 60.0, 1);
    while (race.step()) {
    }
    return std::make_pair(race.world().state_hash(), race.standings());
  };
  const auto [h1, s1] = run();
  const auto [h2, s2] = run();
  EXPECT_EQ(h1, h2);
  ASSERT_EQ(s1.size(), s2.size());
  for (size_t i = 0; i < s1.size(); ++i) {
    EXPECT_EQ(s1[i].name, s2[i].name);
    EXPECT_EQ(s1[i].total_time, s2[i].total_time);
  }
}

// A slow car on pole (40 % of the tires' grip against the field's 62-67 %) is passed: it finishes last, and the
// passing cost nobody a trip off the road or a reset.
TEST(Race, FasterCarsPassASlowCarOnPole) {
  std::vector<RaceEntry> f = field(3);
  RaceEntry slow = f.front();
  slow.name = "slow";
  slow.skill.grip = 0.40;
  f.insert(f.begin(), slow);
  Race race = make_race(f, 60.0, 2);
  while (race.step()) {
  }
  expect_clean(race, 2);
  std::string order;
  for (const RaceStanding& s : race.standings()) order += s.name + " ";
  EXPECT_EQ(race.standings().back().name, "slow") << order;
}

// Recovery: a car that starts turned across the road (a spin's end) or facing the wrong way, 14 m behind the line,
// gets itself going round the right way (turning, reversing, or as a last resort a reset onto the line) and
// finishes the lap in about the time of a lap from the grid (105 s).
TEST(Race, ACarTurnedAroundRejoinsAndFinishes) {
  for (double turn : {0.5 * M_PI, M_PI}) {
    Race race = make_race(field(1), 60.0, 1);
    const SpawnPose grid = race_grid(park().track, park().track.start_finish, 3, RaceSettings{})[2];
    race.world().car(0).reset(SpawnPose{grid.position, grid.heading + turn});
    while (race.step()) {
    }
    const RaceStanding s = race.standings().front();
    EXPECT_TRUE(s.finished) << "turned by " << turn << " rad: " << race.end_reason();
    EXPECT_LE(s.resets, 1) << turn;
    EXPECT_LT(s.total_time, 130.0) << turn;
    RecordProperty(turn < 2.0 ? "quarter_turn_time_s" : "half_turn_time_s", std::to_string(s.total_time));
    RecordProperty(turn < 2.0 ? "quarter_turn_resets" : "half_turn_resets", std::to_string(s.resets));
  }
}

// Racecraft: a car stopped on the racing line in the tightest bend of the lap (a spun car, a player who stopped)
// is passed, not waited behind for good: the AI car coming up behind goes round it and finishes the lap in about a
// lap's time (105-110 s from the grid; 130 s allows the slow pass). On a short oval an AI car once stopped 4.3 m
// behind such a car and never moved again: its pass asked for 150 m of room beside the other car, which a bend
// does not give, and a car held up by another is not "stuck".
TEST(Race, AnAiCarPassesACarStoppedInABend) {
  std::vector<RaceEntry> f = field(1);
  RaceEntry parked = f.front();
  parked.name = "parked";
  parked.human = true;
  f.push_back(parked);
  Race race = make_race(f, 60.0, 1);
  const RacingLine& L = *park_line();
  double s_bend = 0.0, k_max = 0.0;
  for (double s = 400.0; s < 3000.0; s += 5.0)
    if (std::fabs(L.path.curvature(s)) > k_max) k_max = std::fabs(L.path.curvature(s)), s_bend = s;
  ASSERT_GT(k_max, 1.0 / 80.0) << "no bend tighter than 80 m";
  const Vec2 p = L.path.point(s_bend), t = L.path.tangent(s_bend);
  race.world().car(1).reset(SpawnPose{Vec3(p.x(), p.y(), 0.0), std::atan2(t.y(), t.x())});
  DriverInputs held;
  held.brake = 1.0;
  held.handbrake = 1.0;
  while (!race.standings().empty() && race.time() < 400.0) {
    race.set_inputs(1, held);
    if (!race.step()) break;
    bool done = false;
    for (const RaceStanding& st : race.standings()) done = done || (st.car == 0 && st.finished);
    if (done) break;
  }
  RaceStanding ai;
  for (const RaceStanding& st : race.standings())
    if (st.car == 0) ai = st;
  EXPECT_TRUE(ai.finished) << "held up behind the car in the bend at s = " << s_bend << " m (" << race.end_reason()
                           << ")";
  EXPECT_EQ(ai.resets, 0);
  EXPECT_LT(ai.total_time, 130.0);
  RecordProperty("lap_time_with_the_pass_s", std::to_string(ai.total_time));
}

// Gaps as a timing screen gives them: how long ago the car ahead was where the car behind is now. Car 0 drives at
// 20 m/s; car 1 reaches 50 m at 2.5 s and stops there. At 10 s car 0 passed 50 m 7.5 s ago: the gap is 7.5 s (the
// HUD used the distance over the driver's speed, floored at 10 m/s: 15 s, growing while the car stood), within the
// 2 m sampling's 0.1 s. Nobody has been past where nobody went: no gap.
TEST(RaceGaps, TimeSinceTheCarAheadWasHere) {
  RaceGaps g;
  for (int k = 0; k <= 1000; ++k) {
    const double t = 0.01 * k;
    g.update(t, {20.0 * t, std::min(20.0 * t, 50.0)});
  }
  ASSERT_TRUE(g.since(0, 50.0).has_value());
  EXPECT_NEAR(*g.since(0, 50.0), 7.5, 0.1);
  EXPECT_NEAR(*g.since(1, 40.0), 10.0 - 2.0, 0.1);  // car 1 was at 40 m at 2.0 s
  EXPECT_FALSE(g.since(1, 60.0).has_value());
  EXPECT_FALSE(g.since(2, 10.0).has_value());
}

// The grid: every slot behind the start/finish line on the road, the rows `grid_row` apart, the columns on
// either side of the centreline.
TEST(Race, GridSlotsBehindTheLineOnTheRoad) {
  const Track& t = park().track;
  const std::vector<SpawnPose> grid = race_grid(t, t.start_finish, 6, RaceSettings{});
  ASSERT_EQ(grid.size(), 6u);
  const GroundIndex index(t.ground);
  for (size_t k = 0; k < grid.size(); ++k) {
    EXPECT_LT(grid[k].position.x(), -5.0) << k;  // Apex Park's line is at x = 0, the cars run towards +x
    EXPECT_NEAR(std::fabs(grid[k].position.y()), 2.5, 1e-6) << k;
    const auto hit = index.below(grid[k].position.x(), grid[k].position.y(), grid[k].position.z() + 2.0);
    ASSERT_TRUE(hit.has_value());
    EXPECT_EQ(t.ground.surfaces[hit->surface].kind, SurfaceKind::kRoad) << k;
  }
  EXPECT_NEAR(grid[0].position.x() - grid[2].position.x(), 8.0, 1e-6);
}

}  // namespace
}  // namespace apex
