#include "render/snapshot_pose.h"

#include <algorithm>

namespace apex {

CarModelPlacement car_model_placement(const CarParams& car, float model_wheel_radius) {
  CarModelPlacement p;
  const double a = car.cg_to_front_axle();  // CG behind the front axle
  p.body_offset = Eigen::Vector3f(static_cast<float>(-(0.5 * car.wheelbase - a)), 0.0f,
                                  static_cast<float>(-car.chassis.cg_height));
  p.wheel_scale = static_cast<float>(car.front_tire.radius) / model_wheel_radius;
  return p;
}

void advance_spin(std::array<float, 4>& angles, const SimSnapshot& prev, const SimSnapshot& cur, float alpha,
                  float dt) {
  for (int i = 0; i < 4; ++i) {
    const double w = prev.wheels[i].spin + alpha * (cur.wheels[i].spin - prev.wheels[i].spin);
    angles[i] = static_cast<float>(std::fmod(angles[i] + w * dt, 2.0 * 3.14159265358979));
  }
}

CarPose interpolate_pose(const SimSnapshot& prev, const SimSnapshot& cur, float alpha,
                         const std::array<float, 4>& spin_angles) {
  alpha = std::clamp(alpha, 0.0f, 1.0f);
  CarPose p;
  const Vec3 pos = prev.chassis.position + alpha * (cur.chassis.position - prev.chassis.position);
  p.position = pos.cast<float>();
  p.orientation = prev.chassis.orientation.cast<float>().slerp(alpha, cur.chassis.orientation.cast<float>());
  for (int i = 0; i < 4; ++i) {
    const WheelSnapshot &a = prev.wheels[i], &b = cur.wheels[i];
    p.wheels[i].center = (a.center + alpha * (b.center - a.center)).cast<float>();
    p.wheels[i].steer = static_cast<float>(a.steer + alpha * (b.steer - a.steer));
    p.wheels[i].spin_angle = spin_angles[i];
    p.wheels[i].left = is_left(i);
  }
  p.braking = cur.inputs.brake > 0.05;
  return p;
}

CarPose ghost_pose(const GhostSample& g) {
  CarPose p;
  p.position = g.position;
  p.orientation = g.orientation.normalized();
  for (int i = 0; i < 4; ++i) {
    p.wheels[i].center = g.wheels[i].center;
    p.wheels[i].steer = g.wheels[i].steer;
    p.wheels[i].spin_angle = g.wheels[i].spin_angle;
    p.wheels[i].left = is_left(i);
  }
  return p;
}

}  // namespace apex
