// A lap of a closed centreline by the driver model from the track's spawn, with a
// speed profile from the path's curvature (lateral, braking and drive limits), measuring lap time, path deviation
// and whether the tires stayed on road surfaces.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "sim/simulation.h"

namespace apex {

/// Target speed along a path: v(s) = min(v_max, sqrt(a_lat / |curvature|)), then limited by braking before
/// corners (backward pass) and by the drive limit after them (forward pass).
class SpeedProfile {
 public:
  SpeedProfile(const std::vector<Vec2>& path, bool closed, double lat_accel, double brake_decel, double drive_accel,
               double v_max);
  double at(double s) const;  ///< [m/s] at arc length s [m] (wrapped on a closed path)
  double length() const { return length_; }
  double min_speed() const;
  const std::vector<double>& curvature() const { return kappa_; }  ///< [1/m] per vertex, the largest nearby

 private:
  std::vector<double> s_, v_, kappa_;
  double length_ = 0.0;
  bool closed_ = false;
};

struct LapSettings {
  double lat_accel = 0.55 * 9.80665;   ///< [m/s^2] cornering limit the profile plans with
  double brake_decel = 0.5 * 9.80665;  ///< [m/s^2]
  double drive_accel = 0.35 * 9.80665; ///< [m/s^2]
  double v_max = 70.0;                 ///< [m/s]
  double lookahead_time = 0.5;         ///< [s] pure-pursuit lookahead (shorter than the driver model's default:
                                       ///< tighter tracking on a 12 m road at speed)
  double time_limit = 600.0;           ///< [s] give up after this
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

/// Drives one lap of the ground's closed path (ground.path) from the car's current position (at rest, or
/// moving: a flying lap after an out-lap). lap_time counts from the call.
LapResult run_lap(Simulation& sim, const LapSettings& settings = {}, const LapObserver& observe = {});

}  // namespace apex
