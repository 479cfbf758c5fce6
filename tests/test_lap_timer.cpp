// Lap and sector timing at gates (sim/lap_timer.h) on scripted motion with known crossing times, and the speed
// profile's closed forms (sim/speed_profile.h). Pure geometry and arithmetic: no physics.
#include <gtest/gtest.h>

#include <cmath>

#include "core/math.h"
#include "core/units.h"
#include "sim/lap_session.h"
#include "sim/lap_timer.h"
#include "sim/speed_profile.h"
#include "support.h"
#include "vehicle/tire.h"

namespace apex {
namespace {

constexpr double kR = 50.0;      // [m] circle the point runs on, counter-clockwise
constexpr double kOmega = 0.2;   // [rad/s] 31.4 s a lap
constexpr double kDt = 0.01;     // [s] step

Vec3 on_circle(double angle) { return Vec3(kR * std::cos(angle), kR * std::sin(angle), 0.0); }

// A gate across the circle at `angle`, 10 m wide; travelling counter-clockwise, the inner end is on the left.
Gate gate_at(double angle, std::string name = "start/finish") {
  return Gate{std::move(name), Vec3((kR - 5.0) * std::cos(angle), (kR - 5.0) * std::sin(angle), 0.0),
              Vec3((kR + 5.0) * std::cos(angle), (kR + 5.0) * std::sin(angle), 0.0)};
}

// The timer's crossing times are interpolated within the step (on the chord between two positions): the lap time
// of a uniform circular motion is 2 pi / omega to the chord's error (much less than a step), and each lap ends
// within one step of the exact crossing time.
TEST(LapTimer, LapTimesEqualTheGateCrossingTimesWithinAStep) {
  LapTimer timer(gate_at(0.0));
  const double a0 = -1.5;  // starts a quarter lap before the gate, outside its span: an out-lap to the first crossing
  timer.start(0.0, on_circle(a0));
  EXPECT_FALSE(timer.timing());
  std::vector<LapTime> laps;
  for (double t = kDt; t < 3.2 * 2.0 * units::kPi / kOmega; t += kDt)
    if (auto lap = timer.update(t, on_circle(a0 + kOmega * t))) laps.push_back(*lap);
  ASSERT_EQ(laps.size(), 2u);  // crossings at 7.5 s, 38.9 s and 70.3 s; the run ends at 100.5 s
  for (size_t k = 0; k < laps.size(); ++k) {
    const double exact_end = (1.5 + 2.0 * units::kPi * (k + 1)) / kOmega;
    EXPECT_EQ(laps[k].number, static_cast<int>(k) + 1);
    EXPECT_NEAR(laps[k].end, exact_end, kDt);
    EXPECT_NEAR(laps[k].time, 2.0 * units::kPi / kOmega, 1e-4);
  }
  EXPECT_NEAR(*timer.best(), 2.0 * units::kPi / kOmega, 1e-4);
  EXPECT_NEAR(timer.current(laps[1].end + 1.0), 1.0, 1e-9);
}

// Point to point (a finish line of its own): on the circle, the start at angle 0 and the finish a quarter turn on.
// A car behind the start is not timed until it crosses it (the clock starts when it goes); a run is the crossing
// times' difference, exact to the chord's error; after the finish nothing is timed, the start line crossed again
// begins run 2; a car standing on the start line (within the overlap past it) is timed from the start.
TEST(LapTimer, PointToPointRunsGoFromTheStartLineToTheFinishLine) {
  const double quarter = 0.5 * units::kPi / kOmega;  // [s] 7.85 s from the start line to the finish
  {
    LapTimer timer(gate_at(0.0), {}, gate_at(0.5 * units::kPi, "finish"));
    const double a0 = -10.0 / kR;  // 10 m behind the start: 1 s
    timer.start(0.0, on_circle(a0));
    EXPECT_FALSE(timer.timing()) << "the clock waits for the start line";
    std::vector<LapTime> runs;
    bool timing_at_half = false;
    for (double t = kDt; t < 40.0; t += kDt) {
      if (auto run = timer.update(t, on_circle(a0 + kOmega * t))) runs.push_back(*run);
      if (std::fabs(t - (1.0 + quarter + 10.0)) < 0.5 * kDt) timing_at_half = timer.timing();
    }
    // Crossings: the start at 1 s and 1 + 31.4 s, the finish at 1 + 7.85 s (and at 1 + 39.3 s, after the loop end).
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].number, 1);
    EXPECT_NEAR(runs[0].time, quarter, 1e-4);
    EXPECT_NEAR(runs[0].end, 1.0 + quarter, kDt);
    EXPECT_FALSE(timing_at_half) << "between the finish and the next start, no run under way";
    EXPECT_TRUE(timer.timing()) << "the start line crossed again: run 2 under way";
    EXPECT_EQ(timer.lap_number(), 2);
  }
  {
    LapTimer timer(gate_at(0.0), {}, gate_at(0.5 * units::kPi, "finish"));
    const double a0 = 2.0 / kR;  // standing 2 m past the start line
    timer.start(0.0, on_circle(a0));
    EXPECT_TRUE(timer.timing()) << "on the start line: timed from the start";
    std::optional<LapTime> run;
    for (double t = kDt; !run && t < 20.0; t += kDt) run = timer.update(t, on_circle(a0 + kOmega * t));
    ASSERT_TRUE(run);
    EXPECT_NEAR(run->time, quarter - 2.0 / (kR * kOmega), kDt);
  }
}

