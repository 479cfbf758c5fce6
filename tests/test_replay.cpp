// Replays (.apexreplay): a recorded race re-simulates bit for bit from its first keyframe and from one in the
// middle (the keyframe holds the full state); a file cut anywhere reads up to its last whole chunk and says where;
// a damaged byte is caught by the CRC; a newer format version is refused; the keyframe encoding is exact.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include "default_track.h"
#include "io/replay_codec.h"
#include "io/replay_recorder.h"
#include "sim/race.h"
#include "sim/replay_player.h"
#include "support.h"

namespace apex {

// gtest's name for a solver parameter (found by ADL: in Solver's namespace).
void PrintTo(Solver s, std::ostream* os) { *os << (s == Solver::kWorldStep ? "world" : "quick"); }

namespace {

const LoadedTrack& park() { return test::default_track(); }

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A race recorded once per test process: 3 AI cars, 2 laps of Apex Park at 60 Hz, a keyframe a second; the whole
// race (full_race(), about 220 s), or its first 25 s (opening(), for the tests of the file format: ctest runs each
// test in a process of its own).
struct Recorded {
  std::string path;
  std::string bytes;
  uint64_t final_hash = 0;   // World::state_hash at the end of the race
  uint64_t final_steps = 0;
};

Recorded record_race(double max_time) {
  {
    Recorded out;
    out.path = (std::filesystem::temp_directory_path() / ("apex_test_replay_" + std::to_string(::getpid()) +
                                                          ".apexreplay")).string();
    const CarParams c5 = test::c5();
    const Track& t = park().track;
    auto line = std::make_shared<const RacingLine>(
        minimum_curvature_line(track_corridor(t), racing_line_margin(c5)));
    RaceSettings rs;
    rs.laps = 2;
    Race race(std::make_shared<const GroundMesh>(t.ground), nullptr, t, line, test::at_rate(60.0),
              make_field(c5, "c5", 3, 1, GridOrder::kFastestFirst), rs);
    ReplayHeader h;
    h.apex_version = "test";
    h.verb = "race";
    h.seed = 1;
    h.laps = 2;
    h.ground_hash = ground_hash(race.world().ground());
    for (CarId k = 0; k < race.world().car_count(); ++k)
      h.cars.push_back(ReplayCar{race.entry(k).name, "corvette_c5.toml", race.entry(k).skill.grip,
                                 race.entry(k).skill.reaction, false, race.world().car(k).spawn_pose()});
    {
      ReplayRecorder rec(out.path, h, race.world(), 1.0);
      for (;;) {
        const bool going = race.step();
        rec.after_step();
        if (!going || race.time() >= max_time) break;
      }
      rec.close(race.over() ? race.end_reason() : "stopped");
      EXPECT_FALSE(rec.failed()) << rec.error();
    }
    out.final_hash = race.world().state_hash();
    out.final_steps = race.world().steps();
    out.bytes = read_bytes(out.path);
    std::filesystem::remove(out.path);
    return out;
  }
}

const Recorded& full_race() {
  static const Recorded r = record_race(1e9);
  return r;
}

const Recorded& opening() {
  static const Recorded r = record_race(25.0);
  return r;
}

// A world as the replay's header says: the same car at every recorded spawn, on a copy of the same ground.
std::unique_ptr<World> world_for(const ReplayHeader& h) {
  auto w = std::make_unique<World>(std::make_shared<const GroundMesh>(park().track.ground), h.settings);
  const CarParams c5 = test::c5();
  for (const ReplayCar& c : h.cars) w->add_car(c5, c.spawn);
  return w;
}

ReplayRead read(const std::string& bytes) { return read_replay_scan(scan_replay_bytes(bytes, "r.apexreplay"), "r.apexreplay"); }

// Contract: verification from the first keyframe with the recorded inputs reproduces every keyframe bit for bit,
// to the end of the race, and ends in the very state the race ended in (World::state_hash).
TEST(Replay, RecordedRaceReSimulatesBitIdenticallyFromTheStart) {
  const Recorded& rec = full_race();
  const ReplayRead r = read(rec.bytes);
  ASSERT_TRUE(r.stopped.empty()) << r.stopped;
  ASSERT_TRUE(r.data.end.has_value());
  EXPECT_EQ(r.data.end->reason, "finished");
  ASSERT_EQ(r.data.header.cars.size(), 3u);
  // A keyframe a second over a race of 2 laps (well over a minute), the last one at the finish.
  EXPECT_GT(r.data.keyframes.size(), 60u);
  EXPECT_EQ(r.data.keyframes.back().steps, rec.final_steps);
  EXPECT_EQ(r.data.last_step(), rec.final_steps);
  auto w = world_for(r.data.header);
  const VerifyResult v = verify_replay(*w, r.data, 0);
  EXPECT_FALSE(v.divergence) << "diverged at " << v.divergence->time << " s, car " << v.divergence->car << ": "
                             << v.divergence->difference.field;
  EXPECT_EQ(v.keyframes_compared, r.data.keyframes.size() - 1);
  EXPECT_EQ(w->steps(), rec.final_steps);
  EXPECT_EQ(w->state_hash(), rec.final_hash);
}

// Contract: the keyframe holds the full state. A fresh world put into a keyframe in the middle of the race (cars
// in traffic, tires slipping, gears changing) goes on bit for bit to the end.
TEST(Replay, RestoredFromAMidRaceKeyframeReSimulatesBitIdentically) {
  const Recorded& rec = full_race();
  const ReplayRead r = read(rec.bytes);
  const size_t mid = keyframe_at(r.data, 0.5 * r.data.duration());
  ASSERT_GT(mid, 10u);
  auto w = world_for(r.data.header);
  const VerifyResult v = verify_replay(*w, r.data, mid);
  EXPECT_FALSE(v.divergence) << "diverged at " << v.divergence->time << " s, car " << v.divergence->car << ": "
                             << v.divergence->difference.field;
  EXPECT_EQ(v.keyframes_compared, r.data.keyframes.size() - 1 - mid);
  EXPECT_EQ(w->state_hash(), rec.final_hash);
}

// Contract: the comparison can fail, and names the car and the step: one input changed by a tenth of throttle
// shows at the next keyframe in that car's state and in no other car's first.
TEST(Replay, AChangedInputIsReportedAsADivergenceOfThatCar) {
  ReplayRead r = read(full_race().bytes);
  const size_t k = keyframe_at(r.data, 20.0);
  ReplayInputs& chunk = r.data.inputs.at(k);  // the interval after keyframe k
  ASSERT_EQ(chunk.first_step, r.data.keyframes[k].steps);
  DriverInputs& in = chunk.inputs.at(5 * chunk.cars + 1);  // car 1, the interval's sixth step
  in.throttle = in.throttle > 0.5 ? in.throttle - 0.1 : in.throttle + 0.1;
  auto w = world_for(r.data.header);
  const VerifyResult v = verify_replay(*w, r.data, k);
  ASSERT_TRUE(v.divergence.has_value());
  EXPECT_EQ(v.divergence->car, 1);
  EXPECT_EQ(v.divergence->step, r.data.keyframes[k + 1].steps);
  EXPECT_FALSE(v.divergence->difference.field.empty());
}

// Contract: bit for bit also where the race above never goes: cars pushing each other (car-to-car contacts in
// every step) and a car reset by a call (no input explains it: the recorder saves the states of that step). Verified
// from every keyframe, most of them taken with the cars in contact; with either solver (QuickStep draws on ODE's
// global random generator, whose seed the keyframe holds).
class ReplayContact : public ::testing::TestWithParam<Solver> {};

TEST_P(ReplayContact, CarsInContactAndAResetReSimulateBitIdentically) {
  const auto flat = std::make_shared<const GroundMesh>(make_flat_grid(400.0, 40));
  const CarParams c5 = test::c5();
  SimSettings set = test::at_rate(120.0);
  set.solver.solver = GetParam();
  const std::vector<SpawnPose> spawns = {SpawnPose{Vec3(0, 0, 0), 0.0}, SpawnPose{Vec3(-5.2, 0.3, 0), 0.0},
                                         SpawnPose{Vec3(-10.4, -0.4, 0), 0.05}};
  World w(flat, set);
  ReplayHeader h;
  for (size_t k = 0; k < spawns.size(); ++k) {
    w.add_car(c5, spawns[k]);
    h.cars.push_back(ReplayCar{"car-" + std::to_string(k + 1), "c5", 0, 0, true, spawns[k]});
  }
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("apex_test_contact_" + std::to_string(::getpid()) + ".apexreplay")).string();
  int touching_steps = 0;
  {
    ReplayRecorder rec(path, h, w, 0.25);
    std::vector<DriverInputs> in(3);
    for (int i = 0; i < 6 * 120; ++i) {
      // Car 0 in neutral, rolling; cars 1 and 2 push from behind, steering a little into and out of each other.
      for (int k = 1; k < 3; ++k) {
        in[k].gear = 1;
        in[k].throttle = 0.5;
        in[k].steer_angle = 0.02 * std::sin(0.01 * i * k);
      }
      w.step(in);
      for (auto& x : in) x.gear = kGearKeep;
      if (i == 3 * 120) w.car(2).reset(SpawnPose{Vec3(30, 20, 0), 1.0});
      rec.after_step();
      touching_steps += w.car(0).body().car_contacts() > 0;
    }
    rec.close("done");
    ASSERT_FALSE(rec.failed()) << rec.error();
  }
  EXPECT_GT(touching_steps, 2 * 120) << "the cars were meant to push each other for seconds";
  const ReplayRead r = read(read_bytes(path));
  std::filesystem::remove(path);
  size_t overrides = 0;
  for (const ReplayInputs& in : r.data.inputs) overrides += in.overrides.size();
  EXPECT_EQ(overrides, 3u);  // the reset: every car's state at that step
  for (size_t from = 0; from + 1 < r.data.keyframes.size(); ++from) {
    World again(flat, set);
    for (const ReplayCar& c : r.data.header.cars) again.add_car(c5, c.spawn);
    const VerifyResult v = verify_replay(again, r.data, from);
    ASSERT_FALSE(v.divergence) << "from keyframe " << from << ": diverged at " << v.divergence->time << " s, car "
                               << v.divergence->car << ": " << v.divergence->difference.field;
    EXPECT_EQ(again.state_hash(), w.state_hash()) << "from keyframe " << from;
  }
}

INSTANTIATE_TEST_SUITE_P(Solvers, ReplayContact, ::testing::Values(Solver::kWorldStep, Solver::kQuickStep),
                         [](const auto& info) { return info.param == Solver::kWorldStep ? "WorldStep" : "QuickStep"; });

// Contract: a recording cut at any byte (a crash, a full disk) reads up to its last whole chunk, never past it,
// says where it was cut, and never throws unless not even the preamble and header survived.
TEST(Replay, CutAtRandomBytesReadsToTheLastWholeChunk) {
  const std::string& full = opening().bytes;
  const ReplayScan whole = scan_replay_bytes(full, "r");
  ASSERT_FALSE(whole.damaged());
  std::mt19937_64 rng(20261217);
  std::uniform_int_distribution<size_t> at(0, full.size() - 1);
  for (int trial = 0; trial < 25; ++trial) {
    const size_t n = trial == 0 ? kReplayPreambleBytes + 5 : at(rng);
    const std::string cut = full.substr(0, n);
    if (n < kReplayPreambleBytes) {
      EXPECT_THROW(scan_replay_bytes(cut, "r"), InputError) << n;
      continue;
    }
    const ReplayScan s = scan_replay_bytes(cut, "r");
    // Exactly the whole chunks before the cut.
    size_t expect = 0;
    while (expect < whole.chunks.size() &&
           whole.chunks[expect].offset + kReplayChunkOverhead + whole.chunks[expect].payload.size() <= n)
      ++expect;
    ASSERT_EQ(s.chunks.size(), expect) << "cut at " << n;
    const uint64_t end = expect == 0 ? kReplayPreambleBytes
                                     : s.chunks.back().offset + kReplayChunkOverhead + s.chunks.back().payload.size();
    if (end == n) {
      EXPECT_FALSE(s.damaged()) << n;  // cut on a chunk boundary: nothing lost but what was never written
    } else {
      ASSERT_TRUE(s.damaged()) << n;
      EXPECT_EQ(s.cut_at, end);
      EXPECT_EQ(s.cut_chunk, expect);
      EXPECT_NE(s.cut_reason.find("cut short"), std::string::npos) << s.cut_reason;
    }
    if (expect == 0) {
      EXPECT_THROW(read_replay_scan(s, "r"), InputError) << n;  // no header: nothing to read
      continue;
    }
    const ReplayRead r = read_replay_scan(s, "r.apexreplay");
    if (s.damaged()) {
      EXPECT_NE(r.stopped.find("r.apexreplay: cut at byte " + std::to_string(end) + " (chunk " +
                               std::to_string(expect) + "): read up to "),
                std::string::npos)
          << r.stopped;
    }
    if (!r.data.keyframes.empty()) {
      EXPECT_LE(r.data.keyframes.back().steps, r.data.last_step());
    }
  }
}

// Contract: what a cut file still holds verifies like the whole file, up to its last keyframe.
TEST(Replay, ACutFileVerifiesUpToItsLastKeyframe) {
  const std::string& full = opening().bytes;
  const ReplayRead r = read(full.substr(0, full.size() / 2 + 7));
  ASSERT_FALSE(r.stopped.empty());
  ASSERT_GT(r.data.keyframes.size(), 5u);
  EXPECT_FALSE(r.data.end.has_value());
  auto w = world_for(r.data.header);
  const VerifyResult v = verify_replay(*w, r.data, 0);
  EXPECT_FALSE(v.divergence);
  EXPECT_EQ(v.keyframes_compared, r.data.keyframes.size() - 1);
}

// Contract: a byte changed in the middle of the file is caught by its chunk's CRC: reading stops at that chunk.
TEST(Replay, ACorruptedByteIsDetectedByTheCrc) {
  const std::string& full = opening().bytes;
  const ReplayScan whole = scan_replay_bytes(full, "r");
  const ReplayChunk& victim = whole.chunks[whole.chunks.size() / 2];
  for (size_t into : {size_t{9}, victim.payload.size() / 2, victim.payload.size() + 8}) {
    std::string bad = full;
    bad[victim.offset + into] = static_cast<char>(bad[victim.offset + into] ^ 0x10);
    const ReplayScan s = scan_replay_bytes(bad, "r");
    ASSERT_TRUE(s.damaged());
    EXPECT_EQ(s.cut_at, victim.offset);
    EXPECT_EQ(s.cut_chunk, whole.chunks.size() / 2);
    EXPECT_NE(s.cut_reason.find("CRC"), std::string::npos) << s.cut_reason;
  }
}

// Contract: a chunk whose CRC holds but whose payload is wrong (a bug in a writer, or damage the CRC missed) is
// never trusted past its bounds: random bytes changed in the payloads, the CRCs made to match, the file still reads
// (up to the chunk that does not decode, which it names) or is refused with an InputError; it never crashes.
TEST(Replay, PayloadsThatDoNotDecodeStopTheReadingCleanly) {
  const std::string& full = opening().bytes;
  const ReplayScan whole = scan_replay_bytes(full, "r");
  std::mt19937_64 rng(16);
  int stopped = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::string bad = full;
    const ReplayChunk& c = whole.chunks[rng() % std::min<size_t>(whole.chunks.size(), 8)];
    const size_t len = c.payload.size();
    for (int k = 0; k < 1 + static_cast<int>(rng() % 4); ++k) {
      // Mostly the payload, sometimes the length field (a payload longer or shorter than its chunk).
      const size_t at = rng() % 6 == 0 ? c.offset + 4 + rng() % 4 : c.offset + 8 + rng() % std::max<size_t>(len, 1);
      bad[at] = static_cast<char>(rng());
    }
    // Recompute the CRC over what the (possibly changed) length now says the chunk is, where it still fits.
    ByteReader head(std::string_view(bad).substr(c.offset + 4, 4));
    const uint32_t n = head.u32();
    if (c.offset + 12 + n <= bad.size()) {
      const uint32_t crc = crc32_of(std::string_view(bad).substr(c.offset, 8 + n));
      for (int i = 0; i < 4; ++i) bad[c.offset + 8 + n + i] = static_cast<char>((crc >> (8 * i)) & 0xff);
    }
    try {
      const ReplayRead r = read_replay_scan(scan_replay_bytes(bad, "m"), "m");
      stopped += !r.stopped.empty();
      for (const WorldState& k : r.data.keyframes) EXPECT_EQ(k.cars.size(), r.data.header.cars.size());
    } catch (const InputError&) {
      ++stopped;  // the header itself did not decode
    }
  }
  EXPECT_GT(stopped, 100);  // most changes are caught; some (a changed double) are valid data
}

