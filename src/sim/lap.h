// Laps of a closed centreline by the driver model: the per-step driving (LapDriver: pure pursuit on the path, a
// speed profile from its curvature, lifting when the rear steps out), a lap by path progress (run_lap: lap time,
// path deviation, whether the tires stayed on road surfaces) and laps timed at a gate (run_timed_laps).
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/driver_model.h"
#include "sim/lap_session.h"
#include "sim/simulation.h"
#include "sim/speed_profile.h"
#include "track/stage.h"

namespace apex {

struct LapSettings {
  /// What the speed profile plans with: 0.55 g cornering, 0.5 g braking, 0.35 g drive and 70 m/s by default (a
  /// brisk road pace any car file manages); car_accel_limits() for the car's own grip.
  AccelLimits limits = AccelLimits::constant(0.55 * 9.80665, 0.5 * 9.80665, 0.35 * 9.80665, 70.0);
  double lookahead_time = 0.5;  ///< [s] pure-pursuit lookahead (shorter than the driver model's default:
                                ///< tighter tracking on a 12 m road at speed)
  double time_limit = 600.0;    ///< [s] give up after this (per lap)
};

/// The driver of a lap: inputs for each step to follow the ground's path (closed, or open) at the profile's speed.
class LapDriver {
 public:
  LapDriver(const Simulation& sim, const LapSettings& settings);
  DriverInputs inputs(const SimSnapshot& s, double dt);
  /// After each step: progress along the path [m] since construction.
  double advance(const SimSnapshot& s);
  double travelled() const { return progress_.travelled(); }  ///< [m] as the last advance() returned
  double path_length() const { return model_.path_length(); }
  double start() const { return start_; }  ///< [m] path position at construction
  double lateral_deviation(const SimSnapshot& s) const;
  const SpeedProfile& profile() const { return profile_; }

 private:
  DriverModel model_;
  SpeedProfile profile_;
  PathProgress progress_;
  double start_ = 0.0;
};

struct LapResult {
  bool completed = false;
  std::string message;           ///< why not
  double lap_time = 0.0;         ///< [s] from the start to crossing the start point again
  double distance = 0.0;         ///< [m] along the path
  double max_deviation = 0.0;    ///< [m] largest distance of the CG from the path
  double rms_deviation = 0.0;    ///< [m]
  double max_speed = 0.0;        ///< [m/s]
  int max_gear = 0;
  long off_road_steps = 0;       ///< steps in which a tire touched a run-off or barrier surface
  std::string off_road_surface;  ///< the first such surface
  double off_road_at = 0.0;      ///< [m] path position where it first happened
};

/// Called after every step of a lap; returning false stops the lap (LapResult::message "interrupted").
using LapObserver = std::function<bool(const SimSnapshot&)>;

/// [m] a run along an open path (a point-to-point road: a hill climb) ends this far before the path's end, where
/// the driver's lookahead runs out of road: at the track's placed finish line.
constexpr double kOpenPathEnd = kStageFinishBeforeEnd;

/// Drives one lap of the ground's closed path (ground.path) from the car's current position (at rest, or
/// moving: a flying lap after an out-lap), or, on an open path, from there to kOpenPathEnd before the path's end.
/// lap_time counts from the call.
LapResult run_lap(Simulation& sim, const LapSettings& settings = {}, const LapObserver& observe = {});

struct TimedLaps {
  bool completed = false;     ///< all the laps asked for
  std::string message;        ///< why not
  std::vector<LapTime> laps;  ///< each completed lap, in order
  double max_deviation = 0.0; ///< [m] largest distance of the CG from the path over the run
  long off_road_steps = 0;    ///< steps in which a tire touched a run-off or barrier surface
};

/// Drives until `laps` laps are timed at the session's gate (a standing start when the car stands on or just behind
/// it, else an out-lap to the first crossing), its rules marking the invalid ones; `on_lap` is called as each
/// completes. On an open path (a point-to-point road) the session must have a finish line: each run is timed from
/// the start line to it, and after each but the last the car is put back where it stood at the call.
TimedLaps run_timed_laps(Simulation& sim, LapSession& session, int laps, const LapSettings& settings = {},
                         const LapObserver& observe = {}, const std::function<void(const LapTime&)>& on_lap = {});

}  // namespace apex
