// The speed a driver plans along a path: the cornering limit from the path's curvature, then braking before
// corners and acceleration after them. The limits come from fixed accelerations or from the car itself (its
// tires' peak forces at their loads with aero downforce, its engine's peak power, its drag).
#pragma once
#include <functional>
#include <vector>

#include "core/math.h"
#include "vehicle/car_params.h"

namespace apex {

/// Accelerations [m/s^2] the car can make at a speed [m/s], and the speed it cannot exceed.
struct AccelLimits {
  std::function<double(double v)> lateral;  ///< cornering, at the friction limit less the driver's margin
  std::function<double(double v)> braking;  ///< deceleration, positive
  std::function<double(double v)> drive;    ///< forward acceleration net of drag; <= 0 at top speed
  double v_max = 70.0;                      ///< [m/s]

  static AccelLimits constant(double lateral, double braking, double drive, double v_max);
};

/// The car's own limits on level ground: the sum of its four tires' peak lateral (and longitudinal) force at the
/// static loads plus the axles' downforce at v, times `margin`, over the mass; drive is the lesser of the driven
/// tires' peak Fx (times `margin`) and the engine's full-throttle force at the wheels in the best gear for v, less
/// drag and rolling resistance; v_max [m/s] is where drive reaches zero (at most `v_cap`).
/// The margin is the driver's, not the car's: load transfer, combined slip and the driver model's path lag eat
/// into the peak. 0.7 is measured: at 0.8 the driver model leaves Apex Park's road (docs/tracks.md).
AccelLimits car_accel_limits(const CarParams& car, double margin = 0.7, double v_cap = 120.0);

/// The road's shape along a path beyond its plan view, one value per path vertex (empty: level ground).
struct PathShape {
  /// [rad] the road's tilt across the path: the angle of its normal towards the path's left (a left turn banked
  /// with its outside edge high has a positive bank)
  std::vector<double> bank;
  /// [1/m] the curvature of the road's height profile, d2z/ds2: positive in a dip (compression), negative over a
  /// crest (the car goes light)
  std::vector<double> vertical_curvature;
};

/// Target speed along a path: v(s) = min(v_max, the speed where the corner's lateral need is the tires' limit),
/// then limited by braking before corners (backward pass) and by the drive limit after them (forward pass). On a
/// banked road (bank theta helping the turn) and a vertical curvature kv, the limits scale with the normal load
/// factor f = cos(theta) + (v^2 |kappa| sin(theta) + v^2 kv cos(theta)) / g, and the need in the road's plane is
/// v^2 |kappa| cos(theta) - g sin(theta): the classic banked-curve balance
/// v^2 = g R (sin(theta) + mu cos(theta)) / (cos(theta) - mu sin(theta)) for a constant lateral limit mu g. Braking
/// and drive scale with the same factor where it is below 1 (over a crest), never above.
class SpeedProfile {
 public:
  SpeedProfile(const std::vector<Vec2>& path, bool closed, const AccelLimits& limits, const PathShape& shape = {});
  double at(double s) const;  ///< [m/s] at arc length s [m] (wrapped on a closed path)
  double length() const { return length_; }
  double min_speed() const;
  double max_speed() const;
  /// [s] the time to run the whole path at the planned speeds, the integral of ds / v (a closed path from speed
  /// to speed; an open one from its first vertex's planned speed, not from rest)
  double planned_time() const;
  const std::vector<double>& curvature() const { return kappa_; }  ///< [1/m] per vertex, the largest nearby

 private:
  std::vector<double> s_, v_, kappa_;
  double length_ = 0.0;
  bool closed_ = false;
};

}  // namespace apex
