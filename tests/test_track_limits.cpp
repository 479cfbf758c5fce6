// Track limits with the simulation's own wheel contacts (no mocks): timed laps of a ring circuit built here, with
// asphalt, curbs and grass from params/surfaces.toml, driven by the lap driver on a chosen line; a wall met head
// on at walking pace; and the rules file's strict loading.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "error_of.h"
#include "io/rules_loader.h"
#include "io/surfaces_loader.h"
#include "sim/lap.h"
#include "support.h"
#include "track/track_build.h"
#include "track_fixtures.h"

namespace apex {
namespace {

using test::source_path;

// The ring: asphalt from 44 to 56 m radius (a 12 m road round a 50 m centre), curbs 2 m wide on both edges,
// grass inside and outside (20 to 75 m), flat at z = 0, in rings of 2 degree segments.
constexpr double kGrassIn = 20.0, kCurbIn = 42.0, kRoadIn = 44.0, kRoadOut = 56.0, kCurbOut = 58.0, kGrassOut = 75.0;

GroundMesh ring_track(const std::vector<double>& radii, const std::vector<std::string>& surface_of_band) {
  const SurfaceTable table = load_surfaces(source_path("params/surfaces.toml"));
  RawTriangles raw;
  raw.surfaces = table.surfaces();
  const int n = 180;
  for (size_t b = 0; b + 1 < radii.size(); ++b) {
    const int s = table.find(surface_of_band[b]);
    EXPECT_GE(s, 0) << surface_of_band[b];
    for (int i = 0; i < n; ++i) {
      const double a0 = 2.0 * units::kPi * i / n, a1 = 2.0 * units::kPi * (i + 1) / n;
      const uint32_t v = static_cast<uint32_t>(raw.positions.size() / 3);
      for (double r : {radii[b], radii[b + 1]})
        for (double a : {a0, a1}) raw.positions.insert(raw.positions.end(), {r * std::cos(a), r * std::sin(a), 0.0});
      // v: inner a0, inner a1, outer a0, outer a1; counter-clockwise seen from above
      raw.indices.insert(raw.indices.end(), {v, v + 2, v + 3, v, v + 3, v + 1});
      raw.triangle_surface.insert(raw.triangle_surface.end(), 2, static_cast<uint16_t>(s));
    }
  }
  return build_ground(std::move(raw), "ring");
}

GroundMesh ring() {
  return ring_track({kGrassIn, kCurbIn, kRoadIn, kRoadOut, kCurbOut, kGrassOut},
                    {"grass", "curb", "asphalt", "curb", "grass"});
}

// The gate across the ring at angle 0, over the grass as well (the lines driven off the road still cross it);
// the driver runs counter-clockwise, so the inner end is on its left.
Gate ring_gate() { return Gate{"start/finish", Vec3(kGrassIn + 1.0, 0, 0), Vec3(kGrassOut - 1.0, 0, 0)}; }

struct RingLap {
  LapTime lap;
  int max_off = 0;          // most wheels off a road-kind surface at once (the snapshot's own on_road)
  long steps_off = 0;       // steps with at least one wheel off it
  long steps_on_curb = 0;   // steps with at least one wheel on the curb surface
  long steps = 0;
};

// One lap of the ring on a circle of radius r (the lap driver's path), a standing start 0.3 rad behind the gate,
// at a gentle pace the grass's grip holds (0.25 g cornering, 14 m/s at most), under `rules`.
RingLap lap_on_circle(double r, const SessionRules& rules) {
  GroundMesh g = ring();
  for (int i = 0; i < 360; ++i) g.path.emplace_back(r * std::cos(2.0 * units::kPi * i / 360), r * std::sin(2.0 * units::kPi * i / 360));
  g.path_closed = true;
  g.spawn_position = Vec3(r * std::cos(-0.3), r * std::sin(-0.3), 0.0);
  g.spawn_heading = -0.3 + 0.5 * units::kPi;
  const int curb = load_surfaces(source_path("params/surfaces.toml")).find("curb");
  Simulation sim(test::c5(), g, test::at_rate(250));
  LapSession session(ring_gate(), {}, rules, g.path);
  LapSettings set;
  set.limits = AccelLimits::constant(0.25 * test::g0, 0.25 * test::g0, 0.2 * test::g0, 14.0);
  RingLap out;
  const TimedLaps r2 = run_timed_laps(sim, session, 1, set, [&](const SimSnapshot& s) {
    if (session.timer().timing()) {  // the lap under way, not the out-lap
      int off = 0;
      bool on_curb = false;
      for (const WheelSnapshot& w : s.wheels) off += w.contact && !w.on_road, on_curb = on_curb || w.surface == curb;
      out.max_off = std::max(out.max_off, off);
      out.steps_off += off > 0;
      out.steps_on_curb += on_curb;
      ++out.steps;
    }
    return true;
  });
  EXPECT_TRUE(r2.completed) << r2.message;
  if (!r2.laps.empty()) out.lap = r2.laps[0];
  std::printf("line r = %.1f m: lap %.3f s %s%s, at most %d wheels off, %ld of %ld steps a wheel off, %ld on a curb\n",
              r, out.lap.time, out.lap.valid ? "valid" : "invalid: ", lap_invalid_name(out.lap.invalid), out.max_off,
              out.steps_off, out.steps, out.steps_on_curb);
  return out;
}

// A lap on the middle of the road is valid.
TEST(TrackLimits, ALapOnTheRoadIsValid) {
  const RingLap l = lap_on_circle(50.0, SessionRules{});
  EXPECT_TRUE(l.lap.valid);
  EXPECT_EQ(l.max_off, 0);
  EXPECT_GT(l.lap.time, 20.0);  // 314 m at 14 m/s at most
}

// Two wheels on the outer curb all the way round (the car's centre on the road's edge, its track 1.57 m: the
// outer wheels 0.8 m onto the 2 m curb): the curb is track, so the lap is valid and no wheel was ever off.
TEST(TrackLimits, TwoWheelsOnTheCurbKeepTheLapValid) {
  const RingLap l = lap_on_circle(56.0, SessionRules{});
  EXPECT_TRUE(l.lap.valid);
  EXPECT_EQ(l.max_off, 0);
  EXPECT_GT(l.steps_on_curb, l.steps / 2) << "the line does not put wheels on the curb";
}

// The car's centre on the curb's outer edge: the outer wheels 0.8 m onto the grass, the inner ones on the curb: two wheels off is not four, so
// the lap is valid under the default rules; with wheels_off_to_invalidate = 2 the same lap is invalid.
TEST(TrackLimits, TwoWheelsOnTheGrassAreValidUnlessTheRulesSayTwo) {
  const RingLap l = lap_on_circle(58.0, SessionRules{});
  EXPECT_TRUE(l.lap.valid);
  EXPECT_EQ(l.max_off, 2);
  EXPECT_GT(l.steps_off, l.steps / 2) << "the line does not put wheels on the grass";
  SessionRules two;
  two.wheels_off_to_invalidate = 2;
  const RingLap strict = lap_on_circle(58.0, two);
  EXPECT_FALSE(strict.lap.valid);
  EXPECT_EQ(strict.lap.invalid, LapInvalid::kTrackLimits);
}

// All four wheels on the grass (a line 9 m outside the road): the lap is timed and kept, marked invalid for track
// limits, and it is not a best lap.
TEST(TrackLimits, FourWheelsOnTheGrassMakeTheLapInvalid) {
  const RingLap l = lap_on_circle(66.0, SessionRules{});
  EXPECT_GT(l.lap.time, 20.0);
  EXPECT_FALSE(l.lap.valid);
  EXPECT_EQ(l.lap.invalid, LapInvalid::kTrackLimits);
  EXPECT_EQ(l.max_off, 4);
}

// A 200 m x 20 m asphalt strip with a 1.5 m high barrier wall across it at x = 12 m.
GroundMesh strip_with_wall() {
  const SurfaceTable table = load_surfaces(source_path("params/surfaces.toml"));
  RawTriangles raw;
  raw.surfaces = table.surfaces();
  raw.positions = {-100, -10, 0, 100, -10, 0, 100, 10, 0, -100, 10, 0,  // road
                   12, -10, 0, 12, 10, 0, 12, 10, 1.5, 12, -10, 1.5};   // wall
  raw.indices = {0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7};
  const auto asphalt = static_cast<uint16_t>(table.find("asphalt")), barrier = static_cast<uint16_t>(table.find("barrier"));
  raw.triangle_surface = {asphalt, asphalt, barrier, barrier};
  return build_ground(std::move(raw), "strip with a wall");
}

// Rolling into the wall at 3 m/s: the step that touches it reports wall_contact (the body's nose, which overhangs
// the front wheels), none before; the lap under way (a standing start on the line) is then invalid
// for wall contact under the practice rules of the shipped rules file, and still valid under its race rules.
TEST(TrackLimits, AWallTouchedInvalidatesInPracticeNotInARace) {
  const GroundMesh g = strip_with_wall();
  const RulesBook book = load_rules(source_path("params/rules/default.toml"));
  const Gate line{"start/finish", Vec3(2.0, 10.0, 0.0), Vec3(2.0, -10.0, 0.0)};  // 2 m ahead of the spawn
  for (SessionType type : {SessionType::kPractice, SessionType::kRace}) {
    Simulation sim(test::c5(), g, test::at_rate(250));
    for (int i = 0; i < 125; ++i) sim.step(DriverInputs{});  // settle on the springs
    sim.set_initial_speed(3.0);
    LapSession session(line, {}, book.of(type));
    session.start(sim.snapshot());
    ASSERT_TRUE(session.timer().timing()) << "a standing start on the line times lap 1 from the start";
    int first_contact = -1, body_contacts = 0;
    bool tire_on_wall = false;
    for (int i = 0; i < 250 * 15 && first_contact < 0; ++i) {
      sim.step(DriverInputs{});
      session.update(sim.snapshot());
      if (sim.snapshot().wall_contact) {
        first_contact = i, body_contacts = sim.snapshot().chassis_ground_contacts;
        for (const WheelSnapshot& w : sim.snapshot().wheels) tire_on_wall = tire_on_wall || w.barrier;
      }
      if (first_contact < 0) {
        ASSERT_TRUE(session.timer().current_valid()) << "invalid before the wall, step " << i;
      }
    }
    ASSERT_GE(first_contact, 0) << "the car never touched the wall";
    const double nose = sim.snapshot().chassis.position.x();
    EXPECT_GT(nose, 8.0);  // it rolled up to the wall at x = 12 m
    EXPECT_LT(nose, 12.0);
    std::printf("%s: wall touched at x = %.2f m (CG), %d body contact points\n", session_type_name(type), nose,
                body_contacts);
    // The nose (the body box overhangs the front axle by more than a tire radius) meets it before the tires: the
    // contact came through the body's ground contacts (PhysicsCar::chassis_barrier_contact).
    EXPECT_GT(body_contacts, 0);
    EXPECT_FALSE(tire_on_wall);
    if (type == SessionType::kPractice) {
      EXPECT_FALSE(session.timer().current_valid());
      EXPECT_EQ(session.timer().current_invalid(), LapInvalid::kWallContact);
    } else {
      EXPECT_TRUE(session.timer().current_valid());
    }
  }
}

// The shipped rules file: practice and time trial invalidate on track limits and on walls, a race on track limits
// alone; four wheels off, at once.
TEST(Rules, ShippedFileLoads) {
  const RulesBook b = load_rules(source_path("params/rules/default.toml"));
  for (SessionType t : {SessionType::kPractice, SessionType::kTimeTrial, SessionType::kRace}) {
    EXPECT_TRUE(b.of(t).invalidate_on_track_limits) << session_type_name(t);
    EXPECT_EQ(b.of(t).wheels_off_to_invalidate, 4);
    EXPECT_EQ(b.of(t).min_off_time, 0.0);
  }
  EXPECT_TRUE(b.practice.invalidate_on_wall_contact);
  EXPECT_TRUE(b.time_trial.invalidate_on_wall_contact);
  EXPECT_FALSE(b.race.invalidate_on_wall_contact);
}

// The shipped file with one line replaced: the error names the file, the edited line and the key.
std::string error_with(const std::string& from, const std::string& to) {
  std::ifstream in(source_path("params/rules/default.toml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  text.replace(at, from.size(), to);
  const std::string path = test::temp_dir("rules") + "/rules.toml";
  test::write_file(path, text);
  return std::to_string(line) + "|" + test::error_of([&] { load_rules(path); });
}

TEST(Rules, BadInputsNameFileLineAndKey) {
  const std::string dir = test::temp_dir("rules") + "/rules.toml";
  // An unknown key (a typo) in [race].
  std::string e = error_with("[race]\ninvalidate_on_track_limits", "[race]\ninvalidate_on_track_limit");
  const int race_line = std::stoi(e.substr(0, e.find('|'))) + 1;
  EXPECT_EQ(e.substr(e.find('|') + 1), dir + ":" + std::to_string(race_line) +
                                           ": race.invalidate_on_track_limit: unknown key");
  // A boolean given as a string, in [practice].
  e = error_with("invalidate_on_wall_contact = true", "invalidate_on_wall_contact = \"yes\"");
  EXPECT_EQ(e.substr(e.find('|') + 1), dir + ":" + e.substr(0, e.find('|')) +
                                           ": practice.invalidate_on_wall_contact: expected a boolean, got a string");
  // Wheels out of range and not whole.
  e = error_with("wheels_off_to_invalidate = 4", "wheels_off_to_invalidate = 5");
  EXPECT_NE(e.find(": practice.wheels_off_to_invalidate: must be in [1, 4]"), std::string::npos) << e;
  e = error_with("wheels_off_to_invalidate = 4", "wheels_off_to_invalidate = 2.5");
  EXPECT_NE(e.find(": practice.wheels_off_to_invalidate: must be a whole number"), std::string::npos) << e;
  // A negative time.
  e = error_with("min_off_time_s = 0.0", "min_off_time_s = -1.0");
  EXPECT_NE(e.find(": practice.min_off_time_s: must be in [0, 60]"), std::string::npos) << e;
}

}  // namespace
}  // namespace apex

namespace apex {
namespace {

// [race]'s start and finish keys: the shipped values (0.5 m, 10 s, a hold of 0.2 to 3 s, 120 s to finish after
// the winner), each converted once at load; a bad value names the file, its line and the key; the hold's range
// must not be upside down; [race] without one of them is an error (every key is required).
TEST(Rules, RaceStartAndFinishKeys) {
  const RaceRules r = load_rules(source_path("params/rules/default.toml")).race_procedure;
  EXPECT_EQ(r.jump_start_distance, 0.5);
  EXPECT_EQ(r.jump_start_penalty, 10.0);
  EXPECT_EQ(r.lights_hold_min, 0.2);
  EXPECT_EQ(r.lights_hold_max, 3.0);
  EXPECT_EQ(r.finish_window, 120.0);
  const std::string file = test::temp_dir("rules") + "/rules.toml";
  std::string e = error_with("jump_start_penalty_s = 10.0", "jump_start_penalty_s = -1.0");
  EXPECT_EQ(e.substr(e.find('|') + 1),
            file + ":" + e.substr(0, e.find('|')) + ": race.jump_start_penalty_s: must be in [0, 600]");
  e = error_with("jump_start_distance_m = 0.5", "jump_start_distance_m = 0.0");
  EXPECT_EQ(e.substr(e.find('|') + 1),
            file + ":" + e.substr(0, e.find('|')) + ": race.jump_start_distance_m: must be in (0, 10]");
  e = error_with("lights_hold_max_s = 3.0", "lights_hold_max_s = 0.1");
  EXPECT_EQ(e.substr(e.find('|') + 1),
            file + ":" + e.substr(0, e.find('|')) + ": race.lights_hold_max_s: must be >= lights_hold_min_s");
  e = error_with("finish_window_s = 120.0\n", "");
  EXPECT_NE(e.find(": race.finish_window_s: missing required key"), std::string::npos) << e;
}

}  // namespace
}  // namespace apex