// Contract: a file from a newer format version, or not a replay at all, is refused with a message that says so.
TEST(Replay, ANewerFormatVersionIsRefusedClearly) {
  std::string newer = opening().bytes.substr(0, 4096);
  const uint32_t v = kReplayFormatVersion + 1;
  for (int i = 0; i < 4; ++i) newer[8 + i] = static_cast<char>((v >> (8 * i)) & 0xff);
  try {
    scan_replay_bytes(newer, "new.apexreplay");
    FAIL() << "a newer version was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("format version " + std::to_string(v)), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("newer apex"), std::string::npos) << e.what();
  }
  std::string other = opening().bytes.substr(0, 64);
  other[0] = 'X';
  EXPECT_THROW(scan_replay_bytes(other, "x"), InputError);
}

// Contract: a keyframe decodes to the very bits it was encoded from, and a one-ulp change in any quantity is a
// difference that names that quantity.
TEST(Replay, KeyframeEncodingIsExactAndDifferencesAreNamed) {
  const ReplayRead r = read(opening().bytes);
  const WorldState& k = r.data.keyframes.at(r.data.keyframes.size() / 2);
  const WorldState back = decode_keyframe(encode_keyframe(k));
  ASSERT_EQ(back.cars.size(), k.cars.size());
  for (size_t c = 0; c < k.cars.size(); ++c) EXPECT_TRUE(first_difference(k.cars[c], back.cars[c]).empty());
  SimCarState moved = k.cars[2];
  moved.tire[kRearRight].slip_angle = std::nextafter(moved.tire[kRearRight].slip_angle, 1.0);
  EXPECT_EQ(first_difference(k.cars[2], moved).field, "tire.rr.slip_angle");
  moved = k.cars[2];
  moved.drive.gearbox.gear += 1;
  EXPECT_EQ(first_difference(k.cars[2], moved).field, "gearbox.gear");
  EXPECT_THROW(decode_keyframe(encode_keyframe(k).substr(0, 100)), ReplayFormatError);
}