// A standing start on the grid 10 m behind the line: lap 1 is timed from the start, and crossing the line just
// ahead does not end it.
TEST(LapTimer, StandingStartBehindTheLineTimesLapOneFromTheStart) {
  LapTimer timer(gate_at(0.0));
  const double a0 = -10.0 / kR;
  timer.start(0.0, on_circle(a0));
  EXPECT_TRUE(timer.timing());
  std::optional<LapTime> first;
  for (double t = kDt; !first && t < 100.0; t += kDt) first = timer.update(t, on_circle(a0 + kOmega * t));
  ASSERT_TRUE(first.has_value());
  EXPECT_NEAR(first->time, (2.0 * units::kPi + 10.0 / kR) / kOmega, kDt);  // a full lap plus the 10 m to the line
}

// Reversing back over the line and then driving on does not complete a lap; driving past beside the gate's span
// is not a crossing.
TEST(LapTimer, ReversingOverTheLineAndPassingBesideItAreNotLaps) {
  LapTimer timer(gate_at(0.0));
  timer.start(0.0, on_circle(-0.1));
  double t = 0.0;
  const auto at = [&](double angle) { t += kDt; return timer.update(t, on_circle(angle)); };
  EXPECT_FALSE(at(0.1));   // first crossing: timing starts
  EXPECT_TRUE(timer.timing());
  EXPECT_FALSE(at(-0.1));  // back over it
  EXPECT_FALSE(at(0.1));   // and forward again: undoes the reversal, no lap
  EXPECT_TRUE(timer.laps().empty());
  // Beside the gate: 20 m outside the circle, through the gate's line but outside its 10 m span.
  t += kDt;
  EXPECT_FALSE(timer.update(t, Vec3(kR + 20.0, -1.0, 0.0)));
  t += kDt;
  EXPECT_FALSE(timer.update(t, Vec3(kR + 20.0, 1.0, 0.0)));
  EXPECT_TRUE(timer.laps().empty());
}

