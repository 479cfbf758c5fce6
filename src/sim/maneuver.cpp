#include "sim/maneuver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "core/math.h"
#include "core/units.h"
#include "sim/demo.h"
#include "sim/driver_model.h"
#include "sim/watchdog.h"
#include "vehicle/tire.h"

namespace apex {
namespace {

constexpr double kG = units::kStandardGravity;
constexpr double kMph60 = 26.8224;    // [m/s] 60 mph
constexpr double kKmh100 = 100.0 / 3.6;
constexpr double kFoot = 0.3048;      // [m] the road tests' one-foot rollout
constexpr double kPi = 3.14159265358979323846;

constexpr const char* kNames[] = {"inputs",          "acceleration", "braking",        "coast_down",
                                  "steady_state_circle", "step_steer", "sine_steer",   "double_lane_change",
                                  "lift_off",        "flying_lap",   "top_speed"};

Vec2 xy(const SimSnapshot& s) { return {s.chassis.position.x(), s.chassis.position.y()}; }
double front_steer(const SimSnapshot& s) { return 0.5 * (s.wheels[kFrontLeft].steer + s.wheels[kFrontRight].steer); }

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

/// Rolls the car at v along +x in a cruise gear and holds that speed straight for t seconds (suspension settled).
bool roll_in(Runner& run, DriverModel& speed, double v, double t) {
  run.sim().set_initial_speed(v, cruise_gear(run.sim().car(), v));
  const long n = std::lround(t / run.dt());
  for (long i = 0; i < n; ++i) {
    DriverInputs in = speed.update(run.s(), v, run.dt());
    if (!run.step(in)) return false;
  }
  return true;
}

bool do_inputs(Runner& run, const ManeuverSpec& m) {
  const long n = std::lround(m.duration / run.dt());
  double max_speed = 0, peak_ax = 0, min_ax = 0, peak_ay = 0;
  const double t0 = run.s().time;
  for (long i = 0; i < n; ++i) {
    const DriverInputs in = m.inputs ? m.inputs(run.s().time - t0) : DriverInputs{};
    if (!run.step(in)) return false;
    const SimSnapshot& s = run.s();
    max_speed = std::max(max_speed, s.speed);
    peak_ax = std::max(peak_ax, s.accel_body.x());
    min_ax = std::min(min_ax, s.accel_body.x());
    peak_ay = std::max(peak_ay, std::fabs(s.accel_body.y()));
  }
  run.add("final speed", units::m_per_s_to_kmh(run.s().speed), "km/h");
  run.add("max speed", units::m_per_s_to_kmh(max_speed), "km/h");
  run.add("peak longitudinal accel", peak_ax / kG, "g");
  run.add("peak deceleration", -min_ax / kG, "g");
  run.add("peak lateral accel", peak_ay / kG, "g");
  return true;
}

// A driver's feet for a straight-line run: the pedals move at a human rate, and back off at wheelspin and lock-up
// only where the car has no traction control or ABS to do it (a road tester keeps the pedal down then).
DriverModel feet_for(const CarParams& car) {
  DriverModelSettings s;
  if (car.traction_control.enabled) s.max_drive_slip = 0.0;
  if (car.abs.enabled) s.max_brake_slip = 0.0;
  return DriverModel({}, false, 0.0, s);
}

// Full throttle from rest in 1st, the launch clutch biting with the revs, with a driver's feet.
bool do_acceleration(Runner& run, const ManeuverSpec& m) {
  DriverInputs in;
  in.gear = 1;
  if (!run.hold(in, 1.0)) return false;
  in.gear = kGearKeep;
  DriverModel feet = feet_for(run.sim().car());
  const double t0 = run.s().time, x0 = run.s().chassis.position.x();
  double t60 = -1, t100 = -1, t_roll = -1, t_quarter = -1, v_quarter = 0, peak = 0;
  while (t_quarter < 0 || t100 < 0 || run.s().chassis.position.x() - x0 < m.distance) {
    in.throttle = 1.0;
    feet.pedals(run.s(), in, run.dt());
    if (!run.step(in)) return false;
    const SimSnapshot& s = run.s();
    const double t = s.time - t0, x = s.chassis.position.x() - x0, v = s.velocity_body.x();
    peak = std::max(peak, s.accel_body.x());
    if (t_roll < 0 && x >= kFoot) t_roll = t;
    if (t60 < 0 && v >= kMph60) t60 = t;
    if (t100 < 0 && v >= kKmh100) t100 = t;
    if (t_quarter < 0 && x >= 402.336) { t_quarter = t; v_quarter = v; }
    if (t > 120.0) { run.result().message = "did not finish the run in 120 s"; return false; }
  }
  run.add("0-60 mph", t60, "s");
  run.add("0-60 mph (1 ft rollout)", t60 - t_roll, "s");
  run.add("0-100 km/h", t100, "s");
  run.add("quarter mile", t_quarter, "s");
  run.add("quarter mile trap speed", v_quarter / 0.44704, "mph");
  run.add("peak longitudinal accel", peak / kG, "g");
  run.add("distance", run.s().chassis.position.x() - x0, "m");
  return true;
}

bool do_braking(Runner& run, const ManeuverSpec& m) {
  run.sim().set_initial_speed(m.initial_speed, kGearNeutral);
  DriverInputs in;
  in.gear = kGearNeutral;
  if (!run.hold(in, 0.2)) return false;
  DriverModel feet = feet_for(run.sim().car());
  const double t0 = run.s().time, v0 = run.s().velocity_body.x();
  const Vec2 p0 = xy(run.s());
  double peak = 0.0;
  while (run.s().velocity_body.x() > 0.01) {
    in.brake = 1.0;
    feet.pedals(run.s(), in, run.dt());
    if (!run.step(in)) return false;
    peak = std::max(peak, -run.s().accel_body.x());
    if (run.s().time - t0 > 30.0) { run.result().message = "did not stop in 30 s"; return false; }
  }
  const double t = run.s().time - t0, d = (xy(run.s()) - p0).norm();
  run.add("initial speed", units::m_per_s_to_kmh(v0), "km/h");
  run.add("stopping distance", d, "m");
  run.add("stopping distance", d / kFoot, "ft");
  run.add("stopping time", t, "s");
  run.add("mean deceleration", v0 * v0 / (2.0 * d) / kG, "g");
  run.add("peak deceleration", peak / kG, "g");
  return true;
}

bool do_coast_down(Runner& run, const ManeuverSpec& m) {
  run.sim().set_initial_speed(m.initial_speed, kGearNeutral);
  DriverInputs in;
  in.gear = kGearNeutral;
  const double t0 = run.s().time;
  const Vec2 p0 = xy(run.s());
  while (run.s().velocity_body.x() > m.final_speed) {
    if (!run.step(in)) return false;
    if (run.s().time - t0 > 600.0) { run.result().message = "still rolling after 600 s"; return false; }
  }
  const double t = run.s().time - t0;
  // Force balance: m_eff dv/dt = -(F_rr(v) + k v^2), F_rr the tires' rolling resistance moments over their radii
  // at the static loads (Crr m g for '89 tires; the Magic Formula's My grows with speed), k = 0.5 rho Cd A,
  // m_eff = m + sum(I_wheel / r^2) (the wheels' spin energy); integrated from v0 to v1 in 1 ms steps.
  const CarParams& c = run.sim().car();
  const double m_car = c.chassis.total_mass, wf = c.chassis.front_weight_fraction;
  const double k = c.aero.drag == DragModel::kCombined
                       ? c.aero.drag_constant
                       : 0.5 * c.aero.air_density * c.aero.drag_coefficient * c.aero.frontal_area;
  double m_eff = m_car;
  std::array<std::unique_ptr<TireModel>, kNumWheels> tire;
  for (int i = 0; i < kNumWheels; ++i) {
    m_eff += c.tire(i).spin_inertia / (c.tire(i).radius * c.tire(i).radius);
    tire[i] = make_tire_model(c.tire(i));
  }
  const auto rolling = [&](double v) {
    double f = 0.0;
    for (int i = 0; i < kNumWheels; ++i) {
      const double fz = 0.5 * m_car * kG * (is_front(i) ? wf : 1.0 - wf);
      f += tire[i]->rolling_resistance_moment(fz, v, 0.0) / c.tire(i).radius;
    }
    return f;
  };
  const double F0 = rolling(0.0);
  double t_closed = 0.0;
  for (double v = m.initial_speed; v > m.final_speed && t_closed < 3600.0; t_closed += 1e-3) {
    v -= 1e-3 * (rolling(v) + k * v * v) / m_eff;
  }
  run.add("coast-down time", t, "s");
  run.add("coast-down time, closed form", t_closed, "s");
  run.add("distance", (xy(run.s()) - p0).norm(), "m");
  run.add("rolling resistance F0", F0, "N");
  run.add("drag constant k", k, "N s^2/m^2");
  return true;
}

// ISO 4138 constant-radius method: the driver model holds the circle while the target speed rises slowly.
bool do_circle(Runner& run, const ManeuverSpec& m) {
  CircleDriver driver(run.sim(), m.radius, m.left);
  const double v0 = std::max(m.initial_speed, 3.0);
  const double v_end = m.final_speed > 0 ? m.final_speed : 40.0;
  DriverInputs in;
  in.gear = 1;
  if (!run.hold(in, 0.5)) return false;
  // Run-in: up to the start speed and half a lap at it.
  double t_start = -1.0, max_dev = 0.0, max_ay = 0.0, ay_f = 0.0;
  double front_share = 0.0, front_alpha = 0.0, front_camber = 0.0;  // at the highest lateral acceleration
  double lag_time = 0.0, last_sample = -1.0;
  auto& curve = run.result().understeer_curve;
  const double sign = m.left ? 1.0 : -1.0;
  while (true) {
    const SimSnapshot& s = run.s();
    const double t = s.time;
    const double dev = driver.deviation(s);
    bool steady = std::fabs(s.speed - v0) < 0.3 && t > 5.0;
    if (t_start < 0 && steady && std::fabs(dev) < 0.3) t_start = t;
    const double target = t_start < 0 ? v0 : v0 + m.speed_ramp * (t - t_start);
    if (target > v_end) break;
    in = driver.update(s, target, run.dt());
    if (!run.step(in)) return false;
    const SimSnapshot& n = run.s();
    if (t_start < 0) {
      if (n.time > 120.0) { run.result().message = "no steady start on the circle in 120 s"; return false; }
      continue;
    }
    const double d = std::fabs(driver.deviation(n));
    ay_f += (sign * n.accel_body.y() - ay_f) * std::min(1.0, run.dt() / 0.5);  // 0.5 s low-pass
    // The limit: the car no longer holds the speed the driver asks for, or leaves the circle.
    lag_time = n.speed < target - 1.0 ? lag_time + run.dt() : 0.0;
    if (lag_time > 2.0 || d > 1.0) break;  // past the limit: the circle is no longer held
    max_dev = std::max(max_dev, d);
    if (ay_f > max_ay) {
      max_ay = ay_f;
      double fy_front = 0.0, fy_all = 0.0;
      for (int i = 0; i < kNumWheels; ++i) {
        fy_all += n.wheels[i].force.fy;
        if (is_front(i)) fy_front += n.wheels[i].force.fy;
      }
      front_share = fy_all != 0.0 ? fy_front / fy_all : 0.0;
      front_alpha = 0.5 * std::fabs(n.wheels[kFrontLeft].slip_angle + n.wheels[kFrontRight].slip_angle);
      front_camber = 0.5 * (n.wheels[kFrontLeft].camber + n.wheels[kFrontRight].camber);
    }
    if (n.time - last_sample >= 0.1) {
      last_sample = n.time;
      curve.emplace_back(ay_f, sign * front_steer(n));
    }
  }
  // Understeer gradient: slope of road-wheel steer vs lateral acceleration in the linear range (0.1..0.4 g). On a
  // constant radius the Ackermann angle L/R is constant, so the slope is the understeer gradient (ISO 4138).
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (auto [ay, d] : curve)
    if (ay > 0.1 * kG && ay < 0.4 * kG) {
      const double x = ay / kG, y = units::rad_to_deg(d);
      sx += x; sy += y; sxx += x * x; sxy += x * y; ++n;
    }
  if (n < 5) { run.result().message = "too few samples in 0.1-0.4 g for the understeer gradient"; return false; }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double icpt = (sy - slope * sx) / n;
  run.add("radius", m.radius, "m");
  run.add("understeer gradient", slope, "deg/g");
  run.add("steer at 0 g (fit)", icpt, "deg");
  run.add("Ackermann angle L/R", units::rad_to_deg(run.sim().car().wheelbase / m.radius), "deg");
  run.add("max lateral accel", max_ay / kG, "g");
  run.add("front share of lateral force at the limit", front_share, "-");
  run.add("front slip angle at the limit", units::rad_to_deg(front_alpha), "deg");
  run.add("front camber at the limit (outward, mean)", units::rad_to_deg(front_camber), "deg");
  run.add("max path deviation", max_dev, "m");
  run.add("end speed", units::m_per_s_to_kmh(run.s().speed), "km/h");
  return true;
}

/// Steer for a steady lateral acceleration `ay` at v for a neutral-steer car (the default step and amplitude).
double steer_for(const CarParams& c, double v, double ay) { return c.wheelbase * ay / (v * v); }

// ISO 7401 step steer at constant speed: throttle frozen at the value that held the speed.
bool do_step_steer(Runner& run, const ManeuverSpec& m) {
  DriverModel speed;
  if (!roll_in(run, speed, m.initial_speed, 2.0)) return false;
  DriverInputs in = speed.update(run.s(), m.initial_speed, run.dt());
  in.steer_angle = 0.0;
  const double delta = m.steer != 0.0 ? m.steer : steer_for(run.sim().car(), m.initial_speed, 4.0);
  const double sign = m.left ? 1.0 : -1.0;
  const double t0 = run.s().time;
  std::vector<std::pair<double, double>> yaw;  // (t since step start, yaw rate)
  std::vector<double> ay;
  while (run.s().time - t0 < m.steer_time + m.duration) {
    const double t = run.s().time - t0;
    in.steer_angle = sign * delta * std::min(1.0, t / m.steer_time);
    if (!run.step(in)) return false;
    yaw.emplace_back(run.s().time - t0, sign * run.s().angular_velocity_body.z());
    ay.push_back(sign * run.s().accel_body.y());
  }
  // Steady state: the mean over the last second.
  const size_t last = std::min(yaw.size(), static_cast<size_t>(std::lround(1.0 / run.dt())));
  double r_ss = 0.0, ay_ss = 0.0;
  for (size_t i = yaw.size() - last; i < yaw.size(); ++i) { r_ss += yaw[i].second; ay_ss += ay[i]; }
  r_ss /= last;
  ay_ss /= last;
  const double t50 = 0.5 * m.steer_time;  // ISO 7401: times from 50 % of the steering input
  double t90 = -1, r_peak = 0, t_peak = 0;
  for (auto [t, r] : yaw) {
    if (t90 < 0 && r >= 0.9 * r_ss) t90 = t;
    if (r > r_peak) { r_peak = r; t_peak = t; }
  }
  run.add("speed", units::m_per_s_to_kmh(m.initial_speed), "km/h");
  run.add("steer step (road wheel)", units::rad_to_deg(delta), "deg");
  run.add("steady yaw rate", units::rad_to_deg(r_ss), "deg/s");
  run.add("steady lateral accel", ay_ss / kG, "g");
  run.add("yaw-rate gain", r_ss / delta, "1/s");
  run.add("yaw-rate response time (50 % steer to 90 %)", t90 - t50, "s");
  run.add("yaw-rate peak response time", t_peak - t50, "s");
  run.add("yaw-rate overshoot", 100.0 * (r_peak - r_ss) / r_ss, "%");
  return true;
}

/// Amplitude and phase [rad] of the component at angular frequency w of samples (t, y), by least squares.
std::pair<double, double> harmonic(const std::vector<double>& t, const std::vector<double>& y, double w) {
  double ss = 0, cc = 0, sc = 0, ys = 0, yc = 0, s1 = 0, c1 = 0, y1 = 0;
  const double n = static_cast<double>(t.size());
  for (size_t i = 0; i < t.size(); ++i) {
    const double s = std::sin(w * t[i]), c = std::cos(w * t[i]);
    ss += s * s; cc += c * c; sc += s * c; ys += y[i] * s; yc += y[i] * c; s1 += s; c1 += c; y1 += y[i];
  }
  // Remove the mean first (a drift of the yaw rate would leak into the fit), then solve the 2x2 system.
  ss -= s1 * s1 / n; cc -= c1 * c1 / n; sc -= s1 * c1 / n; ys -= y1 * s1 / n; yc -= y1 * c1 / n;
  const double det = ss * cc - sc * sc;
  const double a = (ys * cc - yc * sc) / det, b = (yc * ss - ys * sc) / det;  // y = a sin + b cos
  return {std::hypot(a, b), std::atan2(b, a)};
}

/// One sine-steer measurement at frequency f [Hz] from the current straight running; metrics get `suffix`.
bool sine_at(Runner& run, DriverModel& speed, double v, double amp, double f, double cycles, const std::string& suffix) {
  const double w = 2.0 * kPi * f, period = 1.0 / f;
  const double t0 = run.s().time;
  std::vector<double> ts, steer, yaw, ay;
  double peak_ay = 0, sum_v = 0;
  while (run.s().time - t0 < cycles * period) {
    DriverInputs in = speed.update(run.s(), v, run.dt());  // the speed held by the pedals, the steer open loop
    in.steer_angle = amp * std::sin(w * (run.s().time - t0));
    if (!run.step(in)) return false;
    const double t = run.s().time - t0;
    peak_ay = std::max(peak_ay, std::fabs(run.s().accel_body.y()));
    if (t < period) continue;  // the first cycle is the transient
    ts.push_back(t);
    sum_v += run.s().velocity_body.x();
    steer.push_back(front_steer(run.s()));
    yaw.push_back(run.s().angular_velocity_body.z());
    ay.push_back(run.s().accel_body.y());
  }
  if (ts.size() < 10) { run.result().message = "sine steer needs at least two cycles"; return false; }
  const auto [sa, sp] = harmonic(ts, steer, w);
  const auto [ya, yp] = harmonic(ts, yaw, w);
  const auto [aa, ap] = harmonic(ts, ay, w);
  auto lag = [](double p) { return units::rad_to_deg(std::remainder(p, 2.0 * kPi)); };
  run.add("yaw-rate gain" + suffix, ya / sa, "1/s");
  run.add("yaw-rate phase lag" + suffix, -lag(yp - sp), "deg");
  run.add("lateral accel gain" + suffix, aa / sa / kG, "g/rad");
  run.add("lateral accel phase lag" + suffix, -lag(ap - sp), "deg");
  run.add("peak lateral accel" + suffix, peak_ay / kG, "g");
  run.add("mean speed" + suffix, units::m_per_s_to_kmh(sum_v / ts.size()), "km/h");
  return true;
}

// Sinusoidal steer at constant speed (held by the speed controller: over a slow sine a frozen throttle loses
// several km/h); with several frequencies, 2 s straight between them (a frequency response, one set of metrics
// per frequency).
bool do_sine_steer(Runner& run, const ManeuverSpec& m) {
  DriverModel speed;
  if (!roll_in(run, speed, m.initial_speed, 2.0)) return false;
  const double amp = m.steer != 0.0 ? m.steer : steer_for(run.sim().car(), m.initial_speed, 3.0);
  run.add("speed", units::m_per_s_to_kmh(m.initial_speed), "km/h");
  run.add("steer amplitude (road wheel)", units::rad_to_deg(amp), "deg");
  const std::vector<double> fs = m.frequencies.empty() ? std::vector<double>{m.frequency} : m.frequencies;
  for (size_t i = 0; i < fs.size(); ++i) {
    if (i > 0)  // straight at the speed
      for (long k = std::lround(2.0 / run.dt()); k > 0; --k)
        if (!run.step(speed.update(run.s(), m.initial_speed, run.dt()))) return false;
    char suffix[32] = "";
    if (fs.size() > 1) std::snprintf(suffix, sizeof suffix, " at %g Hz", fs[i]);
    else run.add("frequency", fs[i], "Hz");
    if (!sine_at(run, speed, m.initial_speed, amp, fs[i], m.cycles, suffix)) return false;
  }
  return true;
}

bool do_lane_change(Runner& run, const ManeuverSpec& m) {
  const Vec2 p0 = xy(run.s());
  const double entry = p0.x() + 60.0;  // 60 m of straight lead-in before the entry lane
  const auto path = double_lane_change_path(m.lane_offset, entry, p0.y());
  std::vector<Vec2> full{p0};
  full.insert(full.end(), path.begin(), path.end());
  DriverModelSettings ds;
  ds.lookahead_time = 0.6;
  ds.min_lookahead = 6.0;
  DriverModel driver(full, false, run.sim().car().wheelbase, ds);
  DriverModel speed;
  run.sim().set_initial_speed(m.initial_speed, cruise_gear(run.sim().car(), m.initial_speed));
  // ISO 3888-1 lanes (vehicle width w): entry 1.1 w + 0.25, offset lane 1.2 w + 0.25, exit 1.3 w + 0.25 wide.
  const CarParams& c = run.sim().car();
  const double w = c.chassis.body_width, len = c.chassis.body_length;
  struct Lane { double x0, x1, y, width; };
  const Lane lanes[] = {{entry, entry + 15, p0.y(), 1.1 * w + 0.25},
                        {entry + 45, entry + 70, p0.y() + m.lane_offset, 1.2 * w + 0.25},
                        {entry + 95, entry + 125, p0.y(), 1.3 * w + 0.25}};
  double max_dev = 0, peak_ay = 0, peak_r = 0, peak_beta = 0, v_entry = 0;
  int cone_steps = 0;
  while (run.s().chassis.position.x() < entry + 125.0) {
    DriverInputs in = driver.update(run.s(), m.initial_speed, run.dt());
    if (!run.step(in)) return false;
    const SimSnapshot& s = run.s();
    if (run.s().time > 60.0) { run.result().message = "did not finish in 60 s"; return false; }
    const double x = s.chassis.position.x();
    if (x < entry) { v_entry = s.speed; continue; }
    max_dev = std::max(max_dev, std::fabs(driver.lateral_deviation(xy(s))));
    peak_ay = std::max(peak_ay, std::fabs(s.accel_body.y()));
    peak_r = std::max(peak_r, std::fabs(s.angular_velocity_body.z()));
    peak_beta = std::max(peak_beta, std::fabs(std::atan2(s.velocity_body.y(), std::max(1.0, s.velocity_body.x()))));
    // Cones: the body's corners must stay inside the lane while the car is in a lane section.
    const double cy = std::cos(s.yaw), sy = std::sin(s.yaw);
    for (const Lane& l : lanes) {
      if (x < l.x0 || x > l.x1) continue;
      bool hit = false;
      for (double fx : {-0.5 * len, 0.5 * len})
        for (double fy : {-0.5 * w, 0.5 * w}) {
          const double y = s.chassis.position.y() + sy * fx + cy * fy;
          hit |= std::fabs(y - l.y) > 0.5 * l.width;
        }
      cone_steps += hit;
    }
  }
  run.add("entry speed", units::m_per_s_to_kmh(v_entry), "km/h");
  run.add("exit speed", units::m_per_s_to_kmh(run.s().speed), "km/h");
  run.add("max path deviation", max_dev, "m");
  run.add("peak lateral accel", peak_ay / kG, "g");
  run.add("peak yaw rate", units::rad_to_deg(peak_r), "deg/s");
  run.add("peak body slip angle", units::rad_to_deg(peak_beta), "deg");
  run.add("time with a body corner outside the lanes", cone_steps * run.dt(), "s");
  return true;
}

// ISO 9816 power-off reaction: steady on the circle at `lateral_accel`, then throttle released with the steering
// wheel held where it was.
bool do_lift_off(Runner& run, const ManeuverSpec& m) {
  CircleDriver driver(run.sim(), m.radius, m.left);
  const double v = std::sqrt(m.lateral_accel * m.radius), sign = m.left ? 1.0 : -1.0;
  DriverInputs in;
  in.gear = 1;
  if (!run.hold(in, 0.5)) return false;
  double steady_since = -1.0;
  while (true) {
    const SimSnapshot& s = run.s();
    const double dev = driver.deviation(s);
    const bool ok = std::fabs(s.speed - v) < 0.2 && std::fabs(dev) < 0.3;
    if (!ok) steady_since = -1.0;
    else if (steady_since < 0) steady_since = s.time;
    if (steady_since >= 0 && s.time - steady_since > 3.0) break;
    in = driver.update(s, v, run.dt());
    if (!run.step(in)) return false;
    if (run.s().time > 180.0) { run.result().message = "no steady state on the circle in 180 s"; return false; }
  }
  const SimSnapshot s0 = run.s();
  const double r0 = sign * s0.angular_velocity_body.z(), ay0 = sign * s0.accel_body.y(), psi0 = s0.yaw;
  in.throttle = 0.0;
  in.brake = 0.0;
  double r1 = r0, psi_err1 = 0, ay1 = ay0, dev1 = 0, r_max = r0;
  while (run.s().time - s0.time < m.duration) {
    if (!run.step(in)) return false;
    const SimSnapshot& s = run.s();
    const double t = s.time - s0.time;
    r_max = std::max(r_max, sign * s.angular_velocity_body.z());
    if (t <= 1.0) {
      r1 = sign * s.angular_velocity_body.z();
      // Heading relative to the steady turn continued: positive = the car turns in (tuck-in), negative = runs wide.
      psi_err1 = sign * std::remainder(s.yaw - psi0 - sign * r0 * t, 2.0 * kPi);
      ay1 = sign * s.accel_body.y();
      dev1 = driver.deviation(s) * sign;
    }
  }
  run.add("speed at lift-off", units::m_per_s_to_kmh(s0.speed), "km/h");
  run.add("lateral accel at lift-off", ay0 / kG, "g");
  run.add("yaw rate at lift-off", units::rad_to_deg(r0), "deg/s");
  run.add("yaw rate 1 s after", units::rad_to_deg(r1), "deg/s");
  run.add("peak yaw rate after", units::rad_to_deg(r_max), "deg/s");
  run.add("heading change vs steady turn at 1 s (+ = tuck-in)", units::rad_to_deg(psi_err1), "deg");
  run.add("lateral accel 1 s after", ay1 / kG, "g");
  run.add("path deviation at 1 s (+ = inside)", dev1, "m");
  return true;
}

bool do_flying_lap(Runner& run, const ManeuverSpec& m, const StepObserver& observe, const StopRequest& stop) {
  const LapObserver obs = [&](const SimSnapshot& s) {
    if (observe) observe(s);
    return !(stop && stop());
  };
  const LapResult out = run_lap(run.sim(), m.lap, obs);
  if (!out.completed) { run.result().message = "out-lap: " + out.message; return false; }
  const LapResult lap = run_lap(run.sim(), m.lap, obs);
  if (!lap.completed) { run.result().message = "timed lap: " + lap.message; return false; }
  run.add("out-lap time", out.lap_time, "s");
  run.add("lap time", lap.lap_time, "s");
  run.add("lap distance", lap.distance, "m");
  run.add("average speed", units::m_per_s_to_kmh(lap.distance / lap.lap_time), "km/h");
  run.add("max speed", units::m_per_s_to_kmh(lap.max_speed), "km/h");
  run.add("max path deviation", lap.max_deviation, "m");
  run.add("rms path deviation", lap.rms_deviation, "m");
  run.add("steps off the road", static_cast<double>(lap.off_road_steps), "");
  return true;
}

/// Mean longitudinal acceleration [m/s^2] over 1 s at full throttle from v in `gear` (a fresh car each time).
double accel_at(const Simulation& sim, double v, int gear) {
  Simulation probe(sim.car(), sim.ground(), sim.settings());
  probe.set_initial_speed(v, gear);
  DriverInputs in;
  in.throttle = 1.0;
  in.automatic = false;
  if (!run_for(probe, in, 0.3)) return std::numeric_limits<double>::quiet_NaN();
  const double v0 = probe.snapshot().velocity_body.x();
  if (!run_for(probe, in, 1.0)) return std::numeric_limits<double>::quiet_NaN();
  return probe.snapshot().velocity_body.x() - v0;
}

// Top speed: the speed where full-throttle acceleration is zero, found by the secant method in each of the top
// three gears (a direct run would need tens of kilometres: near the top the speed approaches it exponentially
// with a time constant of ~30 s).
bool do_top_speed(Runner& run, const ManeuverSpec&) {
  const CarParams& c = run.sim().car();
  const int n = static_cast<int>(c.driveline.gear_ratios.size());
  double best = 0.0;
  int best_gear = 0;
  for (int g = std::max(1, n - 2); g <= n; ++g) {
    // The engine's redline in this gear bounds the search.
    const double v_red = c.engine.redline_speed * c.tire(kRearLeft).radius / (c.driveline.gear_ratios[g - 1] * c.driveline.final_drive);
    double va = std::min(v_red * 0.8, 60.0), vb = std::min(v_red * 0.98, 90.0);
    double fa = accel_at(run.sim(), va, g), fb = accel_at(run.sim(), vb, g);
    double v = vb;
    if (fb > 0) { v = vb; }  // still accelerating at the redline: the top speed in this gear is the limiter
    else {
      for (int it = 0; it < 12 && std::fabs(fb) > 1e-3 && std::fabs(fb - fa) > 1e-9; ++it) {
        const double vn = std::clamp(vb - fb * (vb - va) / (fb - fa), 10.0, v_red);
        va = vb; fa = fb; vb = vn; fb = accel_at(run.sim(), vb, g);
      }
      v = vb;
    }
    if (fa > 0 || fb > -0.05) {
      if (v > best) { best = v; best_gear = g; }
    }
  }
  // A short full-throttle run at the top speed for the telemetry.
  run.sim().set_initial_speed(best, best_gear);
  DriverInputs in;
  in.throttle = 1.0;
  in.automatic = false;
  if (!run.hold(in, 2.0)) return false;
  run.add("top speed", units::m_per_s_to_kmh(best), "km/h");
  run.add("top speed", best / 0.44704, "mph");
  run.add("gear", best_gear, "");
  return true;
}

}  // namespace

const char* maneuver_name(ManeuverKind k) { return kNames[static_cast<int>(k)]; }
std::vector<std::string> maneuver_names() { return {std::begin(kNames), std::end(kNames)}; }

double ManeuverResult::value(const std::string& name) const {
  for (const Metric& m : metrics)
    if (m.name == name) return m.value;
  return std::numeric_limits<double>::quiet_NaN();
}

std::string default_ground_for(ManeuverKind k) {
  switch (k) {
    case ManeuverKind::kAcceleration:
    case ManeuverKind::kBraking:
    case ManeuverKind::kCoastDown:
    case ManeuverKind::kTopSpeed:
      return "dragstrip";
    case ManeuverKind::kFlyingLap:
      return "";
    default:
      return "flat";
  }
}

void place_for_maneuver(ManeuverKind k, GroundMesh& g) {
  if (g.name == "flat" && k != ManeuverKind::kInputs) g.spawn_position = {-400.0, 0.0, 0.0};
}

int cruise_gear(const CarParams& c, double v) {
  const auto& gr = c.driveline.gear_ratios;
  const double wheel = v / c.tire(kRearLeft).radius;
  int best = 1;
  for (int g = 1; g <= static_cast<int>(gr.size()); ++g)
    if (wheel * gr[g - 1] * c.driveline.final_drive >= 0.45 * c.engine.redline_speed) best = g;
  return best;
}

std::vector<Vec2> circle_path(double r, double x0, double y0, bool left) {
  std::vector<Vec2> p;
  const int n = std::max(72, static_cast<int>(2.0 * kPi * r / 1.0));  // about 1 m segments
  const double s = left ? 1.0 : -1.0;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    p.emplace_back(x0 + r * std::sin(a), y0 + s * r * (1.0 - std::cos(a)));
  }
  return p;
}

