#include "sim/ai_driver.h"

#include <algorithm>
#include <cmath>

namespace apex {
namespace {

Vec2 xy(const SimSnapshot& s) { return Vec2(s.chassis.position.x(), s.chassis.position.y()); }

// Pure pursuit: a lookahead of 0.7 s of travel. Shorter tracks the line more tightly but, after a move across to
// another line at speed, overshoots into a weave (measured: 0.5 s at 28 m/s swung 3.4 m past a 3.7 m move).
constexpr double kLookaheadTime = 0.5;   // [s]
constexpr double kMinLookahead = 6.0;    // [m]
constexpr double kYawRateGain = 0.04;    // [rad per rad/s] steering against yaw rate in excess of the line's
constexpr double kLateralRate = 1.0;     // [m/s] how fast the driver moves across to another line
constexpr double kSideGap = 1.2;         // [m] space it leaves between its car and another, side by side
constexpr double kLook = 80.0;           // [m] how far ahead it watches for cars in its way

DriverModelSettings feet_settings() {
  DriverModelSettings s;
  s.lookahead_time = kLookaheadTime;
  return s;
}

}  // namespace

AiDriver::AiDriver(std::shared_ptr<const RacingLine> line, const CarParams& car, const AiSkill& skill,
                   const PathShape& shape)
    : line_(std::move(line)),
      wheelbase_(car.wheelbase),
      half_width_(0.5 * car.chassis.body_width),
      length_(car.chassis.body_length),
      skill_(skill),
      limit_(car_accel_limits(car, 0.85)),
      profile_(line_->path.points(), true, car_accel_limits(car, skill.grip), shape),
      feet_({}, false, car.wheelbase, feet_settings()) {}

Traffic AiDriver::traffic_of(const RacingLine& line, const SimSnapshot& s, const size_t* hint) {
  return traffic_of(line.path.locate(xy(s), hint), s);
}

void AiDriver::was_reset() {
  mode_ = AiMode::kRacing;
  stuck_time_ = mode_time_ = off_time_ = pass_timer_ = 0.0;
  reverse_tries_ = 0;
  offset_ = offset_goal_ = 0.0;
  located_ = false;
  delayed_.clear();
}

DriverInputs AiDriver::update(const SimSnapshot& self, std::span<const Traffic> others, double dt,
                              const PathPosition* located) {
  clock_ += dt;
  pos_ = located ? *located : line_->path.locate(xy(self), locate_hint());
  located_ = true;
  if (mode_ != AiMode::kRacing) return recover(self, dt);
  const double v = target_ = target_speed(self, others, dt);
  if (self.speed > 15.0) reverse_tries_ = 0;  // going again: the next incident gets its three tries
  // Stuck (in a wall, spun to a stop, beached) while nothing ahead holds it up: reverse out, three times at most.
  stuck_time_ = (self.speed < 1.0 && v > 3.0) ? stuck_time_ + dt : 0.0;
  const bool rolled = std::fabs(self.roll) > 1.2;
  const double room = std::max(line_->room(pos_.s, +1), line_->room(pos_.s, -1));
  off_time_ = std::fabs(pos_.lateral) > room + 8.0 || rolled ? off_time_ + dt : 0.0;
  if (off_time_ > 5.0 || (stuck_time_ > 2.0 && reverse_tries_ >= 3)) {
    mode_ = AiMode::kWantsReset;
    return recover(self, dt);
  }
  if (stuck_time_ > 2.0) {
    mode_ = AiMode::kReversing;
    mode_time_ = 0.0;
    reverse_from_ = xy(self);
    ++reverse_tries_;
    return recover(self, dt);
  }
  return steer_and_pedals(self, v, dt);
}

double AiDriver::target_speed(const SimSnapshot& self, std::span<const Traffic> others, double dt) {
  const double v = std::max(self.speed, 0.0);
  const RacingLine& L = *line_;
  const double car_gap = 2.0 * half_width_ + kSideGap;  // [m] centre to centre, side by side
  const double in_lane = 2.0 * half_width_ + 0.6;       // [m] closer than this laterally: in the way
  // The plan a little ahead, so the controller's lag (and the driver's own reaction time, which a driver knows and
  // brakes early for) does not carry the car into a corner too fast.
  const double planned = profile_.at(pos_.s + v * (0.5 + skill_.reaction));
  double vt = planned;
  // The car in the way ahead: where this car is, or where it is going.
  const Traffic* ahead = nullptr;
  double ahead_gap = kLook;
  for (const Traffic& o : others) {
    const double ds = L.path.delta(pos_.s, o.s);
    const double sep_now = std::fabs(o.lateral - pos_.lateral), sep_aim = std::fabs(o.lateral - offset_);
    if (ds > 0.0 && ds < kLook && std::min(sep_now, sep_aim) < in_lane && ds - length_ < ahead_gap) {
      ahead = &o;
      ahead_gap = ds - length_;
    }
  }
  pass_timer_ = std::max(0.0, pass_timer_ - dt);
  if (ahead) {
    // Follow at a gap that grows with speed; a gap too short is opened at most 5 m/s below the other car's speed
    // (dropping back, not braking to the limit for it at speed).
    const double desired = 3.0 + 0.4 * v;
    vt = std::min(vt, std::max(0.0, ahead->speed + std::max(0.8 * (ahead_gap - desired), -5.0)));
    // A faster car pulls out to pass, to the side with more room, but never into a braking zone: only where the
    // plan holds its speed over the next 3 s.
    // A car stopped or crawling (a spin's end, a car in trouble) is gone round wherever it is, braking zone or not.
    const bool obstacle = ahead->speed < 5.0;
    bool clear_road = true;
    for (double t = 0.5; t <= 3.0; t += 0.5) clear_road = clear_road && profile_.at(pos_.s + v * t) > v - 1.0;
    if (pass_timer_ <= 0.0 && planned > ahead->speed + 1.0 && ahead_gap < 30.0 && (clear_road || obstacle)) {
      // The room beside it over the pass, the less of it at each side. The pass is as long as the road the other
      // car covers while this one gains some 20 m on it, at most 150 m: beside a car stopped in a bend, a car's
      // length of room is the pass (150 m there, which a bend does not give, kept it waiting behind for good).
      const double gain = std::max(planned - ahead->speed, 0.1);
      const double pass = std::min(150.0, 20.0 + ahead->speed * 20.0 / gain);
      double left = 1e9, right = 1e9;
      for (double x = 0.0; x <= pass; x += 5.0) {
        left = std::min(left, L.room(ahead->s + x, +1) - ahead->lateral);
        right = std::min(right, L.room(ahead->s + x, -1) + ahead->lateral);
      }
      if (std::max(left, right) >= car_gap) {
        pass_side_ = left >= right ? 1 : -1;
        pass_lateral_ = ahead->lateral + pass_side_ * car_gap;
        pass_timer_ = 4.0;  // committed for 4 s (renewed while the car is still ahead)
      }
    }
    // Going round an obstacle it has come up to: it creeps on while it moves across (held at the gap behind a car
    // that does not move, it would wait there for good).
    if (obstacle && pass_timer_ > 0.0 && ahead_gap > 0.3) vt = std::max(vt, std::min(planned, 3.0));
  }
  // Its goal: the racing line, or the passing line while committed to a pass.
  double goal = pass_timer_ > 0.0 ? pass_lateral_ : 0.0;
  // Side by side (overlapping): never closer than a car's width and a gap; it stays on its own side of the other.
  for (const Traffic& o : others) {
    const double ds = L.path.delta(pos_.s, o.s);
    // A pass under way goes on while the car being passed is up to 40 m ahead and slower than this car's plan (on
    // a straight at equal speeds it holds the side line into the braking zone, where the pass is made), or
    // alongside, until it is 5 m behind.
    // It also stays out there, dropping back if it must, while the car is closer ahead than the following gap:
    // moving back in behind it any sooner is moving in at a gap it would brake hard for, at speed, in a corner.
    // Only while the road ahead (3 s of it) leaves the passing line its room: where it narrows the pass is given up
    // early enough to drop back behind.
    const double follow_gap = length_ + 3.0 + 0.4 * v;
    if (pass_timer_ > 0.0 && ds > -(length_ + 5.0) && ds < 40.0 && std::fabs(o.lateral - pass_lateral_) > 0.5 * car_gap &&
        (ds < follow_gap || planned > o.speed + 0.5)) {
      bool room = true;
      for (double x = 0.0; x <= 3.0 * v && room; x += 10.0)
        room = pass_side_ > 0 ? L.room(pos_.s + x, +1) >= pass_lateral_ - 0.3 : L.room(pos_.s + x, -1) >= -pass_lateral_ - 0.3;
      if (room) pass_timer_ = std::max(pass_timer_, 0.5);
    }
    if (std::fabs(ds) > length_ + 1.0) continue;
    // Overlapping and too close across: the car behind gives way (drops back), the one ahead goes on.
    if (ds > 0.0 && std::fabs(o.lateral - pos_.lateral) < car_gap) vt = std::min(vt, std::max(0.0, o.speed - 2.0));
    const double side = pos_.lateral >= o.lateral ? 1.0 : -1.0;
    if (side > 0.0) goal = std::max(goal, o.lateral + car_gap);
    else goal = std::min(goal, o.lateral - car_gap);
  }
  // Within the road where the car is and where it is looking, moving across at a limited rate (a jump in the
  // target is a jerk of the wheel, and at speed the start of a weave).
  const double s_look = pos_.s + std::max(kMinLookahead, v * kLookaheadTime);
  const double room_left = std::min(L.room(pos_.s, +1), L.room(s_look, +1));
  const double room_right = std::min(L.room(pos_.s, -1), L.room(s_look, -1));
  offset_goal_ = clamp(goal, -room_right, room_left);
  const double step = kLateralRate * dt;
  offset_ += clamp(offset_goal_ - offset_, -step, step);
  offset_ = clamp(offset_, -L.room(pos_.s, -1), L.room(pos_.s, +1));
  // Off the racing line the corners are tighter on the inside: the plan's speed scales with the square root of
  // the radii (curvature kappa / (1 - d kappa) at lateral offset d), at the car and at its lookahead point.
  for (double sa : {pos_.s, pos_.s + std::max(kMinLookahead, v * kLookaheadTime)}) {
    const double k = L.path.curvature(sa);
    vt *= std::sqrt(clamp(1.0 - offset_ * k, 0.25, 1.0));
  }
  return vt;
}

DriverInputs AiDriver::steer_and_pedals(const SimSnapshot& self, double speed, double dt) {
  const RacingLine& L = *line_;
  const double v = self.velocity_body.x();
  // Pure pursuit: the arc through the point `ld` ahead on the (side) line; its curvature 2 sin(alpha) / d.
  const double ld = std::max(kMinLookahead, std::fabs(v) * kLookaheadTime);
  const double st = pos_.s + ld;
  const double off = clamp(offset_, -L.room(st, -1), L.room(st, +1));
  const Vec2 target = L.path.point(st) + off * L.path.normal(st);
  const Vec2 d = target - xy(self);
  const double alpha = std::atan2(d.y(), d.x()) - self.yaw;
  const double arc = 2.0 * std::sin(alpha) / std::max(d.norm(), 1.0);
  // The arc it steers is the path it drives now: no faster than the tires can hold on it (at 0.85 of their peak:
  // the limit as a driver feels it, above the plan's margin). Away from the line (back from a pass, after a slide
  // or a nudge) the correction takes grip, and a car that kept the plan's speed through it slid wider still and
  // weaved (measured at 45 m/s).
  speed = std::min(speed, std::sqrt(limit_.lateral(std::fabs(v)) / std::max(std::fabs(arc), 1e-6)));
  DriverInputs in = feet_.update(self, speed, dt);  // pedals only: the feet have no path
  in.steer_angle = std::atan(wheelbase_ * arc);
  // No more lock towards the line than the tyres can use: the kinematic angle for the lateral limit at this speed,
  // plus the steer an understeering car needs beyond it (about 1 deg per g: the C5's 1.03 deg/g,
  // docs/validation.md), times 1.5. A larger input at speed only saturates the fronts and then snaps the rear (a
  // lap-1 spin at 36 m/s, measured).
  const double a_max = limit_.lateral(std::fabs(v));
  const double max_steer = 1.5 * (std::atan(wheelbase_ * a_max / std::max(v * v, 1e-6)) + 0.0175 * a_max / 9.80665);
  in.steer_angle = clamp(in.steer_angle, -max_steer, max_steer);
  // Yaw rate beyond what the line asks for (the rear stepping out) is steered against, outside that limit.
  const double yaw_rate_line = v * L.path.curvature(pos_.s);
  in.steer_angle += kYawRateGain * (yaw_rate_line - self.angular_velocity_body.z());
  // The rear stepping out: lift (as the lap driver; the speed controller alone knows nothing of yaw).
  const double rear_slip =
      std::max(std::fabs(self.wheels[kRearLeft].slip_angle), std::fabs(self.wheels[kRearRight].slip_angle));
  in.throttle *= std::clamp(1.0 - (rear_slip - 0.07) / 0.05, 0.0, 1.0);
  // Braking into a corner with the rear stepping out: ease off the brake too (to 30 %), or it keeps the rear light.
  in.brake *= std::clamp(1.0 - (rear_slip - 0.07) / 0.05, 0.3, 1.0);
  if (self.gear <= kGearNeutral) in.gear = 1;
  // Reaction time: the pedals act on what was decided `reaction` seconds ago.
  if (skill_.reaction > 0.0) {
    delayed_.emplace_back(clock_ + skill_.reaction, in);
    DriverInputs late = delayed_.front().second;
    while (!delayed_.empty() && delayed_.front().first <= clock_) {
      late = delayed_.front().second;
      delayed_.pop_front();
    }
    in.throttle = late.throttle;
    in.brake = late.brake;
  }
  return in;
}

DriverInputs AiDriver::recover(const SimSnapshot& self, double dt) {
  mode_time_ += dt;
  DriverInputs in;
  if (mode_ == AiMode::kWantsReset) {
    in.brake = 1.0;
    return in;
  }
  // Reversing: back away from what stopped it, turning the nose towards the line (in reverse the steering acts the
  // other way round), for 2.5 s or 6 m, then race on.
  const RacingLine& L = *line_;
  const Vec2 ahead = L.path.point(pos_.s + 10.0) - xy(self);
  const double heading_error = std::remainder(std::atan2(ahead.y(), ahead.x()) - self.yaw, 2.0 * M_PI);
  in.gear = kGearReverse;
  in.throttle = self.speed < 3.0 ? 0.35 : 0.0;
  in.steer_angle = -clamp(heading_error, -0.5, 0.5);
  if (mode_time_ > 2.5 || (xy(self) - reverse_from_).norm() > 6.0) {
    mode_ = AiMode::kRacing;
    stuck_time_ = 0.0;
    in.gear = 1;
    in.throttle = 0.0;
    in.brake = 1.0;
  }
  return in;
}

}  // namespace apex
