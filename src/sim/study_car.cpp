#include "sim/study_car.h"

#include <algorithm>
#include <cmath>

#include "physics/bare_ode_car.h"
#include "sim/watchdog.h"

namespace apex {
namespace {

class ApexCar final : public StudyCar {
 public:
  ApexCar(const CarParams& car, const GroundMesh& ground, const SimSettings& s) : sim_(car, ground, s) {}
  uint32_t step(const DriverInputs& in) override { return sim_.step(in); }
  const SimSnapshot& snapshot() const override { return sim_.snapshot(); }
  void set_initial_speed(double v, int gear) override { sim_.set_initial_speed(v, gear); }
  double energy() const override { return sim_.body().mechanical_energy(); }
  double joint_error() const override {
    double e = 0.0;
    for (int i = 0; i < kNumWheels; ++i) e = std::max(e, sim_.body().joint_error(i));
    return e;
  }
  double penetration() const override {
    double d = 0.0;
    for (int i = 0; i < kNumWheels; ++i) d = std::max(d, sim_.body().patch(i).depth);
    return d;
  }
  double dt() const override { return sim_.dt(); }

 private:
  Simulation sim_;
};

class BareCar final : public StudyCar {
 public:
  BareCar(const CarParams& car, const GroundMesh& ground, const SimSettings& s)
      : settings_(s), car_(car), ground_min_z_(ground_lowest_z(ground)) {
    const Simulation layout(car, ground, s);  // only for the same bodies, joints and pose
    bare_ = std::make_unique<BareOdeCar>(ground, layout.chassis_build(), layout.wheel_builds(), car.front.spring_rate,
                                         car.front.damper_bump, s.solver);
    fill_chassis_snapshot(snap_, bare_->chassis(), prev_velocity_, dt());
  }
  uint32_t step(const DriverInputs& in) override {
    BareOdeControls u;
    u.steer = in.steer_angle;
    u.steer_torque = car_.steering.max_steer_torque;
    const double pedal = clamp(in.brake, 0.0, 1.0), hand = clamp(in.handbrake, 0.0, 1.0);
    for (int i = 0; i < kNumWheels; ++i) {
      const double share = is_front(i) ? car_.brakes.front_bias : 1.0 - car_.brakes.front_bias;
      double brake = 0.5 * share * car_.brakes.max_torque * pedal;
      if (!is_front(i)) brake += car_.brakes.handbrake_torque * hand;
      if (brake > 0.0) {
        u.spin_rate[i] = 0.0;
        u.spin_torque[i] = brake;
      } else if (!is_front(i) && in.throttle > 0.0) {
        u.spin_rate[i] = clamp(in.throttle, 0.0, 1.0) * kBareTopSpeed / car_.tire(i).radius;
        u.spin_torque[i] = kBareDriveTorque;
      }
    }
    const double h = dt() / settings_.substeps;
    for (int k = 0; k < settings_.substeps; ++k) bare_->step(h, u);
    fill_chassis_snapshot(snap_, bare_->chassis(), prev_velocity_, dt());
    snap_.time += dt();
    snap_.inputs = in;
    snap_.status = check_bodies(bare_->state_vector(), ground_min_z_);
    return snap_.status;
  }
  const SimSnapshot& snapshot() const override { return snap_; }
  void set_initial_speed(double v, int) override {
    bare_->set_rolling_speed(v);
    fill_chassis_snapshot(snap_, bare_->chassis(), prev_velocity_, dt());
  }
  double energy() const override { return bare_->mechanical_energy(); }
  double joint_error() const override {
    double e = 0.0;
    for (int i = 0; i < kNumWheels; ++i) e = std::max(e, bare_->joint_error(i));
    return e;
  }
  double penetration() const override {
    double d = 0.0;
    for (int i = 0; i < kNumWheels; ++i) d = std::max(d, bare_->penetration(i));
    return d;
  }
  double dt() const override { return 1.0 / settings_.rate_hz; }

 private:
  SimSettings settings_;
  CarParams car_;
  double ground_min_z_;
  std::unique_ptr<BareOdeCar> bare_;
  SimSnapshot snap_;
  Vec3 prev_velocity_{0, 0, 0};
};

}  // namespace

const char* study_car_name(StudyCarKind k) { return k == StudyCarKind::kApex ? "apex" : "bare-ode"; }

std::unique_ptr<StudyCar> make_study_car(StudyCarKind kind, const CarParams& car, const GroundMesh& ground,
                                         const SimSettings& settings) {
  if (kind == StudyCarKind::kApex) return std::make_unique<ApexCar>(car, ground, settings);
  return std::make_unique<BareCar>(car, ground, settings);
}

}  // namespace apex