std::vector<Vec2> double_lane_change_path(double offset, double x0, double y0) {
  // ISO 3888-1 sections: entry lane 15 m, lane change 30 m, offset lane 25 m, lane change 25 m, exit lane 30 m
  // (then 50 m more to leave the test), with half-cosine transitions between the lane centres.
  std::vector<Vec2> p;
  auto y_at = [&](double x) {
    const double u = x - x0;
    if (u < 15.0) return 0.0;
    if (u < 45.0) return offset * 0.5 * (1.0 - std::cos(kPi * (u - 15.0) / 30.0));
    if (u < 70.0) return offset;
    if (u < 95.0) return offset * 0.5 * (1.0 + std::cos(kPi * (u - 70.0) / 25.0));
    return 0.0;
  };
  for (double x = x0; x <= x0 + 175.0 + 1e-9; x += 0.5) p.emplace_back(x, y0 + y_at(x));
  return p;
}

ManeuverResult run_maneuver(Simulation& sim, const ManeuverSpec& spec, const StepObserver& observe,
                            const StopRequest& stop) {
  ManeuverResult r;
  Runner run(sim, observe, stop, r);
  ManeuverSpec m = spec;
  if (m.steering_wheel != 0.0) m.steer = m.steering_wheel / sim.car().steering.steering_ratio;
  switch (m.kind) {
    case ManeuverKind::kInputs: r.ok = do_inputs(run, m); break;
    case ManeuverKind::kAcceleration: r.ok = do_acceleration(run, m); break;
    case ManeuverKind::kBraking: r.ok = do_braking(run, m); break;
    case ManeuverKind::kCoastDown: r.ok = do_coast_down(run, m); break;
    case ManeuverKind::kSteadyStateCircle: r.ok = do_circle(run, m); break;
    case ManeuverKind::kStepSteer: r.ok = do_step_steer(run, m); break;
    case ManeuverKind::kSineSteer: r.ok = do_sine_steer(run, m); break;
    case ManeuverKind::kDoubleLaneChange: r.ok = do_lane_change(run, m); break;
    case ManeuverKind::kLiftOff: r.ok = do_lift_off(run, m); break;
    case ManeuverKind::kFlyingLap: r.ok = do_flying_lap(run, m, observe, stop); break;
    case ManeuverKind::kTopSpeed: r.ok = do_top_speed(run, m); break;
  }
  return r;
}

}  // namespace apex