// Sector gates at a third and two thirds of the lap split it into three equal sectors that add up to the lap.
TEST(LapTimer, SectorSplitsAddUpToTheLap) {
  LapTimer timer(gate_at(0.0), std::vector<Gate>{gate_at(2.0 * units::kPi / 3.0, "S1"), gate_at(4.0 * units::kPi / 3.0, "S2")});
  timer.start(0.0, on_circle(-1.5));  // an out-lap to the first crossing
  std::optional<LapTime> lap;
  for (double t = kDt; !lap && t < 100.0; t += kDt) lap = timer.update(t, on_circle(-1.5 + kOmega * t));
  ASSERT_TRUE(lap.has_value());
  ASSERT_EQ(lap->sectors.size(), 3u);
  double sum = 0.0;
  for (double s : lap->sectors) {
    EXPECT_NEAR(s, 2.0 * units::kPi / 3.0 / kOmega, 1e-3);
    sum += s;
  }
  EXPECT_NEAR(sum, lap->time, 1e-9);
}

// A snapshot with the reference point at `p` at time t, its four tires on a road-kind surface (or off it).
SimSnapshot point_at(double t, const Vec3& p, bool on_road = true) {
  SimSnapshot s;
  s.time = t;
  s.chassis.position = p;
  for (WheelSnapshot& w : s.wheels) w.contact = true, w.on_road = on_road;
  return s;
}

// Sector gates at unequal places (a quarter and 0.6 of the lap): the session's sector and lap times equal the
// analytic crossing times (angle / omega) within one step, and each lap's sectors add up to it exactly.
TEST(LapSession, SectorAndLapTimesEqualTheAnalyticCrossingTimesWithinAStep) {
  const double a1 = 0.5 * units::kPi, a2 = 1.2 * units::kPi, a0 = -1.5;  // outside the gate's span: an out-lap
  LapSession session(gate_at(0.0), std::vector<Gate>{gate_at(a1, "S1"), gate_at(a2, "S2")});
  session.start(point_at(0.0, on_circle(a0)));
  std::vector<LapTime> laps;
  for (int k = 1; k * kDt < 2.5 * 2.0 * units::kPi / kOmega; ++k) {
    const double t = k * kDt;
    if (auto lap = session.update(point_at(t, on_circle(a0 + kOmega * t)))) laps.push_back(*lap);
  }
  ASSERT_EQ(laps.size(), 2u);
  for (size_t k = 0; k < laps.size(); ++k) {
    const double t_line = (-a0 + 2.0 * units::kPi * static_cast<double>(k)) / kOmega;  // the lap's start
    EXPECT_NEAR(laps[k].end, t_line + 2.0 * units::kPi / kOmega, kDt);
    EXPECT_NEAR(laps[k].time, 2.0 * units::kPi / kOmega, kDt);
    ASSERT_EQ(laps[k].sectors.size(), 3u);
    EXPECT_NEAR(laps[k].sectors[0], a1 / kOmega, kDt);
    EXPECT_NEAR(laps[k].sectors[1], (a2 - a1) / kOmega, kDt);
    EXPECT_NEAR(laps[k].sectors[2], (2.0 * units::kPi - a2) / kOmega, kDt);
    EXPECT_NEAR(laps[k].sectors[0] + laps[k].sectors[1] + laps[k].sectors[2], laps[k].time, 1e-9);
    EXPECT_TRUE(laps[k].valid);
  }
}

