// A race of AI cars on a track: a grid behind the start/finish gate, a standing start on the lights (the AI cars
// held on their brakes until the lights go out, then away after their own reaction time; a car that leaves its
// grid spot before then jumped the start and is penalised: sim/race_start.h), every car's laps timed at the gate
// (LapTimer), AI drivers (sim/ai_driver.h) that see each other, resets for a car that cannot get going again, the
// chequered flag once the leader has done the laps, and the classification with the penalties applied.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/ai_driver.h"
#include "sim/lap_session.h"
#include "sim/race_start.h"
#include "sim/racing_line.h"
#include "sim/world.h"
#include "track/track.h"

namespace apex {

struct RaceEntry {
  std::string name;  ///< one word, unique in the field (e.g. "corvette_c5-3")
  CarParams car;
  AiSkill skill;
  bool human = false;  ///< driven by Race::set_inputs (the player in apex drive), not by an AI driver
};

struct RaceSettings {
  int laps = 3;
  /// The start lights' hold, the jump start and its penalty, the finish window (params/rules/default.toml [race]).
  RaceRules procedure = RulesBook{}.race_procedure;
  /// Draws the lights' hold (StartLights::draw_hold): the field's seed (make_field), so a race repeats bit for bit.
  uint64_t seed = 1;
  /// [s] after the lights go out, a race not over by then stops (a car stuck for good, a track the field cannot
  /// lap); 0: 600 s a lap.
  double time_limit = 0.0;
  double grid_row = 8.0;      ///< [m] between rows of the grid (two cars a row, the second 4 m further back)
  double grid_offset = 2.5;   ///< [m] each column's distance from the line's centre
  /// Track limits for every car (params/rules/default.toml [race]): a lap off the track is not a best lap; a wall
  /// touched does not count against it.
  SessionRules rules = RulesBook{}.race;
};

/// One car's standing (live, or at the end).
struct RaceStanding {
  int position = 0;           ///< 1 = leading
  CarId car = 0;
  std::string name;
  int laps = 0;               ///< completed
  bool finished = false;      ///< took the flag (false once the race is over: not finished, DNF)
  int laps_down = 0;          ///< laps fewer than the winner's (a lapped car finishes when it next crosses the line)
  /// [s] from the lights going out to the flag (or to the last completed lap), the penalty included
  double total_time = 0.0;
  double penalty = 0.0;       ///< [s] time penalties in total_time
  bool jump_start = false;    ///< left its grid spot before the lights went out (penalised)
  std::optional<double> best_lap;  ///< [s]
  double distance = 0.0;      ///< [m] race distance covered (for the order of cars not yet finished)
  double gap = 0.0;           ///< [s] behind the leader at the line, penalties included (finished cars on the
                              ///< leader's lap; see laps_down), 0 for the leader
  int resets = 0;
  double longest_off = 0.0;   ///< [s] the longest spell with no tire on a road surface
};

/// Poses on the track's centreline facing along it, at each spot (x: [m] along the centreline from the `gate`,
/// positive ahead of it; y: [m] to the left of the centreline), at the centreline's height.
std::vector<SpawnPose> centreline_poses(const Track& track, const Gate& gate, const std::vector<Vec2>& spots);

/// A time trial's flying start: on the centreline `past` [m] beyond the start/finish `gate`, facing along it, so
/// that the out lap is nearly a whole lap (LapSession::start there gives an out lap: the car is past the line).
inline SpawnPose flying_start_pose(const Track& track, const Gate& gate, double past = 20.0) {
  return centreline_poses(track, gate, {Vec2(past, 0.0)}).front();
}

/// The grid behind the start/finish `gate`: pole 6 m behind it on the left of the centreline, each slot half a row
/// further back, alternating sides (RaceSettings::grid_row, grid_offset).
std::vector<SpawnPose> race_grid(const Track& track, const Gate& gate, int cars, const RaceSettings& settings);

/// The corridor of a track: its centreline (Track::centerline, else the ground's path) with the widths (the
/// sidecar's or the extracted ones; the road width, or 10 m, where there are none). Throws InputError for a track
/// with no closed centreline.
Corridor track_corridor(const Track& track);

/// How far inside the road edges a car's racing line keeps: half its body width and 0.6 m [m].
inline double racing_line_margin(const CarParams& car) { return 0.5 * car.chassis.body_width + 0.6; }

/// The road under a line: its bank and the curvature of its height profile at each of the line's points, from the
/// ground (`heights`: a height near the road at each point, to find the surface below, e.g. the centreline's).
PathShape road_shape(const LoopPath& line, const GroundIndex& ground, const std::vector<double>& heights);

/// The order of the grid by the drivers' skill.
enum class GridOrder { kFastestFirst, kFastestLast };

/// One entry's car and the stem of its name (the car file's name: "corvette_c5").
struct FieldCar {
  CarParams car;
  std::string stem;
};

/// A field of AI drivers, entry k in cars[k] named STEM-(k+1), each with its own skill: grip from 0.62 to 0.67 of
/// the tires' peak and a reaction time of 0 to 0.15 s, spread over the field by a fixed sequence from `seed` (the
/// same seed, the same field), lined up by `order`. The skills do not depend on the cars.
std::vector<RaceEntry> make_field(const std::vector<FieldCar>& cars, uint64_t seed, GridOrder order);
/// The same with `cars` entries all in `car`.
std::vector<RaceEntry> make_field(const CarParams& car, const std::string& stem, int cars, uint64_t seed,
                                  GridOrder order);

class Race {
 public:
  /// The field lines up in `entries` order (pole first). `line` is the track's racing line.
  Race(std::shared_ptr<const GroundMesh> ground, std::unique_ptr<GroundIndex> index, const Track& track,
       std::shared_ptr<const RacingLine> line, const SimSettings& settings, std::vector<RaceEntry> entries,
       const RaceSettings& race);