// Contract: a seek lands on the very state a playback from the start reaches at that time (the keyframe at or
// before it, then the recorded inputs): the state hash equals the one of playing straight through to the same step,
// forward, backward, between keyframes, at the start and past the end (clamped to the last recorded step).
TEST(ReplayPlayer, SeekLandsBitIdenticallyOnTheStateOfPlayingStraightThrough) {
  const ReplayRead r = read(opening().bytes);
  auto straight = world_for(r.data.header);
  ReplayPlayback through(*straight, r.data, 0);
  std::vector<uint64_t> hash{straight->state_hash()};  // hash[n]: after n steps from the first keyframe
  while (through.step()) hash.push_back(straight->state_hash());
  ASSERT_GT(hash.size(), 1000u) << "25 s at 60 Hz";
  auto w = world_for(r.data.header);
  ReplayPlayer player(*w, r.data);
  const double t0 = r.data.keyframes.front().time, dt = w->dt();
  const uint64_t s0 = r.data.keyframes.front().steps;
  for (double t : {20.0, 12.37, 3.0, 12.37, 0.5 * dt, 1e6}) {
    player.seek(t);
    // The steps of a playback from the start whose end time is at or before t (the last one for a time past it).
    const size_t n = std::min<size_t>(hash.size() - 1, static_cast<size_t>(std::floor((t - t0) / dt + 1e-3)));
    EXPECT_EQ(w->steps(), s0 + n) << "seek to " << t << " s";
    EXPECT_EQ(w->state_hash(), hash[n]) << "seek to " << t << " s: not the state of playing straight through";
    EXPECT_LE(w->time(), t + 1e-3 * dt) << "never past the time asked for";
  }
  EXPECT_NEAR(player.end_time(), t0 + (hash.size() - 1) * dt, 1e-6) << "the end is the last recorded step";
}

