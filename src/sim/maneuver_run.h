// The maneuvers' shared machinery (internal to sim/): the step runner with its observer, watchdog and stop
// request, the path-holding drivers, and the maneuver functions of maneuvers_straight.cpp (scripted inputs,
// acceleration, braking, coast-down, top speed) and maneuvers_handling.cpp (circle, step and sine steer, lane
// change, lift-off, flying lap). sim/maneuver.h is the public interface; run_maneuver dispatches here.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/math.h"
#include "core/units.h"
#include "sim/driver_model.h"
#include "sim/maneuver.h"
#include "sim/simulation.h"
#include "sim/watchdog.h"

namespace apex::maneuver_detail {

inline constexpr double kG = units::kStandardGravity;
inline constexpr double kMph60 = 26.8224;    // [m/s] 60 mph
inline constexpr double kKmh100 = 100.0 / 3.6;
inline constexpr double kFoot = 0.3048;      // [m] the road tests' one-foot rollout
inline constexpr double kPi = 3.14159265358979323846;

inline Vec2 xy(const SimSnapshot& s) { return {s.chassis.position.x(), s.chassis.position.y()}; }
inline double front_steer(const SimSnapshot& s) { return 0.5 * (s.wheels[kFrontLeft].steer + s.wheels[kFrontRight].steer); }

/// Steps the simulation for a maneuver: observer after each step, watchdog and stop request end the run.
class Runner {
 public:
  Runner(Simulation& sim, const StepObserver& observe, const StopRequest& stop, ManeuverResult& r)
      : sim_(sim), observe_(observe), stop_(stop), r_(r) {}
  bool step(const DriverInputs& in) {
    if (stop_ && stop_()) {
      r_.message = "interrupted";
      return false;
    }
    const uint32_t st = sim_.step(in);
    if (observe_) observe_(sim_.snapshot());
    if (st != kStepOk) {
      r_.message = "watchdog: " + describe_status(st, sim_.snapshot());
      return false;
    }
    return true;
  }
  bool hold(DriverInputs in, double t) {
    const long n = std::lround(t / sim_.dt());
    for (long i = 0; i < n; ++i)
      if (!step(in)) return false;
    return true;
  }
  const SimSnapshot& s() const { return sim_.snapshot(); }
  double dt() const { return sim_.dt(); }
  Simulation& sim() { return sim_; }
  void add(const std::string& name, double value, const std::string& unit) { r_.metrics.push_back({name, value, unit}); }
  ManeuverResult& result() { return r_; }

 private:
  Simulation& sim_;
  const StepObserver& observe_;
  const StopRequest& stop_;
  ManeuverResult& r_;
};

/// Adds a lateral-deviation PI term to a pure-pursuit steer: pure pursuit steers relative to the heading, so with
/// body slip and understeer it settles a little outside a circle; the integral removes that offset.
class PathHold {
 public:
  PathHold(double kp, double ki) : kp_(kp), ki_(ki) {}
  double correction(double deviation, double dt) {
    integ_ = clamp(integ_ + deviation * dt, -5.0, 5.0);
    return -(kp_ * deviation + ki_ * integ_);
  }

 private:
  double kp_, ki_, integ_ = 0.0;
};

/// The driver on a circle through the car's start: pure pursuit, a deviation PI term, and a gentle right foot
/// (ISO 4138 and ISO 9816 approach their steady states slowly, without power oversteer).
class CircleDriver {
 public:
  CircleDriver(const Simulation& sim, double radius, bool left)
      : driver_(circle_path(radius, sim.snapshot().chassis.position.x(), sim.snapshot().chassis.position.y(), left),
                true, sim.car().wheelbase, gentle()),
        hold_(0.02, 0.02) {}
  DriverInputs update(const SimSnapshot& s, double v, double dt) {
    DriverInputs in = driver_.update(s, v, dt);
    in.steer_angle += hold_.correction(deviation(s), dt);
    return in;
  }
  double deviation(const SimSnapshot& s) const { return driver_.lateral_deviation(xy(s)); }

 private:
  static DriverModelSettings gentle() {
    DriverModelSettings ds;
    ds.max_throttle = 0.6;
    return ds;
  }
  DriverModel driver_;
  PathHold hold_;
};

/// Rolls the car at v along +x in a cruise gear and holds that speed straight for at least t seconds (suspension
/// settled, the speed steady); false with the result's message when the speed does not settle.
inline bool roll_in(Runner& run, DriverModel& speed, double v, double t) {
  run.sim().set_initial_speed(v, cruise_gear(run.sim().car(), v));
  // At least t, then until the speed holds: within 0.05 m/s of v and changing by less than 0.01 m/s over half a
  // second, so that the throttle the maneuver then freezes is the one that holds v (ISO 7401's constant speed).
  const long n = std::lround(t / run.dt()), half = std::max(1L, std::lround(0.5 / run.dt()));
  double v_half_ago = run.s().speed;
  for (long i = 0;; ++i) {
    DriverInputs in = speed.update(run.s(), v, run.dt());
    if (!run.step(in)) return false;
    if (i % half) continue;
    const double now = run.s().speed;
    if (i >= n && std::fabs(now - v) < 0.05 && std::fabs(now - v_half_ago) < 0.01) return true;
    v_half_ago = now;
    if (run.s().time > t + 60.0) {
      char b[96];
      std::snprintf(b, sizeof b, "the speed did not settle at %.1f km/h in %.0f s", units::m_per_s_to_kmh(v), t + 60.0);
      run.result().message = b;
      return false;
    }
  }
}

bool do_inputs(Runner& run, const ManeuverSpec& m);
bool do_acceleration(Runner& run, const ManeuverSpec& m);
bool do_braking(Runner& run, const ManeuverSpec& m);
bool do_coast_down(Runner& run, const ManeuverSpec& m);
bool do_top_speed(Runner& run, const ManeuverSpec& m);
bool do_circle(Runner& run, const ManeuverSpec& m);
bool do_step_steer(Runner& run, const ManeuverSpec& m);
bool do_sine_steer(Runner& run, const ManeuverSpec& m);
bool do_lane_change(Runner& run, const ManeuverSpec& m);
bool do_lift_off(Runner& run, const ManeuverSpec& m);
bool do_flying_lap(Runner& run, const ManeuverSpec& m, const StepObserver& observe, const StopRequest& stop);

}  // namespace apex::maneuver_detail
