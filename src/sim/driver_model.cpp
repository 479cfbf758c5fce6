#include "sim/driver_model.h"

#include <cmath>
#include <limits>

#include "sim/simulation.h"

namespace apex {

DriverModel::DriverModel(std::vector<Vec2> path, bool closed, double wheelbase, DriverModelSettings s)
    : path_(std::move(path)), closed_(closed), wheelbase_(wheelbase), set_(s) {
  if (closed_ && !path_.empty()) path_.push_back(path_.front());
  s_.resize(path_.size(), 0.0);
  for (size_t i = 1; i < path_.size(); ++i) s_[i] = s_[i - 1] + (path_[i] - path_[i - 1]).norm();
  length_ = s_.empty() ? 0.0 : s_.back();
}

size_t DriverModel::nearest(const Vec2& p) const {
  size_t best = 0;
  double d = std::numeric_limits<double>::max();
  for (size_t i = 0; i + 1 < path_.size(); ++i) {
    const Vec2 a = path_[i], ab = path_[i + 1] - a;
    const double t = clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const double di = (a + t * ab - p).squaredNorm();
    if (di < d) { d = di; best = i; }
  }
  return best;
}

double DriverModel::progress(const Vec2& p) const {
  const size_t i = nearest(p);
  const Vec2 a = path_[i], ab = path_[i + 1] - a;
  const double t = clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return s_[i] + t * ab.norm();
}

double DriverModel::lateral_deviation(const Vec2& p) const {
  const size_t i = nearest(p);
  const Vec2 a = path_[i], ab = (path_[i + 1] - a).normalized();
  const Vec2 d = p - a;
  return ab.x() * d.y() - ab.y() * d.x();
}

Vec2 DriverModel::point_at(double s) const {
  if (closed_) s = std::fmod(std::fmod(s, length_) + length_, length_);
  s = clamp(s, 0.0, length_);
  const size_t i = static_cast<size_t>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin());
  if (i == 0) return path_.front();
  if (i >= s_.size()) return path_.back();
  const double t = (s - s_[i - 1]) / (s_[i] - s_[i - 1]);
  return path_[i - 1] + t * (path_[i] - path_[i - 1]);
}

void DriverModel::pedals(const SimSnapshot& snap, DriverInputs& in, double dt) {
  double drive = 0.0, lock = 0.0;
  for (const auto& w : snap.wheels) {
    if (!w.contact || w.tire_blend < 0.5) continue;  // slip ratio means little near standstill
    drive = std::max(drive, w.slip_ratio);
    lock = std::max(lock, -w.slip_ratio);
  }
  // Each pedal follows the demand at pedal_rate, and goes back at that rate while its tires slip too much.
  const double step = set_.pedal_rate * dt;
  const bool spin = set_.max_drive_slip > 0.0 && drive > set_.max_drive_slip;
  const bool locked = set_.max_brake_slip > 0.0 && lock > set_.max_brake_slip;
  throttle_ = spin ? std::max(0.0, throttle_ - step) : throttle_ + clamp(in.throttle - throttle_, -step, step);
  brake_ = locked ? std::max(0.0, brake_ - step) : brake_ + clamp(in.brake - brake_, -step, step);
  in.throttle = std::min(throttle_, in.throttle);
  in.brake = std::min(brake_, in.brake);
}

DriverInputs DriverModel::update(const SimSnapshot& snap, double target_speed, double dt) {
  DriverInputs in;
  const double v = snap.velocity_body.x();
  const double e = target_speed - v;
  // PI with conditional integration (anti-windup): the integral only grows while the pedal is not pinned at a
  // limit, so a long run-up does not leave a full-throttle integral behind when the target speed is reached.
  const double raw = set_.speed_kp * e + set_.speed_ki * integ_;
  if ((raw < set_.max_throttle || e < 0.0) && (raw > 0.0 || e > 0.0)) integ_ += e * dt;
  in.throttle = clamp(set_.speed_kp * e + set_.speed_ki * integ_, 0.0, set_.max_throttle);
  in.brake = e < -1.0 ? clamp(set_.brake_kp * (-e - 1.0), 0.0, 1.0) : 0.0;
  pedals(snap, in, dt);
  if (path_.size() >= 2) {
    const Vec2 p(snap.chassis.position.x(), snap.chassis.position.y());
    const double ld = std::max(set_.min_lookahead, std::fabs(v) * set_.lookahead_time);
    const Vec2 target = point_at(progress(p) + ld);
    const Vec2 d = target - p;
    const double heading = snap.yaw;
    const double alpha = std::atan2(d.y(), d.x()) - heading;
    in.steer_angle = std::atan2(2.0 * wheelbase_ * std::sin(alpha), d.norm());
  }
  return in;
}

double PathProgress::update(const Vec2& p) {
  const double s = driver_.progress(p), lap = driver_.path_length();
  if (!started_) {
    started_ = true;
    prev_ = s;
    return travelled_;
  }
  double d = s - prev_;
  if (d < -0.5 * lap) d += lap;
  if (d > 0.5 * lap) d -= lap;
  travelled_ += d;
  prev_ = s;
  return travelled_;
}

}  // namespace apex
