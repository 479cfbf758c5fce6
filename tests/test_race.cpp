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
#include "support.h"
#include "track_fixtures.h"

namespace apex {
namespace {

using test::source_path;

const LoadedTrack& park() { return test::default_track(); }

double margin() { return racing_line_margin(test::c5()); }

std::shared_ptr<const RacingLine> park_line() {
  static const auto line =
      std::make_shared<const RacingLine>(minimum_curvature_line(track_corridor(park().track), margin()));
  return line;
}

// The race over the default circuit with `field`: a copy of the loaded ground for each race.
Race make_race(std::vector<RaceEntry> field, double hz, int laps, RaceSettings rs = {}) {
  rs.laps = laps;
  const Track& t = park().track;
  return Race(std::make_shared<const GroundMesh>(t.ground), nullptr, t, park_line(), test::at_rate(hz),
              std::move(field), rs);
}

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

std::vector<RaceEntry> field(int cars, GridOrder order = GridOrder::kFastestFirst) {
  return make_field(test::c5(), "c5", cars, 1, order);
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

// ---- The start and finish procedure (sim/race_start.h, Race) ----------------------------------------------------

namespace apex {
namespace {

// The lights' timing: light k on at k seconds, all out at 5 s plus the hold; the hold drawn from the seed, the same
// for the same seed, within the rules' range for every seed, and spread over it (not stuck at one end).
TEST(StartLights, OnePerSecondThenOutAfterTheHoldDrawnFromTheSeed) {
  const StartLights l(1.7);
  EXPECT_EQ(l.lit(0.0), 0);
  EXPECT_EQ(l.lit(0.999), 0);
  for (int k = 1; k <= 5; ++k) {
    EXPECT_EQ(l.lit(k + 1e-6), k) << k;
    EXPECT_EQ(l.lit(k + 0.999), k) << k;
  }
  EXPECT_EQ(l.lit(6.699), 5);
  EXPECT_DOUBLE_EQ(l.out_time(), 6.7);
  EXPECT_EQ(l.lit(6.7), 0);  // out: all five off together
  EXPECT_TRUE(l.out(6.7));
  EXPECT_FALSE(l.out(6.699));
  EXPECT_EQ(StartLights::draw_hold(7, 0.2, 3.0), StartLights::draw_hold(7, 0.2, 3.0));  // bit for bit
  EXPECT_NE(StartLights::draw_hold(7, 0.2, 3.0), StartLights::draw_hold(8, 0.2, 3.0));
  double lo = 1e9, hi = -1e9, sum = 0.0;
  for (uint64_t seed = 0; seed < 2000; ++seed) {
    const double h = StartLights::draw_hold(seed, 0.2, 3.0);
    ASSERT_GE(h, 0.2) << seed;
    ASSERT_LE(h, 3.0) << seed;
    lo = std::min(lo, h), hi = std::max(hi, h), sum += h;
  }
  EXPECT_LT(lo, 0.3);  // a uniform draw over 2.8 s: 2000 of them reach within 0.1 s of each end
  EXPECT_GT(hi, 2.9);
  EXPECT_NEAR(sum / 2000, 1.6, 0.1);  // the mean of U(0.2, 3.0), within ~4 standard errors (0.018 s each)
  EXPECT_EQ(StartLights::draw_hold(3, 1.0, 1.0), 1.0);  // a fixed hold when min = max
}

// A car of the race driven by the test (a human entry): held on its brakes until `go` [s] of world time, then
// driven by an AiDriver of its own (the same driver the race gives its AI cars) -- or, with `creep`, a constant
// throttle from `go` on, as a driver who cannot wait.
struct Scripted {
  CarId id = 0;
  double go = 0.0;
  double creep = 0.0;
  std::unique_ptr<AiDriver> driver;

  Scripted(CarId car, double go_at, const CarParams& params, const AiSkill& skill, double creep_throttle = 0.0)
      : id(car), go(go_at), creep(creep_throttle) {
    const Corridor c = track_corridor(park().track);
    const LoopPath centre(c.centre);
    std::vector<double> heights;
    for (const Vec2& p : park_line()->path.points())
      heights.push_back(park().track.centerline[centre.locate(p).segment].z());
    driver = std::make_unique<AiDriver>(park_line(), params, skill,
                                        road_shape(park_line()->path, GroundIndex(park().track.ground), heights));
  }
  void drive(Race& race) {
    DriverInputs in;
    const SimSnapshot& s = race.world().car(id).snapshot();
    if (race.time() < go) {
      in.brake = 1.0, in.gear = 1;
    } else if (creep > 0.0) {
      in.throttle = creep, in.gear = 1;
    } else {
      std::vector<Traffic> others;
      for (CarId k = 0; k < race.world().car_count(); ++k)
        if (k != id) others.push_back(AiDriver::traffic_of(*park_line(), race.world().car(k).snapshot()));
      in = driver->update(s, others, race.world().dt());
    }
    race.set_inputs(id, in);
  }
};

// The countdown in a race: the five lights come on at 1 to 5 s (each within a step of its second), the race starts
// with the first step at or after the lights' out time (5 s plus a hold within the rules' 0.2-3 s, the same for
// the same seed), lap timing begins then, and an AI car held on its brakes stays on its spot (it moves < 5 cm on
// its springs) until its driver reacts: it moves off between its reaction (0.2 s plus its own lag) and 1 s later,
// never before.
TEST(RaceStart, LightsOnOnePerSecondAndTheAiReactsAfterLightsOut) {
  std::vector<RaceEntry> f = field(2);
  RaceSettings rs;
  rs.seed = 42;
  Race race = make_race(f, 60.0, 1, rs);
  Race again = make_race(f, 60.0, 1, rs);
  EXPECT_EQ(race.lights().hold(), again.lights().hold()) << "the hold is drawn from the seed";
  rs.seed = 43;
  EXPECT_NE(make_race(f, 60.0, 1, rs).lights().hold(), race.lights().hold());
  const double out = race.lights().out_time(), dt = race.world().dt();
  ASSERT_GE(out, 5.2);
  ASSERT_LE(out, 8.0);
  std::vector<double> light_on(6, -1.0);
  double started_at = -1.0;
  std::vector<double> moved_at(2, -1.0);
  while (race.time() < out + 2.0) {
    const double t0 = race.time();
    race.step();
    const int lit = race.lights().lit(race.time());
    if (lit > 0 && light_on[lit] < 0.0) light_on[lit] = race.time();
    if (race.started() && started_at < 0.0) started_at = t0;
    for (CarId k = 0; k < 2; ++k) {
      const SimSnapshot& s = race.world().car(k).snapshot();
      if (moved_at[k] < 0.0 && race.grid_motion(k) < 0.05 && s.speed > 0.3) moved_at[k] = race.time();
      if (!race.started()) {
        EXPECT_EQ(race.timer(k).lap_number(), 0) << "no lap is timed before the lights go out";
      }
    }
  }
  for (int k = 1; k <= 5; ++k) EXPECT_NEAR(light_on[k], k, dt + 1e-9) << "light " << k;
  EXPECT_GE(started_at, out);
  EXPECT_LT(started_at, out + dt + 1e-9);
  for (CarId k = 0; k < 2; ++k) {
    EXPECT_LT(race.grid_motion(k), 0.05) << "held on the brakes, car " << k << " moved on the grid";
    EXPECT_FALSE(race.jumped_start(k));
    EXPECT_EQ(race.timer(k).lap_number(), 1) << "lap 1 under way from the start";
    const double reaction = kStartReaction + race.entry(k).skill.reaction;
    ASSERT_GT(moved_at[k], 0.0) << "car " << k << " never moved off";
    EXPECT_GE(moved_at[k], started_at + reaction) << "car " << k << " moved before its driver reacted";
    EXPECT_LT(moved_at[k], started_at + reaction + 1.0) << "car " << k;
  }
}

// A jump start: a car that creeps forward at a little throttle from 2 s (with the third light still to come) is
// further than the rules' 0.5 m from its grid spot before the lights go out and gets the rules' penalty (7 s here,
// from a rules value, not the shipped 10 s); the car beside it that waits on its brakes for the lights and then
// drives off, and the AI car, are not penalised.
TEST(RaceStart, ACarThatCreepsForwardJumpsTheStartOneThatWaitsDoesNot) {
  std::vector<RaceEntry> f = field(1);
  f.push_back(RaceEntry{"creeper", test::c5(), f[0].skill, true});
  f.push_back(RaceEntry{"waiter", test::c5(), f[0].skill, true});
  RaceSettings rs;
  rs.procedure.jump_start_penalty = 7.0;
  Race race = make_race(f, 60.0, 1, rs);
  Scripted creeper(1, 2.0, test::c5(), f[0].skill, 0.12);
  Scripted waiter(2, race.lights().out_time(), test::c5(), f[0].skill);
  double jumped_at = -1.0;
  while (race.time() < race.lights().out_time() + 3.0) {
    creeper.drive(race);
    waiter.drive(race);
    race.step();
    if (race.jumped_start(1) && jumped_at < 0.0) jumped_at = race.time();
  }
  ASSERT_GT(jumped_at, 2.0) << "the creeping car was not seen to jump the start";
  EXPECT_LT(jumped_at, race.lights().out_time()) << "flagged before the lights went out";
  EXPECT_GT(race.grid_motion(1), rs.procedure.jump_start_distance);
  EXPECT_LT(race.grid_motion(2), 0.05) << "the waiting car stood still";
  EXPECT_FALSE(race.jumped_start(2));
  EXPECT_FALSE(race.jumped_start(0));
  // ... and drove off after the lights (behind the pole car, which it follows at the AI's gap).
  EXPECT_GT(race.world().car(2).snapshot().speed, 1.0) << "the waiting car drove off after the lights";
  for (const RaceStanding& s : race.standings()) {
    if (s.name == "creeper") {
      EXPECT_TRUE(s.jump_start);
      EXPECT_EQ(s.penalty, 7.0);
    } else {
      EXPECT_FALSE(s.jump_start) << s.name;
      EXPECT_EQ(s.penalty, 0.0) << s.name;
    }
  }
}

// The results with a penalty: a car on pole that jumps the start (it goes 1 s before the lights go out) and wins
// on the road by less than the 10 s penalty is classified behind the car that started cleanly; its total is its
// race time plus 10 s, and the gap is that total minus the winner's.
TEST(RaceStart, APenaltyPutsTheJumpStarterBehindOnTime) {
  std::vector<RaceEntry> f = field(2);
  f[0].human = true;  // on pole, driven by the test
  f[0].name = "jumper";
  Race race = make_race(f, 60.0, 1);
  Scripted jumper(0, race.lights().out_time() - 1.0, f[0].car, f[0].skill);
  do {
    jumper.drive(race);
  } while (race.step());
  ASSERT_EQ(race.end_reason(), "finished");
  const std::vector<RaceStanding> st = race.standings();
  ASSERT_EQ(st.size(), 2u);
  const RaceStanding& jump = st[0].name == "jumper" ? st[0] : st[1];
  const RaceStanding& clean = st[0].name == "jumper" ? st[1] : st[0];
  ASSERT_TRUE(jump.finished && clean.finished);
  EXPECT_TRUE(jump.jump_start);
  EXPECT_EQ(jump.penalty, 10.0);  // the shipped rules
  const double road = jump.total_time - jump.penalty;
  EXPECT_LT(road, clean.total_time) << "the jumper crossed the line first on the road";
  EXPECT_GT(road, clean.total_time - 10.0) << "... by less than the penalty";
  EXPECT_EQ(st[0].name, clean.name) << "classified behind on time";
  EXPECT_EQ(st[1].position, 2);
  EXPECT_NEAR(st[1].gap, jump.total_time - clean.total_time, 1e-9);
  // The road time is from the start (the step the lights went out at) to the flag: the one lap's time.
  EXPECT_NEAR(road, race.timer(jump.car).laps().back().time, 1e-9);
}

// A jump start far past the line: the pole car goes 4 s before the lights and is tens of metres past the line when
// they go out (more than the 5 m a standing start may overlap it). Its lap 1 is still timed from the lights and
// ends at its next crossing, one lap later: a jump start costs the penalty, not a lap (it did, before lap 1 was
// started by the race for every car wherever it stood).
TEST(RaceStart, AJumpStartFarPastTheLineStillTimesLapOneFromTheLights) {
  std::vector<RaceEntry> f = field(2);
  f[0].human = true;
  f[0].name = "jumper";
  Race race = make_race(f, 60.0, 1);
  Scripted jumper(0, race.lights().out_time() - 4.0, f[0].car, f[0].skill);
  double past_at_lights = -1.0, at_flag = -1.0;
  do {
    jumper.drive(race);
    if (past_at_lights < 0.0 && race.started()) past_at_lights = race.distance(0);
    if (at_flag < 0.0 && !race.timer(0).laps().empty()) at_flag = race.distance(0);
  } while (race.step());
  ASSERT_GT(past_at_lights, 10.0) << "the jumper was not far past the line when the lights went out";
  ASSERT_EQ(race.end_reason(), "finished");
  const std::vector<LapTime>& laps = race.timer(0).laps();
  ASSERT_EQ(laps.size(), 1u) << "one lap: the race's one lap from the lights to the first crossing after them";
  EXPECT_NEAR(laps[0].end - laps[0].time, race.start_time(), 1e-9) << "lap 1 timed from the lights";
  // The lap is a lap less the head start: the race distance at the flag is one lap from the line within 1 %.
  const double lap_length = park_line()->path.length();
  EXPECT_NEAR(at_flag, lap_length, 0.01 * lap_length);
  for (const RaceStanding& s : race.standings()) {
    if (s.name == "jumper") {
      EXPECT_TRUE(s.finished && s.jump_start && s.laps == 1);
    }
  }
}

// The finish: a car a lap down (it waits on the grid for 110 s of a two-lap race, about a lap) takes the flag when
// it next crosses the line after the winner, with one lap, and is classified behind it as +1 lap; the race is over
// when it has finished (all cars have), not at the finish window. With a 5 s window it is not classified as
// finished (DNF, no lap completed: two down on the winner's count) and the race ends at the window.
TEST(RaceFinish, ACarALapDownFinishesWhenItNextCrossesTheLine) {
  for (double window : {120.0, 5.0}) {
    std::vector<RaceEntry> f = field(2);
    f[1].human = true;  // second on the grid, driven by the test
    f[1].name = "late";
    RaceSettings rs;
    rs.procedure.finish_window = window;
    Race race = make_race(f, 60.0, 2, rs);
    Scripted late(1, race.lights().out_time() + 110.0, f[1].car, f[1].skill);
    double flag_at = -1.0, late_laps_at_flag = -1.0;
    while (!race.over()) {
      late.drive(race);
      race.step();
      if (race.chequered() && flag_at < 0.0)
        flag_at = race.time(), late_laps_at_flag = static_cast<double>(race.timer(1).laps().size());
    }
    ASSERT_GT(flag_at, 0.0);
    const std::vector<RaceStanding> st = race.standings();
    ASSERT_EQ(st[0].name, race.entry(0).name) << window;
    EXPECT_EQ(st[0].laps, 2);
    EXPECT_EQ(late_laps_at_flag, 0.0) << "a lap down when the winner took the flag";
    EXPECT_EQ(st[1].name, "late");
    if (window > 100.0) {
      EXPECT_EQ(st[1].laps_down, 1);
      EXPECT_EQ(race.end_reason(), "finished");
      EXPECT_TRUE(st[1].finished);
      EXPECT_EQ(st[1].laps, 1) << "finished at its next crossing, one lap short";
      const double crossing = race.timer(1).laps().back().end;
      EXPECT_GT(crossing, flag_at);
      EXPECT_NEAR(race.time(), crossing, race.world().dt() + 1e-9) << "the race ends as the last car finishes";
    } else {
      EXPECT_FALSE(st[1].finished) << "not across the line within 5 s of the winner: DNF";
      EXPECT_EQ(st[1].laps, 0);
      EXPECT_EQ(st[1].laps_down, 2) << "laps completed: none against the winner's two";
      EXPECT_NE(race.end_reason().find("classified where they were 5 s after the winner"), std::string::npos)
          << race.end_reason();
      EXPECT_NEAR(race.time(), flag_at + 5.0, race.world().dt() + 1e-9);
    }
  }
}

}  // namespace
}  // namespace apex

namespace apex {
namespace {

// A time trial's flying start (apex drive --session time_trial): from 20 m past the line the out lap is not timed
// (no lap under way until the first crossing), lap 1 starts at that crossing with the car at racing speed (above
// 25 m/s: Apex Park's main straight is taken flat out), and that hot lap is faster than the same driver's lap from
// a standing start (101-111 s here) by more than 3 s: the run-up to speed is no longer in it.
TEST(TimeTrial, FlyingStartOutLapNotTimedHotLapFaster) {
  const Track& t = park().track;
  GroundMesh g = t.ground;
  const SpawnPose pose = flying_start_pose(t, t.start_finish);
  g.spawn_position = pose.position, g.spawn_heading = pose.heading;
  Simulation sim(test::c5(), std::make_shared<const GroundMesh>(g), test::at_rate(60.0));
  const RaceEntry driver = field(1).front();
  Scripted hot(0, 0.0, driver.car, driver.skill);
  LapSession session(t.start_finish, t.sectors, RulesBook{}.time_trial, g.path);
  session.start_flying(sim.snapshot());
  EXPECT_FALSE(session.timer().timing()) << "the out lap is not timed";
  double crossing_speed = -1.0;
  while (session.timer().laps().empty() && sim.snapshot().time < 400.0) {
    const DriverInputs in = hot.driver->update(sim.snapshot(), {}, sim.dt());
    sim.step(in);
    const bool was = session.timer().timing();
    session.update(sim.snapshot());
    if (!was && session.timer().timing()) crossing_speed = sim.snapshot().speed;
    if (!was && !session.timer().timing()) {
      ASSERT_EQ(session.timer().lap_number(), 0) << "nothing timed on the out lap";
    }
  }
  ASSERT_EQ(session.timer().laps().size(), 1u) << "no hot lap in 400 s";
  EXPECT_GT(crossing_speed, 25.0) << "lap 1 starts at speed";
  Race standing = make_race({driver}, 60.0, 1);
  while (standing.step()) {
  }
  const double from_rest = standing.timer(0).laps().front().time, flying = session.timer().laps().front().time;
  EXPECT_LT(flying, from_rest - 3.0) << "flying " << flying << " s, standing " << from_rest << " s";
  std::printf("time trial: lap 1 from %.1f m/s at the line %.3f s, from a standing start %.3f s\n", crossing_speed,
              flying, from_rest);
}

}  // namespace
}  // namespace apex
