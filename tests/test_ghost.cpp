// The ghost (issue 16): a lap's poses sampled at a fixed rate from the start-line crossing, interpolated between
// samples; kept in the lap database per car and track (schema v3) so the next session finds it; replaced by a faster
// valid lap only; an invalid lap never becomes it; another car file does not see it. A car on a circle of known
// radius and speed is the lap, so every pose has a closed form to compare with.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/drive_ghost.h"
#include "app/lap_recorder.h"
#include "io/car_loader.h"
#include "sim/ghost.h"
#include "store/lap_database.h"
#include "support.h"

namespace apex {
namespace {

namespace fs = std::filesystem;

constexpr double kR = 50.0;       // [m] the circle's radius, centre at the origin, driven anticlockwise
constexpr double kHz = 250.0;     // [Hz] step rate
constexpr double kSpinR = 0.33;   // [m] rolling radius of the wheels' spin
constexpr double kSteer = 0.05;   // [rad]

// The start/finish gate across the circle at angle 0 (the car crosses it heading +y).
Gate gate() { return Gate{"start", Vec3(kR - 6.0, 0, 0), Vec3(kR + 6.0, 0, 0)}; }

// The car at angle theta [rad] on the circle at time t, speed v [m/s].
SimSnapshot on_circle(double theta, double t, double v) {
  SimSnapshot s;
  s.time = t;
  s.chassis.position = Vec3(kR * std::cos(theta), kR * std::sin(theta), 0.5);
  s.chassis.orientation = Quat(Eigen::AngleAxisd(theta + M_PI / 2, Vec3::UnitZ()));
  for (int i = 0; i < kNumWheels; ++i) {
    const Vec3 offset((i < 2 ? 1.4 : -1.2), (i % 2 == 0 ? 0.8 : -0.8), -0.2);
    s.wheels[i].center = s.chassis.position + s.chassis.orientation * offset;
    s.wheels[i].steer = i < 2 ? kSteer : 0.0;
    s.wheels[i].spin = v / kSpinR;
  }
  s.speed = v;
  return s;
}

// Drives the circle at 250 Hz from angle `from` [rad] (-2: an out-lap to the gate; -0.2: 10 m behind the line, a
// standing start that times lap 1 from the grid), lap k (1, 2, ...) at speeds[k - 1], until
// every lap in `speeds` is done; `each(prev, cur, timer, completed lap)` after every step, `invalid[k - 1]` set:
// lap k is invalidated half way round.
// `finish`: point to point, a finish line of its own (each "lap" a run from the start line to it).
template <class F>
void drive_laps(const std::vector<double>& speeds, const std::vector<bool>& invalid, F&& each, double from = -2.0,
                const std::optional<Gate>& finish = {}) {
  LapTimer timer(gate(), {}, finish);
  double theta = from, t = 0.0;
  SimSnapshot cur = on_circle(theta, t, speeds[0]);
  timer.start(t, cur.chassis.position);
  while (timer.laps().size() < speeds.size()) {
    const size_t k = std::min(timer.laps().size(), speeds.size() - 1);
    const double v = speeds[k];
    const SimSnapshot prev = cur;
    theta += v / kR / kHz;
    t += 1.0 / kHz;
    cur = on_circle(theta, t, v);
    const std::optional<LapTime> lap = timer.update(t, cur.chassis.position);
    if (timer.timing() && k < invalid.size() && invalid[k] && std::fmod(theta, 2 * M_PI) > M_PI) timer.invalidate(LapInvalid::kTrackLimits);
    each(prev, cur, timer, lap);
  }
}

double heading_of(const Eigen::Quaternionf& q) {
  const Eigen::Vector3f x = q * Eigen::Vector3f::UnitX();
  return std::atan2(x.y(), x.x());
}

double angle_diff(double a, double b) { return std::remainder(a - b, 2 * M_PI); }

// Contract: a lap is sampled at 30 Hz from its crossing (sample 0 on the line) to the crossing that ends it, and a
// pose between two samples is the car's true pose there within 5 mm (the chord's sagitta on R = 50 m at 20 m/s and
// 30 Hz is 1.1 mm; float positions 4 um), its heading within 1 mrad and the wheels' rolling angle within 0.01 rad; no
// pose before the start or after the lap's time.
TEST(Ghost, PoseBetweenSamplesIsTheTrueOneWithinTolerance) {
  const double v = 20.0;
  GhostRecorder rec;
  std::optional<GhostLap> lap;
  drive_laps({v}, {}, [&](const SimSnapshot& prev, const SimSnapshot& cur, const LapTimer& timer, const auto&) {
    if (auto g = rec.update(prev, cur, timer)) lap = std::move(g);
  });
  ASSERT_TRUE(lap.has_value());
  const double period = 2 * M_PI * kR / v;
  EXPECT_NEAR(lap->lap_time, period, 1e-6) << "the timer's lap, a full circle";
  EXPECT_TRUE(lap->valid);
  EXPECT_EQ(lap->samples.size(), static_cast<size_t>(std::floor(period * 30.0)) + 2) << "0 .. lap_time at 30 Hz, and the end";
  EXPECT_NEAR(lap->samples.front().position.y(), 0.0f, 1e-4) << "sample 0 is on the line";
  for (double t : {0.0173, 1.0 / 60.0, 5.0, 7.77777, period - 0.01}) {
    const std::optional<GhostSample> g = lap->at(t);
    ASSERT_TRUE(g.has_value()) << t;
    const double theta = v * t / kR;  // from the crossing at angle 0
    const SimSnapshot truth = on_circle(theta, t, v);
    EXPECT_LT((g->position.cast<double>() - truth.chassis.position).norm(), 5e-3) << "at " << t << " s";
    EXPECT_LT(std::abs(angle_diff(heading_of(g->orientation), theta + M_PI / 2)), 1e-3) << "at " << t << " s";
    EXPECT_LT((g->wheels[0].center.cast<double>() - truth.wheels[0].center).norm(), 5e-3) << "at " << t << " s";
    EXPECT_NEAR(g->wheels[0].steer, kSteer, 1e-6);
    const double rolled = g->wheels[2].spin_angle - lap->samples.front().wheels[2].spin_angle;  // since the crossing
    EXPECT_LT(std::abs(std::remainder(rolled - v / kSpinR * t, 2 * M_PI)), 0.01) << "rolling angle at " << t << " s";
  }
  EXPECT_FALSE(lap->at(-0.01).has_value()) << "not before the crossing";
  EXPECT_FALSE(lap->at(period + 0.05).has_value()) << "finished after its lap time";
}

// Contract: the bytes the database keeps decode to the very samples (float bits); a blob cut short is refused.
TEST(Ghost, EncodingRoundTripsExactlyAndACutBlobIsRefused) {
  GhostRecorder rec;
  std::optional<GhostLap> lap;
  drive_laps({30.0}, {}, [&](const SimSnapshot& p, const SimSnapshot& c, const LapTimer& timer, const auto&) {
    if (auto g = rec.update(p, c, timer)) lap = std::move(g);
  });
  ASSERT_TRUE(lap.has_value());
  const std::string bytes = encode_ghost(*lap);
  EXPECT_EQ(bytes.size(), lap->samples.size() * 27 * 4);
  const std::vector<GhostSample> back = decode_ghost(bytes);
  ASSERT_EQ(back.size(), lap->samples.size());
  for (size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].position, lap->samples[i].position);
    EXPECT_EQ(back[i].orientation.coeffs(), lap->samples[i].orientation.coeffs());
    EXPECT_EQ(back[i].wheels[3].spin_angle, lap->samples[i].wheels[3].spin_angle);
  }
  EXPECT_THROW(decode_ghost(bytes.substr(0, bytes.size() - 3)), std::invalid_argument);
  EXPECT_THROW(decode_ghost(""), std::invalid_argument);
}