// The delta by lap distance: lap 1 at omega, lap 2 at 0.9 omega (10 % slower all round). At a fraction f of the
// lap, lap 2 has lost f (T2 - T1) to lap 1 (the best), so the delta grows linearly and equals the lap-time
// difference at the line; within two steps (the sampling of the trace and of the crossing). The centreline given
// for the lap distance is the circle itself.
TEST(LapSession, DeltaToTheBestLapByDistanceGrowsAsTheTimeLost) {
  std::vector<Vec2> path;
  for (int i = 0; i < 720; ++i)
    path.push_back(on_circle(2.0 * units::kPi * i / 720.0).head<2>());
  LapSession session(gate_at(0.0), {}, SessionRules{}, path);
  const double a0 = -1.5, T1 = 2.0 * units::kPi / kOmega, T2 = T1 / 0.9;
  session.start(point_at(0.0, on_circle(a0)));
  const auto angle = [&](double t) {  // omega until the end of lap 1, then 0.9 omega
    const double t1 = -a0 / kOmega + T1;
    return t < t1 ? a0 + kOmega * t : a0 + kOmega * t1 + 0.9 * kOmega * (t - t1);
  };
  std::vector<LapTime> laps;
  int checked = 0;
  for (int k = 1; laps.size() < 2; ++k) {
    const double t = k * kDt;
    if (auto lap = session.update(point_at(t, on_circle(angle(t))))) laps.push_back(*lap);
    if (laps.size() == 1 && !session.delta()) ADD_FAILURE() << "no delta during lap 2 at t = " << t;
    if (laps.size() == 1 && session.delta()) {
      const double f = session.lap_distance() / (2.0 * units::kPi * kR);
      if (f > 0.02 && f < 0.98) {
        EXPECT_NEAR(*session.delta(), f * (T2 - T1), 2 * kDt) << "at " << f << " of the lap";
        ++checked;
      }
    }
    ASSERT_LT(t, 200.0);
  }
  EXPECT_GT(checked, 1000);
  EXPECT_NEAR(laps[1].time - laps[0].time, T2 - T1, 2 * kDt);
}

// Invalid laps are marked, not lost: a lap during which all four tires were off the track is completed and kept
// with valid = false and the reason, and it is never the best lap, even when faster; the valid lap is the best.
TEST(LapSession, AnInvalidLapIsKeptAndMarkedButNeverTheBest) {
  LapSession session(gate_at(0.0));
  const double a0 = -1.5;  // an out-lap to the first crossing
  session.start(point_at(0.0, on_circle(a0)));
  double t = 0.0, a = a0;
  std::vector<LapTime> laps;
  const auto run_lap = [&](double omega, bool off_once) {
    const size_t n = laps.size();
    bool went_off = false;
    while (laps.size() == n) {
      t += kDt, a += omega * kDt;
      const bool off = off_once && !went_off && std::fmod(a, 2.0 * units::kPi) > units::kPi;  // half way round
      went_off = went_off || off;
      if (auto lap = session.update(point_at(t, on_circle(a), !off))) laps.push_back(*lap);
      ASSERT_LT(t, 500.0);
    }
  };
  while (!session.timer().timing()) t += kDt, a += kOmega * kDt, session.update(point_at(t, on_circle(a)));  // out-lap
  run_lap(kOmega, false);        // lap 1: valid
  run_lap(1.2 * kOmega, true);   // lap 2: faster, but one step with four wheels off
  ASSERT_EQ(laps.size(), 2u);
  EXPECT_TRUE(laps[0].valid);
  EXPECT_FALSE(laps[1].valid);
  EXPECT_EQ(laps[1].invalid, LapInvalid::kTrackLimits);
  EXPECT_LT(laps[1].time, laps[0].time);
  ASSERT_TRUE(session.timer().best().has_value());
  EXPECT_DOUBLE_EQ(*session.timer().best(), laps[0].time);
  EXPECT_EQ(session.timer().best_lap()->number, 1);
  EXPECT_STREQ(lap_invalid_name(laps[1].invalid), "track limits");
  // The next lap counts again (the mark belongs to the lap, not the session).
  run_lap(kOmega, false);
  EXPECT_TRUE(laps[2].valid);
}