  /// One step of every car (the field goes on driving, slowing down, after the race is over). False once it is.
  bool step();
  /// The start lights (their hold drawn from RaceSettings::seed).
  const StartLights& lights() const { return lights_; }
  /// The lights are out: the race is under way (race_time() counts from then).
  bool started() const { return started_; }
  /// [s] world time the race started: the first step that began at or after the lights' out time (the lights'
  /// out time itself until then).
  double start_time() const { return started_ ? start_time_ : lights_.out_time(); }
  /// [s] since the race started (negative before): what lap 1 and every race time count from.
  double race_time() const { return world_.time() - start_time(); }
  /// The leader has completed the race distance: the chequered flag is out.
  bool chequered() const { return winner_time_ >= 0.0; }
  /// The car left its grid spot before the lights went out (the penalty is in its standing).
  bool jumped_start(CarId id) const { return cars_.at(static_cast<size_t>(id)).jumped; }
  /// [m] the furthest the car's CG has been from its grid spot, on the ground's plane, before the lights went out.
  double grid_motion(CarId id) const { return cars_.at(static_cast<size_t>(id)).grid_motion; }
  /// The car has taken the flag.
  bool finished(CarId id) const { return cars_.at(static_cast<size_t>(id)).finished; }
  /// The inputs of a human car for the next step (a human's car is not held on the grid: his pedals are his own).
  void set_inputs(CarId id, const DriverInputs& in) { inputs_.at(static_cast<size_t>(id)) = in; }
  /// A human car was reset by its driver (SimCar::reset): its lap under way is abandoned (LapTimer::relocate).
  void relocated(CarId id);
  bool over() const { return over_; }
  /// Why it ended: "finished", or the time limit.
  const std::string& end_reason() const { return end_reason_; }
  double time() const { return world_.time(); }
  World& world() { return world_; }
  const World& world() const { return world_; }
  const RaceEntry& entry(CarId id) const { return entries_.at(static_cast<size_t>(id)); }
  const LapTimer& timer(CarId id) const { return cars_.at(static_cast<size_t>(id)).session.timer(); }
  /// The car's timed session: its laps, track limits, delta and sector splits.
  const LapSession& session(CarId id) const { return cars_.at(static_cast<size_t>(id)).session; }
  /// The car's AI driver; null for a human car.
  const AiDriver* driver(CarId id) const { return cars_.at(static_cast<size_t>(id)).driver.get(); }
  /// Watchdog flags any car has raised (each raises at most once; the car is then reset).
  uint32_t status() const { return status_; }
  /// Each time the watchdog stopped an AI car (which was then reset): who, when, and the watchdog's words.
  struct Incident {
    CarId car = 0;
    double time = 0.0;  ///< [s] race time
    std::string what;   ///< describe_status of the snapshot that tripped it
  };
  const std::vector<Incident>& incidents() const { return incidents_; }
  /// The order now: finished cars by their finishing time, then by race distance.
  std::vector<RaceStanding> standings() const;
  /// [m] race distance a car has covered from the line (negative on the grid behind it).
  double distance(CarId id) const;

 private:
  struct Car {
    std::unique_ptr<AiDriver> driver;  ///< null for a human car
    LapSession session;
    bool finished = false;
    double finish_time = 0.0;
    int resets = 0;
    double off = 0.0, longest_off = 0.0;  // [s]
    double covered = 0.0;  // [m] race distance along the racing line from the line (negative on the grid)
    double last_s = 0.0;   // [m] the racing-line position it was last measured at
    bool measured = false;  // false until the first step, and after a relocation (the jump is not distance)
    Vec2 grid_spot{0, 0};    // [m] where its CG stood at the first step
    double grid_motion = 0.0;  // [m] the furthest from it before the lights went out
    bool jumped = false;     // further than the rules' jump-start distance
    double release = 0.0;    // [s] world time an AI driver reacts to the lights going out
  };
  void start_race();
  void reset_car(CarId id);
  bool clear_behind(CarId id) const;

  World world_;
  std::vector<RaceEntry> entries_;
  std::vector<Car> cars_;
  std::shared_ptr<const RacingLine> line_;
  LoopPath centre_;
  std::vector<double> centre_z_;
  double gate_s_ = 0.0;     // [m] the gate on the racing line
  RaceSettings set_;
  StartLights lights_;
  bool started_ = false, spotted_ = false;
  double start_time_ = 0.0;  // [s] world time of the start
  std::vector<DriverInputs> inputs_;
  std::vector<Incident> incidents_;
  std::vector<PathPosition> located_;  // every car's place on the line this step (its driver's hint)
  std::vector<Traffic> traffic_;
  std::vector<Traffic> others_;  // the other cars as one driver sees them (reused every step)
  bool over_ = false;
  std::string end_reason_;
  double winner_time_ = -1.0;  // [s] world time the winner took the flag
  uint32_t status_ = kStepOk;
};

}  // namespace apex