struct TempDir {
  fs::path path;
  TempDir() {
    char tmpl[] = "/tmp/apex_ghost_XXXXXX";
    path = mkdtemp(tmpl);
  }
  ~TempDir() { fs::remove_all(path); }
};

SessionRecord practice() {
  SessionRecord s;
  s.kind = "practice";
  s.rate_hz = kHz;
  s.solver = "world";
  s.apex_version = "test";
  return s;
}

// One session of laps at `speeds` with DriveGhost over a recorder of the database `db`; the laps it made the ghost
// (1-based), and the ghost at the end.
struct Session {
  std::vector<int> became_ghost;
  GhostLap ghost;
  bool started_with_ghost = false;
  double started_ghost_time = 0.0;
  std::optional<GhostSample> shown;  // the ghost's pose about 3 s into the last lap
  double shown_at = 0.0;             // [s] the driver's time into that lap then
};
Session run_session(const std::string& db, const CarParams& car, const std::vector<double>& speeds,
                    const std::vector<bool>& invalid = {}, double from = -2.0) {
  DatabaseOptions o;
  o.file = db;
  LapRecorder rec(o, practice(), TrackSource{"", "skidpad"});
  const int handle = rec.car(car);
  DriveGhost ghost(&rec, handle);
  Session s;
  s.started_with_ghost = ghost.has_ghost();
  s.started_ghost_time = ghost.lap().lap_time;
  drive_laps(speeds, invalid, [&](const SimSnapshot& p, const SimSnapshot& c, const LapTimer& timer,
                                  const std::optional<LapTime>& lap) {
    const int64_t id = lap ? rec.lap(handle, "you", *lap) : 0;
    if (ghost.after_step(p, c, timer, id)) s.became_ghost.push_back(static_cast<int>(timer.laps().size()));
    if (timer.laps().size() + 1 == speeds.size() && timer.timing() && std::abs(timer.current(c.time) - 3.0) < 0.5 / kHz)
      s.shown = ghost.at(c.time), s.shown_at = timer.current(c.time);
  }, from);
  s.ghost = ghost.lap();
  return s;
}