// The driver's restart (apex drive, Backspace): put back where the session started, on the grid 0.05 rad (2.5 m)
// behind the line, the car is timed as at the start, lap 1 from the restart (a reset elsewhere gives an out-lap),
// and the laps done stay.
TEST(LapSession, ARestartAtTheGridTimesLapOneFromTheRestartAndKeepsTheLaps) {
  LapSession session(gate_at(0.0));
  const double a0 = -0.05;
  session.start(point_at(0.0, on_circle(a0)));
  ASSERT_TRUE(session.timer().timing());  // on the grid: lap 1 from the start
  double t = 0.0, a = a0;
  while (session.timer().laps().empty()) t += kDt, a += kOmega * kDt, session.update(point_at(t, on_circle(a)));
  for (int i = 0; i < 300; ++i) t += kDt, a += kOmega * kDt, session.update(point_at(t, on_circle(a)));  // into lap 2
  session.relocate(point_at(t, on_circle(a - 1.0)));  // a reset elsewhere: lap 2 abandoned, an out-lap follows
  EXPECT_FALSE(session.timer().timing());
  const double t_restart = t;
  session.restart(point_at(t, on_circle(a0)));  // back to the grid
  EXPECT_TRUE(session.timer().timing());
  ASSERT_EQ(session.timer().laps().size(), 1u);
  a = a0;
  while (session.timer().laps().size() == 1) t += kDt, a += kOmega * kDt, session.update(point_at(t, on_circle(a)));
  // Lap 2 runs from the restart to the second crossing: a whole lap plus the 0.05 rad to the line, within a step.
  const double exact = (2.0 * units::kPi + 0.05) / kOmega;
  EXPECT_NEAR(session.timer().laps()[1].time, exact, kDt);
  EXPECT_NEAR(session.timer().laps()[1].end - t_restart, exact, kDt);
}

// Crossing the line with all four wheels off (from 0.2 rad before it to 0.2 rad after): the lap that ends and the
// lap that begins off the track are both invalid; the one after, back on the road, counts.
TEST(LapSession, ALapBegunOffTheTrackIsInvalid) {
  LapSession session(gate_at(0.0));
  session.start(point_at(0.0, on_circle(-1.5)));
  double t = 0.0, a = -1.5;
  std::vector<LapTime> laps;
  while (laps.size() < 3 && t < 200.0) {
    t += kDt, a += kOmega * kDt;
    const double from_line = std::remainder(a, 2.0 * units::kPi);  // (-pi, pi]: 0 at the line
    const bool off = a > 2.0 * units::kPi - 1.0 && a < 2.0 * units::kPi + 1.0 && std::fabs(from_line) < 0.2;
    if (auto lap = session.update(point_at(t, on_circle(a), !off))) laps.push_back(*lap);
  }
  ASSERT_EQ(laps.size(), 3u);
  EXPECT_FALSE(laps[0].valid);  // off in its last 0.2 rad
  EXPECT_FALSE(laps[1].valid);  // off in its first 0.2 rad: the excursion began in the lap before
  EXPECT_EQ(laps[1].invalid, LapInvalid::kTrackLimits);
  EXPECT_TRUE(laps[2].valid);
}

// What apex run --driver lap and apex drive print: a valid lap in the exact form scripts and tests read, an invalid
// one with the reason appended.
TEST(LapSession, LapLinesMarkInvalidLaps) {
  LapTime lap;
  lap.number = 1, lap.time = 123.4564;
  EXPECT_EQ(lap_line(lap), "lap 1: 123.456 s\n");
  lap.number = 2, lap.valid = false, lap.invalid = LapInvalid::kTrackLimits;
  EXPECT_EQ(lap_line(lap), "lap 2: 123.456 s (invalid: track limits)\n");
  lap.invalid = LapInvalid::kWallContact;
  EXPECT_EQ(lap_line(lap), "lap 2: 123.456 s (invalid: wall contact)\n");
}

