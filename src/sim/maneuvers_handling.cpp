// The handling maneuvers: ISO 4138 steady-state circle, ISO 7401 step and sine steer, ISO 3888-1 double lane
// change, lift-off in a turn, a flying lap of a track.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <utility>

#include "sim/demo.h"
#include "sim/maneuver_run.h"
#include "vehicle/tire.h"

namespace apex::maneuver_detail {

// ISO 4138 constant-radius method: the driver model holds the circle while the target speed rises slowly.
bool do_circle(Runner& run, const ManeuverSpec& m) {
  CircleDriver driver(run.sim(), m.radius, m.left);
  const double v0 = std::max(m.initial_speed, 3.0);
  const double v_end = m.final_speed > 0 ? m.final_speed : 40.0;
  // One gear throughout (ISO 4138): the lowest that reaches the circle's limit speed (1.2 g on this radius, at
  // most the end speed). An automatic upshift inside the fit's 0.1-0.4 g band opened the clutch for a quarter of
  // a second there and put a kink in the understeer curve.
  const int gear = lowest_gear_to(run.sim().car(), std::min(v_end, std::sqrt(1.2 * kG * m.radius)));
  DriverInputs in;
  in.gear = gear;
  in.automatic = false;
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
    in.gear = gear;
    in.automatic = false;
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
      front_camber = n.wheels[m.left ? kFrontRight : kFrontLeft].camber;  // the outer (loaded) wheel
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
  run.add("outer front wheel's camber at the limit (outward)", units::rad_to_deg(front_camber), "deg");
  run.add("gear held", gear, "-");
  run.add("max path deviation", max_dev, "m");
  run.add("end speed", units::m_per_s_to_kmh(run.s().speed), "km/h");
  return true;
}

/// Steer for a steady lateral acceleration `ay` at v for a neutral-steer car (the default step and amplitude).
static double steer_for(const CarParams& c, double v, double ay) { return c.wheelbase * ay / (v * v); }

// ISO 7401 step steer at constant speed: throttle frozen at the value that held the speed.
bool do_step_steer(Runner& run, const ManeuverSpec& m) {
  DriverModel speed;
  if (!roll_in(run, speed, m.initial_speed, 2.0)) return false;
  DriverInputs in = speed.update(run.s(), m.initial_speed, run.dt());
  in.steer_angle = 0.0;
  const double delta = m.steer != 0.0 ? m.steer : steer_for(run.sim().car(), m.initial_speed, 4.0);
  const double sign = m.left ? 1.0 : -1.0;
  const double t0 = run.s().time;
  const double v_step = run.s().speed;
  std::vector<std::pair<double, double>> yaw;  // (t since step start, yaw rate)
  std::vector<double> ay, speed_at;
  while (run.s().time - t0 < m.steer_time + m.duration) {
    const double t = run.s().time - t0;
    in.steer_angle = sign * delta * std::min(1.0, t / m.steer_time);
    if (!run.step(in)) return false;
    yaw.emplace_back(run.s().time - t0, sign * run.s().angular_velocity_body.z());
    ay.push_back(sign * run.s().accel_body.y());
    speed_at.push_back(run.s().speed);
  }
  // Steady state: the mean over the second that ends 3 s after the step starts (or at the run's end, if sooner).
  // The throttle is held, so the speed falls slowly with the cornering drag; a window fixed in time makes the
  // result the same whatever duration_s the telemetry runs for.
  const double window_end = std::min(m.steer_time + m.duration, 3.0);
  double r_ss = 0.0, ay_ss = 0.0, v_ss = 0.0;
  int count = 0;
  for (size_t i = 0; i < yaw.size(); ++i) {
    if (yaw[i].first <= window_end - 1.0 || yaw[i].first > window_end + 1e-9) continue;
    r_ss += yaw[i].second, ay_ss += ay[i], v_ss += speed_at[i], ++count;
  }
  if (count == 0) { run.result().message = "no samples in the steady-state window"; return false; }
  r_ss /= count, ay_ss /= count, v_ss /= count;
  const double t50 = 0.5 * m.steer_time;  // ISO 7401: times from 50 % of the steering input
  double t90 = -1, r_peak = 0, t_peak = 0;
  for (auto [t, r] : yaw) {
    if (t > window_end) break;
    if (t90 < 0 && r >= 0.9 * r_ss) t90 = t;
    if (r > r_peak) { r_peak = r; t_peak = t; }
  }
  run.add("speed at the step", units::m_per_s_to_kmh(v_step), "km/h");
  run.add("speed in the steady state (2-3 s after the step)", units::m_per_s_to_kmh(v_ss), "km/h");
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
static std::pair<double, double> harmonic(const std::vector<double>& t, const std::vector<double>& y, double w) {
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
static bool sine_at(Runner& run, DriverModel& speed, double v, double amp, double f, double cycles, const std::string& suffix) {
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
  double steady_since = -1.0, ay_f = 0.0, ay_held = 0.0;  // the most lateral acceleration held on the circle
  while (true) {
    const SimSnapshot& s = run.s();
    const double dev = driver.deviation(s);
    const bool ok = std::fabs(s.speed - v) < 0.2 && std::fabs(dev) < 0.3;
    if (!ok) steady_since = -1.0;
    else if (steady_since < 0) steady_since = s.time;
    if (steady_since >= 0 && s.time - steady_since > 3.0) break;
    in = driver.update(s, v, run.dt());
    if (!run.step(in)) return false;
    ay_f += (sign * run.s().accel_body.y() - ay_f) * std::min(1.0, run.dt() / 0.5);  // 0.5 s low-pass
    if (std::fabs(driver.deviation(run.s())) < 0.3) ay_held = std::max(ay_held, ay_f);
    if (run.s().time > 180.0) {
      char b[160];
      std::snprintf(b, sizeof b,
                    "no steady state at %.2f g on the %.0f m circle in 180 s: the car held at most %.2f g there "
                    "(lateral_accel_g beyond its limit?)",
                    m.lateral_accel / kG, m.radius, ay_held / kG);
      run.result().message = b;
      return false;
    }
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

}  // namespace apex::maneuver_detail
