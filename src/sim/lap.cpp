#include "sim/lap.h"

#include <algorithm>
#include <cmath>

#include "sim/driver_model.h"
#include "sim/watchdog.h"

namespace apex {

SpeedProfile::SpeedProfile(const std::vector<Vec2>& path, bool closed, double lat_accel, double brake_decel,
                           double drive_accel, double v_max)
    : closed_(closed) {
  const size_t n = path.size();
  s_.assign(n, 0.0);
  for (size_t i = 1; i < n; ++i) s_[i] = s_[i - 1] + (path[i] - path[i - 1]).norm();
  length_ = s_.empty() ? 0.0 : s_.back() + (closed && n > 2 ? (path.front() - path.back()).norm() : 0.0);
  // Curvature of the circle through each vertex and its neighbours; the speed plans with the largest |curvature|
  // within two vertices either side, so a short corner or a chicane is not averaged away.
  std::vector<double> k(n, 0.0);
  const auto at = [&](long i) { return path[closed ? (i % static_cast<long>(n) + n) % n : std::clamp<long>(i, 0, n - 1)]; };
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = at(static_cast<long>(i) - 1), b = at(i), c = at(i + 1);
    const double cross = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    const double d = (b - a).norm() * (c - b).norm() * (c - a).norm();
    k[i] = d > 1e-9 ? 2.0 * cross / d : 0.0;
  }
  kappa_.assign(n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    for (long j = static_cast<long>(i) - 2; j <= static_cast<long>(i) + 2; ++j) {
      if (!closed && (j < 0 || j >= static_cast<long>(n))) continue;
      const double kj = k[(j % static_cast<long>(n) + n) % n];
      if (std::fabs(kj) > std::fabs(kappa_[i])) kappa_[i] = kj;
    }
  }
  v_.assign(n, v_max);
  for (size_t i = 0; i < n; ++i) v_[i] = std::min(v_max, std::sqrt(lat_accel / std::max(std::fabs(kappa_[i]), 1e-6)));
  // Braking (backward) and drive (forward) passes; twice around on a closed path so the limits carry over the
  // start.
  const auto ds = [&](size_t i, size_t j) {  // distance from vertex i to the next vertex j
    return j > i ? s_[j] - s_[i] : length_ - s_[i] + s_[j];
  };
  const int rounds = closed ? 2 : 1;
  for (int r = 0; r < rounds; ++r)
    for (size_t c = n; c-- > 0;) {
      const size_t next = c + 1 < n ? c + 1 : 0;
      if (!closed && c + 1 >= n) continue;
      v_[c] = std::min(v_[c], std::sqrt(v_[next] * v_[next] + 2.0 * brake_decel * ds(c, next)));
    }
  for (int r = 0; r < rounds; ++r)
    for (size_t c = 0; c < n; ++c) {
      const size_t next = c + 1 < n ? c + 1 : 0;
      if (!closed && c + 1 >= n) continue;
      v_[next] = std::min(v_[next], std::sqrt(v_[c] * v_[c] + 2.0 * drive_accel * ds(c, next)));
    }
}

double SpeedProfile::at(double s) const {
  if (v_.empty()) return 0.0;
  if (closed_) s = std::fmod(std::fmod(s, length_) + length_, length_);
  const auto it = std::upper_bound(s_.begin(), s_.end(), s);
  if (it == s_.begin()) return v_.front();
  const size_t i = static_cast<size_t>(it - s_.begin()) - 1;
  const size_t j = i + 1 < v_.size() ? i + 1 : (closed_ ? 0 : i);
  const double s1 = j > i ? s_[j] : length_;
  const double f = s1 > s_[i] ? (s - s_[i]) / (s1 - s_[i]) : 0.0;
  return v_[i] + std::clamp(f, 0.0, 1.0) * (v_[j] - v_[i]);
}

double SpeedProfile::min_speed() const { return v_.empty() ? 0.0 : *std::min_element(v_.begin(), v_.end()); }

LapResult run_lap(Simulation& sim, const LapSettings& set, const LapObserver& observe) {
  LapResult r;
  const GroundMesh& g = sim.ground();
  if (g.path.size() < 3 || !g.path_closed) {
    r.message = "the track has no closed centreline to drive";
    return r;
  }
  DriverModelSettings ds;
  ds.lookahead_time = set.lookahead_time;
  DriverModel driver(g.path, true, sim.car().wheelbase, ds);
  const SpeedProfile profile(g.path, true, set.lat_accel, set.brake_decel, set.drive_accel, set.v_max);
  const double lap = driver.path_length();
  const auto xy = [](const SimSnapshot& s) { return Vec2(s.chassis.position.x(), s.chassis.position.y()); };
  PathProgress progress(driver);
  progress.update(xy(sim.snapshot()));
  const double start = driver.progress(xy(sim.snapshot())), t0 = sim.snapshot().time;
  double sum_sq = 0.0;
  long n = 0;
  while (progress.travelled() < lap) {
    const SimSnapshot& s = sim.snapshot();
    // Aim at the speed a little ahead so the controller's lag does not carry the car into a corner too fast.
    const double target = profile.at(start + progress.travelled() + std::max(s.speed, 0.0) * 0.5);
    DriverInputs in = driver.update(s, target, sim.dt());
    if (s.gear == kGearNeutral) in.gear = 1;  // the automatic shifter takes it from first
    // A driver feels the rear step out and lifts: throttle is backed off as the rear tires' slip angle goes past
    // ~4 degrees (near their peak), fully by ~7 degrees. Without it, power oversteer out of slow corners spins the
    // car; the speed controller alone does not know about yaw.
    const double rear_slip = std::max(std::fabs(s.wheels[kRearLeft].slip_angle), std::fabs(s.wheels[kRearRight].slip_angle));
    in.throttle *= std::clamp(1.0 - (rear_slip - 0.07) / 0.05, 0.0, 1.0);
    if (sim.step(in) != kStepOk) {
      r.message = describe_status(sim.snapshot().status, sim.snapshot());
      return r;
    }
    const SimSnapshot& sn = sim.snapshot();
    if (observe && !observe(sn)) {
      r.message = "interrupted";
      return r;
    }
    const double travelled = progress.update(xy(sn));
    const double dev = std::fabs(driver.lateral_deviation(xy(sn)));
    r.max_deviation = std::max(r.max_deviation, dev);
    sum_sq += dev * dev;
    ++n;
    r.max_speed = std::max(r.max_speed, sn.speed);
    r.max_gear = std::max(r.max_gear, sn.gear);
    bool off = false;
    for (const WheelSnapshot& w : sn.wheels) {
      if (!w.contact) continue;
      const Surface& surf = g.surfaces[std::min<size_t>(w.surface, g.surfaces.size() - 1)];
      if (surf.kind == SurfaceKind::kRoad) continue;
      if (!off && r.off_road_steps == 0) {
        r.off_road_surface = surf.name;
        r.off_road_at = std::fmod(start + travelled + lap, lap);
      }
      off = true;
    }
    r.off_road_steps += off;
    if (sn.time - t0 > set.time_limit) {
      r.message = "no lap in " + std::to_string(static_cast<int>(set.time_limit)) + " s";
      return r;
    }
  }
  r.completed = true;
  r.lap_time = sim.snapshot().time - t0;
  r.distance = progress.travelled();
  r.rms_deviation = n ? std::sqrt(sum_sq / n) : 0.0;
  return r;
}

}  // namespace apex
