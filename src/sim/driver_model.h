// A driver model for closed-loop maneuvers: PI speed controller on throttle/brake and a pure-pursuit steering
// controller following a reference path (the skidpad circle, a centreline).
#pragma once
#include <vector>

#include "core/math.h"
#include "vehicle/driver_inputs.h"

namespace apex {

struct SimSnapshot;

struct DriverModelSettings {
  double speed_kp = 0.15;        ///< [1/(m/s)] throttle per m/s of speed error
  double speed_ki = 0.05;        ///< [1/m] throttle per metre of integrated speed error
  double max_throttle = 1.0;     ///< [-] the most the driver presses (a skidpad driver feeds power in gently)
  double brake_kp = 0.3;         ///< [1/(m/s)] brake per m/s of overspeed
  /// A driver feels wheelspin and lock-up: pedals are backed off when the worst tire's slip ratio goes beyond
  /// these (about the tire's peak), proportionally over the next 0.1 of slip. 0 disables.
  double max_drive_slip = 0.10;  ///< [-]
  double max_brake_slip = 0.12;  ///< [-] magnitude
  double pedal_rate = 5.0;       ///< [1/s] fastest pedal movement (full travel in 0.2 s)
  double lookahead_time = 0.8;   ///< [s] pure-pursuit lookahead distance = max(min, v * time)
  double min_lookahead = 6.0;    ///< [m]
};

class DriverModel {
 public:
  DriverModel(std::vector<Vec2> path, bool closed, double wheelbase, DriverModelSettings s = {});
  /// A driver without a path (straight-line maneuvers use only pedals()).
  DriverModel() : DriverModel({}, false, 0.0) {}
  /// Inputs that hold target_speed [m/s] along the path. Gear and shifting are left to the automatic shifter.
  DriverInputs update(const SimSnapshot& snap, double target_speed, double dt);
  /// Signed lateral distance [m] of the CG from the path, positive to the left of the path direction.
  double lateral_deviation(const Vec2& p) const;
  /// A driver's feet: the pedals asked for in `in` are backed off when the tires slip beyond the limits, and the
  /// pedals move at most pedal_rate per second (so the feedback does not chatter at low step rates). Used by
  /// update and by scripted straight-line maneuvers that want a driver's pedal feel without a path.
  void pedals(const SimSnapshot& snap, DriverInputs& in, double dt);
  /// Arc length [m] along the path of the point nearest to p (from the path start).
  double progress(const Vec2& p) const;
  double path_length() const { return length_; }

 private:
  size_t nearest(const Vec2& p) const;
  Vec2 point_at(double s) const;
  std::vector<Vec2> path_;
  std::vector<double> s_;  // arc length at each vertex
  bool closed_;
  double wheelbase_, length_ = 0.0;
  DriverModelSettings set_;
  double integ_ = 0.0;
  double throttle_ = 0.0, brake_ = 0.0;  // pedal positions
};

/// Distance travelled along a path [m], counted through the wrap of a closed path (laps add up), from the
/// first position given.
class PathProgress {
 public:
  explicit PathProgress(const DriverModel& driver) : driver_(driver) {}
  /// Travelled distance [m] after moving to p.
  double update(const Vec2& p);
  double travelled() const { return travelled_; }

 private:
  const DriverModel& driver_;
  bool started_ = false;
  double prev_ = 0.0, travelled_ = 0.0;
};

}  // namespace apex
