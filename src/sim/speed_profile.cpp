#include "sim/speed_profile.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "core/frame.h"
#include "core/units.h"
#include "vehicle/aero.h"
#include "vehicle/engine.h"
#include "vehicle/tire.h"

namespace apex {

AccelLimits AccelLimits::constant(double lateral, double braking, double drive, double v_max) {
  return AccelLimits{[lateral](double) { return lateral; }, [braking](double) { return braking; },
                     [drive](double) { return drive; }, v_max};
}

AccelLimits car_accel_limits(const CarParams& car, double margin, double v_cap) {
  struct Car {
    double mass, drag;
    std::array<double, kNumWheels> fz0, down;  // [N] static load, [N s^2/m^2] downforce share
    std::array<bool, kNumWheels> driven;
    std::array<std::shared_ptr<TireModel>, kNumWheels> tire;
    std::array<double, kNumWheels> radius;  // [m] unloaded
    double fz(int i, double v) const { return fz0[i] + down[i] * v * v; }
    double rolling(double v) const {  // [N] the tires' rolling resistance moments over their radius
      double f = 0.0;
      for (int i = 0; i < kNumWheels; ++i) f += tire[i]->rolling_resistance_moment(fz(i, v), v, 0.0) / radius[i];
      return f;
    }
    EngineParams engine;
    std::vector<double> ratios;  // [-] gear x final drive
    double efficiency = 1.0, wheel_radius = 0.3;
    double engine_force(double v) const {  // [N] at the driven wheels
      double best = 0.0;
      for (double g : ratios) {
        const double w = std::max(v / wheel_radius * g, engine.idle_speed);
        if (w > engine.redline_speed) continue;
        best = std::max(best, engine_full_torque(engine, w) * g * efficiency / wheel_radius);
      }
      return best;
    }
  };
  auto c = std::make_shared<Car>();
  const double m = car.chassis.total_mass, W = m * units::kStandardGravity;
  c->mass = m;
  c->drag = drag_constant(car.aero);
  for (int i = 0; i < kNumWheels; ++i) {
    const bool front = i < 2;
    c->fz0[i] = 0.5 * W * (front ? car.chassis.front_weight_fraction : 1.0 - car.chassis.front_weight_fraction);
    c->down[i] = 0.5 * (front ? car.aero.downforce_front : car.aero.downforce_rear);
    c->driven[i] = front == (car.driveline.layout == DriveLayout::kFront);
    c->tire[i] = make_tire_model(car.tire(i));
  }
  for (int i = 0; i < kNumWheels; ++i) c->radius[i] = std::max(car.tire(i).radius, 0.05);
  // The engine's force at the driven wheels in the best gear for the speed: the envelope of the gears' curves
  // (the crank at idle speed at most, a slipping launch clutch below it; a gear whose crank would pass the
  // redline is not used), through the driveline's efficiency, at the driven tires' unloaded radius.
  c->engine = car.engine;
  c->ratios = car.driveline.gear_ratios;
  for (double& g : c->ratios) g *= car.driveline.final_drive;
  c->efficiency = car.driveline.efficiency;
  c->wheel_radius = car.tire(car.driveline.layout == DriveLayout::kFront ? kFrontLeft : kRearLeft).radius;
  AccelLimits a;
  a.lateral = [c, margin](double v) {
    double f = 0.0;
    for (int i = 0; i < kNumWheels; ++i) f += c->tire[i]->peak_fy(c->fz(i, v));
    return margin * f / c->mass;
  };
  a.braking = [c, margin](double v) {
    double f = 0.0;
    for (int i = 0; i < kNumWheels; ++i) f += c->tire[i]->peak_fx(c->fz(i, v));
    return (margin * f + c->drag * v * v + c->rolling(v)) / c->mass;
  };
  a.drive = [c, margin](double v) {
    double traction = 0.0;
    for (int i = 0; i < kNumWheels; ++i)
      if (c->driven[i]) traction += c->tire[i]->peak_fx(c->fz(i, v));
    const double f = std::min(margin * traction, c->engine_force(v));
    return (f - c->drag * v * v - c->rolling(v)) / c->mass;
  };
  // Top speed: the first speed where the drive acceleration reaches zero, in 0.1 m/s steps (the gear envelope has
  // kinks, so no bisection).
  a.v_max = v_cap;
  for (double v = 1.0; v < v_cap; v += 0.1)
    if (a.drive(v) <= 0.0) {
      a.v_max = v;
      break;
    }
  return a;
}

SpeedProfile::SpeedProfile(const std::vector<Vec2>& path, bool closed, const AccelLimits& lim, const PathShape& shape)
    : closed_(closed) {
  const size_t n = path.size();
  s_.assign(n, 0.0);
  for (size_t i = 1; i < n; ++i) s_[i] = s_[i - 1] + (path[i] - path[i - 1]).norm();
  length_ = s_.empty() ? 0.0 : s_.back() + (closed && n > 2 ? (path.front() - path.back()).norm() : 0.0);
  // Curvature of the circle through each vertex and the vertices about 10 m either side (k of them: a finely
  // sampled line, like one found on a mesh, would otherwise turn its few centimetres of lateral noise into
  // curvature); the speed plans with the largest |curvature| within those k vertices either side, so a short
  // corner or a chicane is not averaged away.
  const long nl = static_cast<long>(n);
  const double spacing = n > 1 ? length_ / static_cast<double>(closed ? n : n - 1) : 1.0;
  const long k = std::max(1L, std::lround(10.0 / std::max(spacing, 1e-3)));
  const auto wrap = [nl](long i) { return static_cast<size_t>((i % nl + nl) % nl); };
  const auto at = [&](long i) { return path[closed ? wrap(i) : static_cast<size_t>(std::clamp<long>(i, 0, nl - 1))]; };
  std::vector<double> kap(n, 0.0);
  for (long i = 0; i < nl; ++i) {
    const Vec2 a = at(i - k), b = at(i), c = at(i + k);
    const double cross = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    const double d = (b - a).norm() * (c - b).norm() * (c - a).norm();
    kap[i] = d > 1e-9 ? 2.0 * cross / d : 0.0;
  }
  kappa_.assign(n, 0.0);
  for (long i = 0; i < nl; ++i)
    for (long j = i - k; j <= i + k; ++j) {
      if (!closed && (j < 0 || j >= nl)) continue;
      if (std::fabs(kap[wrap(j)]) > std::fabs(kappa_[i])) kappa_[i] = kap[wrap(j)];
    }
  // Cornering speed: the highest speed below v_max where the corner's need fits the limit (bisection; downforce
  // makes lateral grow with v, so there is no closed form). Bank and vertical curvature per PathShape.
  const bool banked = shape.bank.size() == n, vertical = shape.vertical_curvature.size() == n;
  constexpr double g = units::kStandardGravity;
  // Normal load factor at vertex i and speed v (1 on level ground), at least 0.1 (over a sharp crest the tyres
  // keep some load in the plan; a car that leaves the road is beyond any plan).
  const auto load = [&](size_t i, double v) {
    const double th = banked ? shape.bank[i] * (kappa_[i] >= 0.0 ? 1.0 : -1.0) : 0.0;  // helping the turn
    const double kv = vertical ? shape.vertical_curvature[i] : 0.0;
    return std::max(0.1, std::cos(th) + v * v * (std::fabs(kappa_[i]) * std::sin(th) + kv * std::cos(th)) / g);
  };
  const auto fits = [&](size_t i, double v) {
    const double th = banked ? shape.bank[i] * (kappa_[i] >= 0.0 ? 1.0 : -1.0) : 0.0;
    return v * v * std::fabs(kappa_[i]) * std::cos(th) - g * std::sin(th) <= lim.lateral(v) * load(i, v);
  };
  v_.assign(n, lim.v_max);
  for (size_t i = 0; i < n; ++i) {
    if (fits(i, lim.v_max)) continue;
    double lo = 0.0, hi = lim.v_max;
    for (int it = 0; it < 50; ++it) {
      const double mid = 0.5 * (lo + hi);
      (fits(i, mid) ? lo : hi) = mid;
    }
    v_[i] = lo;
  }
  // Braking (backward) and drive (forward) passes; twice around on a closed path so the limits carry over the
  // start. Each segment uses the acceleration at the speed it starts from, in the pass's direction.
  const auto ds = [&](size_t i, size_t j) { return j > i ? s_[j] - s_[i] : length_ - s_[i] + s_[j]; };
  const int rounds = closed ? 2 : 1;
  for (int r = 0; r < rounds; ++r)
    for (size_t c = n; c-- > 0;) {
      if (!closed && c + 1 >= n) continue;
      const size_t next = c + 1 < n ? c + 1 : 0;
      const double a = std::max(lim.braking(v_[next]), 0.0) * std::min(load(next, v_[next]), 1.0);
      v_[c] = std::min(v_[c], std::sqrt(v_[next] * v_[next] + 2.0 * a * ds(c, next)));
    }
  for (int r = 0; r < rounds; ++r)
    for (size_t c = 0; c < n; ++c) {
      if (!closed && c + 1 >= n) continue;
      const size_t next = c + 1 < n ? c + 1 : 0;
      const double a = std::max(lim.drive(v_[c]), 0.0) * std::min(load(c, v_[c]), 1.0);
      v_[next] = std::min(v_[next], std::sqrt(v_[c] * v_[c] + 2.0 * a * ds(c, next)));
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

double SpeedProfile::planned_time() const {
  double t = 0.0;
  const size_t n = v_.size();
  for (size_t i = 0; i + 1 < n + (closed_ ? 1 : 0); ++i) {
    const size_t j = (i + 1) % n;
    const double ds = j > i ? s_[j] - s_[i] : length_ - s_[i];
    t += 2.0 * ds / std::max(v_[i] + v_[j], 1e-6);  // constant acceleration between vertices
  }
  return t;
}

double SpeedProfile::min_speed() const { return v_.empty() ? 0.0 : *std::min_element(v_.begin(), v_.end()); }
double SpeedProfile::max_speed() const { return v_.empty() ? 0.0 : *std::max_element(v_.begin(), v_.end()); }

}  // namespace apex