// Sector marks: lap 1 sets every personal best (green); in lap 2 the first sector is faster (green) and the
// second slower (yellow); a sector of an invalid lap is never a best (grey), however fast.
TEST(LapSession, SectorSplitsAreMarkedAgainstThePersonalBests) {
  LapSession session(gate_at(0.0), std::vector<Gate>{gate_at(units::kPi, "S1")});
  session.start(point_at(0.0, on_circle(-1.5)));  // an out-lap to the first crossing
  double t = 0.0, a = -1.5;
  size_t laps = 0;
  // Drive to angle `to` at `omega`, four wheels off the track on every step when `off`.
  const auto drive = [&](double to, double omega, bool off = false) {
    while (a < to) {
      t += kDt, a += omega * kDt;
      laps += session.update(point_at(t, on_circle(a), !off)).has_value();
    }
  };
  drive(0.1, kOmega);                                        // the out-lap: timing starts at the line
  drive(2.0 * units::kPi + 0.1, kOmega);                     // lap 1 done
  ASSERT_EQ(laps, 1u);
  std::vector<SectorSplit> s = session.splits(t);            // lap 1's, held after the line
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].mark, SplitMark::kPersonalBest);
  EXPECT_EQ(s[1].mark, SplitMark::kPersonalBest);
  drive(3.0 * units::kPi + 0.1, 1.1 * kOmega);               // lap 2, sector 1: faster after its first 0.1 rad
  const double s1 = 0.1 / kOmega + (units::kPi - 0.1) / (1.1 * kOmega);
  s = session.splits(t);
  EXPECT_EQ(s[0].mark, SplitMark::kPersonalBest);
  EXPECT_NEAR(s[0].time, s1, kDt);
  EXPECT_EQ(s[1].mark, SplitMark::kPending);
  EXPECT_LT(s[1].time, 0.0);
  drive(4.0 * units::kPi + 0.1, 0.9 * kOmega);               // sector 2: slower; lap 2 done, its splits held
  ASSERT_EQ(laps, 2u);
  s = session.splits(t);
  EXPECT_EQ(s[0].mark, SplitMark::kPersonalBest);
  EXPECT_EQ(s[1].mark, SplitMark::kSlower);
  drive(5.0 * units::kPi + 0.1, 1.5 * kOmega, true);         // lap 3, sector 1: fastest, but off the track
  s = session.splits(t);
  EXPECT_EQ(s[0].mark, SplitMark::kNotCounted);
  EXPECT_FALSE(session.timer().current_valid());
  EXPECT_NEAR(session.best_sectors()[0], s1, kDt);
}

// The rules: with min_off_time_s, an excursion shorter than it does not invalidate the lap and a longer one does;
// with wheels_off_to_invalidate = 2, two wheels off are enough; a tire in the air keeps its last state; with
// invalidate_on_track_limits off nothing does.
TEST(TrackLimits, RulesCountWheelsAndTimeOff) {
  SessionRules r;
  r.min_off_time = 0.5;
  TrackLimits lim(r);
  SimSnapshot s = point_at(0.0, Vec3::Zero(), false);
  for (int i = 0; i < 40; ++i) EXPECT_EQ(lim.update(s, kDt), LapInvalid::kNone);  // 0.4 s off
  s = point_at(0.0, Vec3::Zero(), true);
  EXPECT_EQ(lim.update(s, kDt), LapInvalid::kNone);  // back on: the excursion ends
  s = point_at(0.0, Vec3::Zero(), false);
  int reported = 0;
  for (int i = 0; i < 60; ++i) reported += lim.update(s, kDt) == LapInvalid::kTrackLimits;
  EXPECT_EQ(reported, 1);  // once, at 0.5 s
  r = SessionRules{};
  r.wheels_off_to_invalidate = 2;
  TrackLimits two(r);
  s = point_at(0.0, Vec3::Zero(), true);
  s.wheels[kFrontRight].on_road = false;
  EXPECT_EQ(two.update(s, kDt), LapInvalid::kNone);  // one wheel on the grass
  s.wheels[kRearRight].on_road = false;
  EXPECT_EQ(two.update(s, kDt), LapInvalid::kTrackLimits);
  TrackLimits four{SessionRules{}};
  s = point_at(0.0, Vec3::Zero(), false);
  for (WheelSnapshot& w : s.wheels) w.contact = false;  // airborne from the track: still on it
  EXPECT_EQ(four.update(s, kDt), LapInvalid::kNone);
  r = SessionRules{};
  r.invalidate_on_track_limits = false;
  TrackLimits off(r);
  EXPECT_EQ(off.update(point_at(0.0, Vec3::Zero(), false), kDt), LapInvalid::kNone);
}

