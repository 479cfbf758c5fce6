#include "sim/weight_transfer.h"

#include <cmath>

#include "core/units.h"
#include "sim/simulation.h"

namespace apex {

WheelLoadParts& WheelLoadParts::operator+=(const WheelLoadParts& o) {
  total += o.total; static_load += o.static_load; aero += o.aero; longitudinal += o.longitudinal;
  lateral += o.lateral; springs += o.springs; arb += o.arb; geometric += o.geometric;
  return *this;
}

WheelLoadParts WheelLoadParts::operator*(double s) const {
  WheelLoadParts p = *this;
  p.total *= s; p.static_load *= s; p.aero *= s; p.longitudinal *= s;
  p.lateral *= s; p.springs *= s; p.arb *= s; p.geometric *= s;
  return p;
}

WeightTransfer::WeightTransfer(const CarParams& car) : car_(car) {
  const double g = units::kStandardGravity, m = car.chassis.total_mass, f = car.chassis.front_weight_fraction;
  double mu_r = 0.0, mu = 0.0;
  for (int i = 0; i < kNumWheels; ++i) {
    static_[i] = 0.5 * m * g * (i < 2 ? f : 1.0 - f);
    mu_r += car.tire(i).mass * car.tire(i).radius;
    mu += car.tire(i).mass;
  }
  // The chassis body's CG is at cg_height (Simulation::spawn_builds); the wheels' at their radius.
  m_s_ = m - mu;
  h_s_ = car.chassis.cg_height;
  h_ = (m_s_ * h_s_ + mu_r) / m;
}

double WeightTransfer::spring_force(int i, double s) const {
  const AxleSuspensionParams& a = car_.axle(i);
  double f = a.spring_rate * s;
  if (s > a.travel_bump) f += a.bump_stop_rate * (s - a.travel_bump);
  if (s < -a.travel_rebound) f += a.bump_stop_rate * (s + a.travel_rebound);
  return f;
}

LoadParts WeightTransfer::simulated(const SimSnapshot& s) const {
  LoadParts p{};
  const double vx = s.velocity_body.x();
  for (int axle = 0; axle < 2; ++axle) {
    const int l = 2 * axle, r = l + 1;
    const double down = (axle == 0 ? car_.aero.downforce_front : car_.aero.downforce_rear) * vx * vx;
    double d[2];
    for (int k = 0; k < 2; ++k) {
      WheelLoadParts& w = p[l + k];
      w.total = s.wheels[l + k].fz;
      w.static_load = static_[l + k];
      w.aero = 0.5 * down;
      d[k] = w.total - w.static_load - w.aero;
    }
    const double lon = 0.5 * (d[0] + d[1]), lat = 0.5 * (d[0] - d[1]);
    const double spr = 0.5 * (spring_force(l, s.wheels[l].travel) - spring_force(r, s.wheels[r].travel));
    for (int k = 0; k < 2; ++k) {
      const double sign = k == 0 ? 1.0 : -1.0;
      WheelLoadParts& w = p[l + k];
      w.longitudinal = lon;
      w.lateral = sign * lat;
      w.springs = sign * spr;
      w.arb = s.wheels[l + k].arb_force;
      w.geometric = w.lateral - w.springs - w.arb;
    }
  }
  return p;
}

double WeightTransfer::wheel_roll_moment(const SimSnapshot& s) {
  const Vec3 fwd = s.chassis.orientation * Vec3::UnitX();
  double m = 0.0;
  for (const WheelSnapshot& w : s.wheels) m += w.force.mx + w.gyro_torque.dot(fwd);
  return m;
}

LoadParts WeightTransfer::closed_form(double ax, double ay, double vx, double wheel_roll_moment) const {
  LoadParts p{};
  const double g = units::kStandardGravity, m = car_.chassis.total_mass, L = car_.wheelbase;
  // Roll stiffness per axle [N m/rad]: springs and bar in parallel (the suspension), in series with the two tires'
  // radial stiffness (a rigid tire, stiffness 0 in the file, adds no compliance).
  std::array<double, 2> k_susp{}, k_axle{};
  double K = 0.0;
  for (int axle = 0; axle < 2; ++axle) {
    const AxleSuspensionParams& a = car_.axle(2 * axle);
    k_susp[axle] = 0.5 * a.spring_rate * a.track * a.track + a.anti_roll_rate;
    const double kt = 0.5 * (car_.tire(2 * axle).vertical_stiffness + car_.tire(2 * axle + 1).vertical_stiffness);
    const double k_tire = 0.5 * kt * a.track * a.track;
    k_axle[axle] = k_tire > 0.0 ? k_susp[axle] * k_tire / (k_susp[axle] + k_tire) : k_susp[axle];
    K += k_axle[axle];
  }
  // Roll moment about the contact plane: the sprung mass's d'Alembert moment plus the wheels' own (a moment about
  // +x lifts the left side, so it adds to the transfer onto the right wheels as ay > 0 does), amplified by the
  // roll-gravity couple: rolling by phi = M / K moves the sprung CG sideways by (h_s - r) phi against the contact
  // points, which sit under the wheel centres (height r) and move with the body.
  const double f = car_.chassis.front_weight_fraction;
  const double r = f * car_.tire(kFrontLeft).radius + (1.0 - f) * car_.tire(kRearLeft).radius;
  const double M = (m_s_ * h_s_ * ay + wheel_roll_moment) / (1.0 - m_s_ * g * (h_s_ - r) / K);
  for (int i = 0; i < kNumWheels; ++i) {
    const AxleSuspensionParams& a = car_.axle(i);
    const int axle = i < 2 ? 0 : 1;
    const bool left = i % 2 == 0;
    const double sign = left ? -1.0 : 1.0;  // ay > 0 (turning left) loads the right wheels
    const double roll = sign * M * k_axle[axle] / K / a.track;  // this axle's share, carried by its suspension
    WheelLoadParts& w = p[i];
    w.static_load = static_[i];
    w.aero = 0.5 * (axle == 0 ? car_.aero.downforce_front : car_.aero.downforce_rear) * vx * vx;
    w.longitudinal = (axle == 0 ? -1.0 : 1.0) * m * h_ * ax / L / 2.0;
    w.springs = roll * (0.5 * a.spring_rate * a.track * a.track) / k_susp[axle];
    w.arb = roll * a.anti_roll_rate / k_susp[axle];
    w.geometric = sign * 2.0 * car_.tire(i).mass * car_.tire(i).radius * ay / a.track;
    w.lateral = w.springs + w.arb + w.geometric;
    w.total = w.static_load + w.aero + w.longitudinal + w.lateral;
  }
  return p;
}

void WeightTransferRecorder::record(const SimSnapshot& s) {
  samples_.push_back(
      {s.time, s.accel_body.x(), s.accel_body.y(), s.velocity_body.x(), WeightTransfer::wheel_roll_moment(s),
       wt_.simulated(s)});
}

WeightTransferRecorder::Window WeightTransferRecorder::peak_window() const {
  Window w;
  if (samples_.size() < 4) return w;
  const double dt = samples_[1].t - samples_[0].t;
  const size_t n = std::max<size_t>(2, static_cast<size_t>(std::lround(0.5 / dt)));
  if (samples_.size() < n) return w;
  // Sliding sums of ax and ay; the window with the largest |mean a|.
  double sx = 0, sy = 0, best = -1;
  size_t best_end = n - 1;
  for (size_t i = 0; i < samples_.size(); ++i) {
    sx += samples_[i].ax;
    sy += samples_[i].ay;
    if (i >= n) { sx -= samples_[i - n].ax; sy -= samples_[i - n].ay; }
    if (i + 1 >= n && std::hypot(sx, sy) > best) { best = std::hypot(sx, sy); best_end = i; }
  }
  const size_t b = best_end + 1 - n;
  for (size_t i = b; i <= best_end; ++i) {
    const Sample& s = samples_[i];
    w.ax += s.ax / n; w.ay += s.ay / n; w.vx += s.vx / n; w.wheel_roll_moment += s.wheel_moment / n;
    for (int k = 0; k < kNumWheels; ++k) w.simulated[k] += s.parts[k] * (1.0 / n);
  }
  w.t0 = samples_[b].t;
  w.t1 = samples_[best_end].t;
  w.closed = wt_.closed_form(w.ax, w.ay, w.vx, w.wheel_roll_moment);
  w.ok = true;
  return w;
}

}  // namespace apex
