// Races' start and finish procedure on the shipped default circuit (sim/race_start.h, Race): the lights, jump
// starts and their penalties, a car a lap down taking the flag, and the time trial's flying start.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/race.h"
#include "sim/race_start.h"
#include "race_fixtures.h"
#include "support.h"
#include "track_fixtures.h"

// ---- The start and finish procedure (sim/race_start.h, Race) ----------------------------------------------------

namespace apex {
namespace {

using namespace race_test;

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

using namespace race_test;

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