// Contract: the ghost is stored so that the next session finds it: its poses and its lap time (the recorded lap's)
// come back; a faster valid lap replaces it, a slower one does not, an invalid one never becomes it however fast;
// the ghost drives by the time since the driver's crossing; a different car file does not see it.
TEST(Ghost, StoredBestValidLapIsTheNextSessionsGhostPerCarFile) {
  TempDir d;
  const std::string db = (d.path / "laps.sqlite").string();
  const CarParams c5 = test::c5();
  // Lap 1 at 20 m/s (the first ghost), lap 2 at 25 m/s but invalid, lap 3 at 22 m/s (faster: the ghost), lap 4 at 21.
  const Session first = run_session(db, c5, {20.0, 25.0, 22.0, 21.0}, {false, true, false, false});
  EXPECT_FALSE(first.started_with_ghost) << "an empty database has no ghost";
  EXPECT_EQ(first.became_ghost, (std::vector<int>{1, 3})) << "the first lap, then the faster valid one only";
  // (the speed of a lap starts one step after its crossing: the laps' times are the circle's within two steps)
  EXPECT_NEAR(first.ghost.lap_time, 2 * M_PI * kR / 22.0, 2.0 / kHz);
  ASSERT_TRUE(first.shown.has_value()) << "the ghost shows 3 s into lap 4";
  EXPECT_LT((first.shown->position - first.ghost.at(first.shown_at)->position).norm(), 1e-4f)
      << "by the driver's time since the crossing";
  EXPECT_NEAR(first.shown_at, 3.0, 1.0 / kHz);

  // The next session: the stored ghost, exactly as it was, with its recorded lap time.
  DatabaseOptions o;
  o.file = db;
  LapRecorder rec(o, practice(), TrackSource{"", "skidpad"});
  DriveGhost next(&rec, rec.car(c5));
  ASSERT_TRUE(next.has_ghost());
  EXPECT_EQ(next.lap().lap_time, first.ghost.lap_time) << "the lap's recorded time";
  ASSERT_EQ(next.lap().samples.size(), first.ghost.samples.size());
  EXPECT_EQ(next.lap().samples[100].position, first.ghost.samples[100].position);
  EXPECT_EQ(next.lap().samples.back().orientation.coeffs(), first.ghost.samples.back().orientation.coeffs());
  EXPECT_NE(next.label().find("ghost: 0:14.280 (best on this car and track)"), std::string::npos) << next.label();

  // A slower session leaves it; a faster one replaces it for the session after.
  const Session slower = run_session(db, c5, {21.0});
  EXPECT_TRUE(slower.started_with_ghost);
  EXPECT_TRUE(slower.became_ghost.empty());
  const Session faster = run_session(db, c5, {23.0});
  EXPECT_EQ(faster.became_ghost, (std::vector<int>{1}));
  EXPECT_NEAR(run_session(db, c5, {10.0}).started_ghost_time, faster.ghost.lap_time, 1e-12);
  EXPECT_NEAR(faster.ghost.lap_time, 2 * M_PI * kR / 23.0, 2.0 / kHz);

  // The car file with one value changed is another car: no ghost for it.
  fs::create_directories(d.path / "cars");
  fs::create_directory_symlink(test::source_path("params/tires"), d.path / "tires");
  std::ifstream in(test::source_path("params/cars/corvette_c5.toml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string changed = text.str();
  const size_t at = changed.find("total_mass_kg = 1470");
  ASSERT_NE(at, std::string::npos);
  changed.replace(at, 20, "total_mass_kg = 1480");
  std::ofstream(d.path / "cars" / "heavier.toml") << changed;
  const Session other = run_session(db, load_car((d.path / "cars" / "heavier.toml").string()), {24.0});
  EXPECT_FALSE(other.started_with_ghost) << "another car file does not see the C5's ghost";
}

// Contract: a standing start's lap 1 (timed from the grid, 10 m behind the line) never becomes the ghost, however
// fast: a ghost is a flying lap. With a ghost kept, the ghost waits on the grid lap until the driver crosses the line
// just ahead, then goes by the time since that crossing (within a step), not by the lap clock that started at rest.
TEST(Ghost, StandingStartLapIsNoGhostAndTheGhostStartsAtTheLineAhead) {
  TempDir d;
  const std::string db = (d.path / "laps.sqlite").string();
  const CarParams c5 = test::c5();
  const Session grid = run_session(db, c5, {30.0, 20.0}, {}, -0.2);
  EXPECT_EQ(grid.became_ghost, (std::vector<int>{2})) << "lap 2, the flying one, though lap 1 was faster";

  DatabaseOptions o;
  o.file = db;
  LapRecorder rec(o, practice(), TrackSource{"", "skidpad"});
  DriveGhost ghost(&rec, rec.car(c5));
  ASSERT_TRUE(ghost.has_ghost());
  const double crossing = 0.2 * kR / 20.0;  // [s] 10 m to the line at 20 m/s
  int before = 0, after = 0;
  drive_laps({20.0}, {}, [&](const SimSnapshot& p, const SimSnapshot& c, const LapTimer& timer, const auto&) {
    ghost.after_step(p, c, timer, 0);
    if (c.time < crossing - 2.0 / kHz) before += ghost.at(c.time).has_value();
    if (std::abs(c.time - (crossing + 4.0)) < 0.5 / kHz) {
      ASSERT_TRUE(ghost.at(c.time).has_value());
      const double off = (ghost.at(c.time)->position - ghost.lap().at(4.0)->position).norm();
      EXPECT_LT(off, 20.0 * 1.5 / kHz) << "4 s after the crossing, within a step and a half of travel";
      ++after;
    }
  }, -0.2);
  EXPECT_EQ(before, 0) << "no ghost on the grid before the line";
  EXPECT_EQ(after, 1);
}

// Point to point (a hill climb): a run is sampled from the start line to the finish line, a quarter of the circle
// on, and is a ghost like a lap: its time the quarter's at its speed, its last pose on the finish line, no samples
// from the way back round to the start; the next run, faster, is one too.
TEST(Ghost, APointToPointRunIsSampledFromTheStartLineToTheFinish) {
  const Gate finish{"finish", Vec3(0, kR - 6.0, 0), Vec3(0, kR + 6.0, 0)};  // at angle pi / 2, inner end on the left
  GhostRecorder rec;
  std::vector<GhostLap> runs;
  drive_laps({20.0, 25.0}, {}, [&](const SimSnapshot& p, const SimSnapshot& c, const LapTimer& timer, const auto&) {
    if (auto g = rec.update(p, c, timer)) runs.push_back(std::move(*g));
  }, -0.2, finish);
  ASSERT_EQ(runs.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    const double v = k == 0 ? 20.0 : 25.0, quarter = 0.5 * M_PI * kR / v;
    EXPECT_NEAR(runs[k].lap_time, quarter, 1e-3) << "run " << k + 1;
    EXPECT_NEAR(static_cast<double>(runs[k].samples.size()), quarter * runs[k].sample_hz + 2.0, 1.5);
    EXPECT_NEAR((runs[k].at(0.0)->position.cast<double>() - Vec3(kR, 0, 0.5)).norm(), 0.0, 0.5 * v / kHz);
    EXPECT_NEAR((runs[k].at(runs[k].lap_time)->position.cast<double>() - Vec3(0, kR, 0.5)).norm(), 0.0, 0.05);
  }
}

// Contract: the store itself refuses an invalid lap as a ghost, keeps the faster of two, and keys it by car and track.
TEST(Ghost, DatabaseKeepsOnlyTheFastestValidLapPerCarAndTrack) {
  TempDir d;
  LapDatabase db((d.path / "laps.sqlite").string());
  const TrackRecord track = track_record(TrackSource{"", "skidpad"});
  const int64_t s = db.begin_session(practice(), db.track(track));
  const int64_t car = db.car(CarRecord{"00000000000000c5", "C5", "/c5.toml", ""});
  const auto lap = [&](int n, double t, bool valid) {
    LapRecord l;
    l.driver = "you", l.number = n, l.time_s = t, l.valid = valid;
    return db.add_lap(s, car, l);
  };
  EXPECT_TRUE(db.save_ghost(lap(1, 100.0, true), 30.0, std::string(108, 'a')));
  EXPECT_FALSE(db.save_ghost(lap(2, 90.0, false), 30.0, std::string(108, 'b'))) << "invalid: never the ghost";
  EXPECT_FALSE(db.save_ghost(lap(3, 101.0, true), 30.0, std::string(108, 'c'))) << "slower";
  std::optional<GhostRecord> g = db.ghost("00000000000000c5", track.hash);
  ASSERT_TRUE(g.has_value());
  EXPECT_EQ(g->lap_time_s, 100.0);
  EXPECT_EQ(g->samples, std::string(108, 'a'));
  EXPECT_TRUE(db.save_ghost(lap(4, 99.5, true), 50.0, std::string(216, 'd'))) << "faster and valid";
  g = db.ghost("00000000000000c5", track.hash);
  ASSERT_TRUE(g.has_value());
  EXPECT_EQ(g->lap_time_s, 99.5);
  EXPECT_EQ(g->sample_hz, 50.0);
  EXPECT_EQ(g->samples.size(), 216u);
  EXPECT_FALSE(db.ghost("00000000000000aa", track.hash).has_value()) << "another car";
  EXPECT_FALSE(db.ghost("00000000000000c5", "0000000000000000").has_value()) << "another track";
}

}  // namespace
}  // namespace apex