// Contract: slow motion steps the recorded world at its speed times real time: frames of 1/60 s at 1/8, 1/4, 1/2, 1
// and 2x advance a 60 Hz recording by 1/8 .. 2 steps a frame (within one step over 240 frames), never more than
// ceil(speed) steps in one frame; paused, not at all.
TEST(ReplayPlayer, SlowMotionStepsTheRecordedWorldAtItsSpeedPerFrame) {
  const ReplayRead r = read(opening().bytes);
  auto w = world_for(r.data.header);
  ReplayPlayer player(*w, r.data);
  const double frame = 1.0 / 60.0;
  for (int i = 0; i < kReplaySpeedCount; ++i) {
    player.seek(1.0);
    player.set_speed_index(i);
    const double speed = kReplaySpeeds[i];
    const uint64_t before = w->steps();
    int most = 0, counted = 0;
    for (int f = 0; f < 240; ++f) {
      const int n = player.advance(frame, [&] { ++counted; });
      most = std::max(most, n);
    }
    const double expected = 240 * frame * speed / w->dt();
    EXPECT_NEAR(static_cast<double>(w->steps() - before), expected, 1.0) << "speed " << speed;
    EXPECT_EQ(static_cast<uint64_t>(counted), w->steps() - before) << "after_step once a step";
    EXPECT_LE(most, static_cast<int>(std::ceil(speed)) + 1) << "speed " << speed << ": steps spread over the frames";
  }
  player.toggle_pause();
  const uint64_t before = w->steps();
  for (int f = 0; f < 60; ++f) player.advance(frame);
  EXPECT_EQ(w->steps(), before) << "paused: the world stands";
}

