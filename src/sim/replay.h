// A recorded session as data (what an .apexreplay holds, io/replay_codec.h) and its verification: a world built
// again as the header says, put into a keyframe's state and stepped with the recorded inputs must reach every
// later keyframe bit for bit (the simulation is deterministic; a difference is a bug, or a changed file).
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>
#include <string>
#include <vector>

#include "sim/car_state.h"
#include "sim/snapshot.h"
#include "sim/world.h"
#include "track/ground_query.h"
#include "vehicle/driver_inputs.h"

namespace apex {

/// A file the session read, with its size and FNV-1a 64 hash of its bytes when it was recorded.
struct ReplayFileRef {
  std::string role;  ///< "car", "tire", "track", "sidecar", "surfaces"
  std::string path;  ///< as the session opened it
  uint64_t size = 0;
  uint64_t hash = 0;
};

struct ReplayCar {
  std::string name;
  std::string car_file;      ///< the path of its "car" file (ReplayFileRef)
  double grip = 0.0;         ///< AI skill (RaceEntry::skill), for the record; a replay does not run the drivers
  double reaction = 0.0;     ///< [s]
  bool human = false;
  SpawnPose spawn;           ///< where it was built (World::add_car): its joints remember it, so a replay does too
};

struct ReplayHeader {
  std::string apex_version;
  std::string recorded_utc;  ///< "2026-12-17T21:40:00Z"
  std::string verb;          ///< "race", "drive"
  SimSettings settings;
  uint32_t keyframe_steps = 0;   ///< steps between keyframes (and per inputs chunk)
  std::vector<ReplayFileRef> files;
  std::string track_up;          ///< the track's load options (TrackOptions --up, --scale)
  double track_scale = 0.0;
  uint64_t ground_hash = 0;      ///< ground_hash() of the collision ground the session drove on
  uint64_t seed = 0;             ///< the field's seed (make_field)
  int laps = 0;
  std::vector<ReplayCar> cars;   ///< in id order
};

/// A car's state put in by a call after step `step` (a reset: SimCar::placements changed), not by the step.
struct ReplayOverride {
  uint64_t step = 0;  ///< World::steps() after the step it follows
  CarId car = 0;
  SimCarState state;
};

/// The inputs of every car for steps first_step .. first_step + steps - 1 (World::steps() before each step).
struct ReplayInputs {
  uint64_t first_step = 0;
  uint32_t steps = 0;
  uint32_t cars = 0;
  std::vector<DriverInputs> inputs;  ///< steps x cars, step-major
  std::vector<ReplayOverride> overrides;
};

struct ReplayEnd {
  std::string reason;     ///< "finished", "interrupted", ...
  uint64_t steps = 0;
  double time = 0.0;      ///< [s]
};

/// A whole (or cut) recording, decoded.
struct ReplayData {
  ReplayHeader header;
  std::vector<WorldState> keyframes;  ///< by step
  std::vector<ReplayInputs> inputs;   ///< contiguous, by step
  std::optional<ReplayEnd> end;       ///< absent in a file cut short
  /// The steps that the inputs cover from the first keyframe without a gap.
  uint64_t last_step() const;
  double duration() const;            ///< [s] the last keyframe's time (what a verification can reach)
};

/// FNV-1a 64 over a ground's collision arrays (vertices, triangles, their surfaces and the surfaces' friction).
uint64_t ground_hash(const GroundMesh& g);
/// FNV-1a 64 over bytes (the files' content hashes).
uint64_t content_hash(std::string_view bytes);

struct ReplayDivergence {
  uint64_t step = 0;
  double time = 0.0;      ///< [s] of the keyframe where it showed
  CarId car = -1;         ///< -1: a world quantity (time, steps, random generator)
  std::string car_name;
  StateDifference difference;
};

struct VerifyResult {
  size_t keyframes_compared = 0;  ///< after the starting one
  uint64_t steps = 0;             ///< stepped
  double from_time = 0.0, to_time = 0.0;  ///< [s] the starting keyframe and the last one reached
  std::optional<ReplayDivergence> divergence;
};

/// Plays a recording back in a world built from its header's cars (in order, at their spawns): from a keyframe,
/// each step() advances the world one step with the recorded inputs and puts in the recorded reset states. What
/// verify_replay checks, and what `apex drive --replay` draws.
class ReplayPlayback {
 public:
  /// Puts `world` into keyframe `from` (an index into data.keyframes). `data` must outlive the playback.
  ReplayPlayback(World& world, const ReplayData& data, size_t from);
  /// One step; false (and no step) once the recorded inputs are used up.
  bool step();
  /// Goes to time t [s]: restores the keyframe at or before it (keyframe_at) and steps with the recorded inputs
  /// while the next step ends at or before t (within a thousandth of a step), so the world is in the state a
  /// playback from the start reaches at that step, bit for bit. A time past the recording stops at its end.
  void seek(double t);
  World& world() { return world_; }

 private:
  World& world_;
  const ReplayData& data_;
  size_t chunk_ = 0;
  std::vector<DriverInputs> in_;
};

/// Puts `world` (built from data.header's cars, in order, at their spawns) into the keyframe `from` (an index
/// into data.keyframes), steps it with the recorded inputs (and overrides) and compares its full state with every
/// later keyframe bit for bit; stops at the first divergence. `on_keyframe(index)` is called after each
/// comparison (progress), `on_step(world)` after each step and its recorded resets (telemetry of the replay); either
/// may be empty.
VerifyResult verify_replay(World& world, const ReplayData& data, size_t from,
                           const std::function<void(size_t)>& on_keyframe = {},
                           const std::function<void(const World&)>& on_step = {});

/// The keyframe to start from for a time [s]: the last at or before it (the first for a time before it).
size_t keyframe_at(const ReplayData& data, double time);

}  // namespace apex