std::vector<Vec2> circle_path(double r, int n) {
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) p.emplace_back(r * std::cos(2.0 * units::kPi * i / n), r * std::sin(2.0 * units::kPi * i / n));
  return p;
}

// On a circle the planned speed is the cornering limit v = sqrt(a R) everywhere (the polygon's curvature is the
// circle's to 0.1 % at 360 vertices).
TEST(SpeedProfile, CircleAtTheLateralLimit) {
  const double a = 7.0, r = 80.0;
  const SpeedProfile p(circle_path(r, 360), true, AccelLimits::constant(a, 5.0, 3.0, 100.0));
  EXPECT_NEAR(p.min_speed(), std::sqrt(a * r), 0.005 * std::sqrt(a * r));
  EXPECT_NEAR(p.max_speed(), std::sqrt(a * r), 0.005 * std::sqrt(a * r));
}

// A straight into a hairpin: the braking pass leaves v^2 = v_c^2 + 2 a_b d at distance d before the corner, and
// the top speed caps the straight. (The curvature's 10 m stencil reaches the arc's full curvature 10 m into it, and
// the largest curvature within 10 m brings that back to the corner's start.)
TEST(SpeedProfile, BrakingBeforeACornerFollowsTheConstantDecelerationClosedForm) {
  std::vector<Vec2> path;
  for (int i = 0; i <= 500; ++i) path.emplace_back(i * 1.0, 0.0);  // 500 m straight
  for (int i = 1; i < 180; ++i)                                    // a 10 m radius half circle
    path.emplace_back(500.0 + 10.0 * std::sin(units::kPi * i / 180.0), 10.0 - 10.0 * std::cos(units::kPi * i / 180.0));
  const double a_lat = 8.0, a_brake = 6.0;
  const SpeedProfile p(path, false, AccelLimits::constant(a_lat, a_brake, 100.0, 60.0));
  const double vc = std::sqrt(a_lat * 10.0);
  for (double d : {20.0, 50.0, 100.0, 200.0}) {
    const double expected = std::min(60.0, std::sqrt(vc * vc + 2.0 * a_brake * d));
    EXPECT_NEAR(p.at(500.0 - d), expected, 0.02 * expected) << d << " m before the corner";
  }
  EXPECT_NEAR(p.at(50.0), 60.0, 1e-9);
}

// The C5's own limits: top speed where its full-throttle force in the best gear meets drag and rolling resistance,
// which the published figure (172-175 mph, reached in 5th: docs/corvette_c5.md) brackets within 2 %; cornering at
// the margin times the four tires' peak lateral force at the static loads (no downforce on the C5).
TEST(SpeedProfile, TheC5sOwnLimits) {
  const CarParams car = test::c5();
  const AccelLimits lim = car_accel_limits(car, 0.7);
  EXPECT_NEAR(lim.v_max, 173.5 * 0.44704, 0.02 * 173.5 * 0.44704);
  const auto front = make_tire_model(car.front_tire), rear = make_tire_model(car.rear_tire);
  const double W = car.chassis.total_mass * 9.80665, f = car.chassis.front_weight_fraction;
  const double fy = 2.0 * front->peak_fy(0.5 * f * W) + 2.0 * rear->peak_fy(0.5 * (1.0 - f) * W);
  EXPECT_NEAR(lim.lateral(30.0), 0.7 * fy / car.chassis.total_mass, 1e-9);
  EXPECT_GT(lim.braking(30.0), 0.7 * 9.80665 * 0.9);  // street tires: a peak mu near 1
  EXPECT_GT(lim.drive(5.0), 0.0);
  EXPECT_NEAR(lim.drive(lim.v_max), 0.0, 0.05);  // [m/s^2] the root, to the 0.1 m/s search step
}

}  // namespace
}  // namespace apex