// Contract: the lap starts found on the keyframes are the race's own lap times: the leader's second lap starts
// where its first lap ended, within a twentieth of a second (the crossing interpolated between keyframes 1 s apart
// on the straight), and the lap under way at a time is counted from them.
TEST(ReplayPlayer, LapStartsOfACarAreItsCrossingsOfTheLine) {
  const Recorded& rec = full_race();
  const ReplayRead r = read(rec.bytes);
  const Track& t = park().track;
  const Gate gate = start_finish_gate(t, t.ground);
  // The same race's own timing of car 0 (the race's sessions), by re-simulating it.
  auto w = world_for(r.data.header);
  ReplayPlayback play(*w, r.data, 0);
  LapTimer timer(gate);
  timer.start(w->time(), w->car(0).snapshot().chassis.position);
  while (play.step()) timer.update(w->time(), w->car(0).snapshot().chassis.position);
  ASSERT_GE(timer.laps().size(), 2u);
  const std::vector<double> starts = replay_lap_starts(r.data, 0, gate);
  ASSERT_GE(starts.size(), 3u) << "lap 1 from the grid, lap 2, and the lap after the flag";
  EXPECT_NEAR(starts[0], r.data.keyframes.front().time, 1e-9) << "a standing start times lap 1 from the start";
  for (size_t i = 0; i < 2; ++i)
    EXPECT_NEAR(starts[i + 1], timer.laps()[i].end, 0.05) << "lap " << i + 2 << " starts where lap " << i + 1 << " ends";
  EXPECT_EQ(replay_lap_at(starts, starts[1] - 0.01), 1);
  EXPECT_EQ(replay_lap_at(starts, starts[1] + 0.01), 2);
}

}  // namespace
}  // namespace apex
