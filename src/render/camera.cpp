#include "render/camera.h"

#include <algorithm>
#include <cmath>

namespace apex {

Eigen::Matrix4f look_at(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up) {
  const Eigen::Vector3f f = (target - eye).normalized();
  Eigen::Vector3f s = f.cross(up);
  if (s.squaredNorm() < 1e-10f) s = f.cross(Eigen::Vector3f(0, 1, 0));
  s.normalize();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4f perspective(float fov_y_deg, float aspect, float n, float f) {
  const float t = 1.0f / std::tan(0.5f * fov_y_deg * 3.14159265f / 180.0f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (f + n) / (n - f);
  m(2, 3) = 2 * f * n / (n - f);
  m(3, 2) = -1;
  return m;
}

Eigen::Matrix4f orthographic(float hw, float hh, float n, float f) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m(0, 0) = 1 / hw;
  m(1, 1) = 1 / hh;
  m(2, 2) = -2 / (f - n);
  m(2, 3) = -(f + n) / (f - n);
  return m;
}

CameraPose mirror_camera(const Eigen::Vector3f& cg, const Eigen::Quaternionf& q, float fov_deg) {
  CameraPose p;
  p.eye = cg + q * Eigen::Vector3f(-0.4f, 0.0f, 0.7f);
  p.target = p.eye + q * Eigen::Vector3f(-1.0f, 0.0f, -0.035f);
  p.up = q * Eigen::Vector3f::UnitZ();
  p.fov_deg = fov_deg;
  return p;
}

TracksideCameras::TracksideCameras(const std::vector<Eigen::Vector3f>& line, float spacing, float offset,
                                   float height, const GroundHeight& ground) {
  if (line.size() < 3) return;
  float along = 0.5f * spacing;  // the first half a spacing in: not on the start line itself
  for (size_t i = 1; i + 1 < line.size(); ++i) {
    along -= (line[i] - line[i - 1]).head<2>().norm();
    if (along > 0.0f) continue;
    along += spacing;
    // The bend's side from the turn of the line here: a left-hand bend puts the camera on the right (outside).
    const Eigen::Vector2f a = (line[i] - line[i - 1]).head<2>(), b = (line[i + 1] - line[i]).head<2>();
    const float turn = a.x() * b.y() - a.y() * b.x();
    const Eigen::Vector2f dir = (a + b).normalized();
    const Eigen::Vector2f left(-dir.y(), dir.x());
    const float side = turn > 1e-3f * a.norm() * b.norm() ? -1.0f : 1.0f;
    Eigen::Vector3f p = line[i];
    p.head<2>() += side * offset * left;
    if (ground) {
      const float g = ground(p.x(), p.y(), p.z() + height + 100.0f);
      if (g > p.z()) p.z() = g;  // NaN (no ground) compares false: the line's height stays
    }
    p.z() += height;
    positions_.push_back(p);
  }
}

float TracksideCameras::zoom_fov(float distance) {
  const float fov = 2.0f * std::atan(0.5f * kFramedHeight / std::max(distance, 0.1f)) * 57.29578f;
  return std::clamp(fov, kMinFov, kMaxFov);
}

float TracksideCameras::score(int i, const Eigen::Vector3f& car, const Eigen::Vector3f& velocity) const {
  const Eigen::Vector3f d = positions_[static_cast<size_t>(i)] - car;
  const bool ahead = d.head<2>().dot(velocity.head<2>()) >= 0.0f;
  return d.norm() * (ahead ? 1.0f : 1.5f);
}

CameraPose TracksideCameras::view(const Eigen::Vector3f& car, const Eigen::Vector3f& velocity) {
  CameraPose p;
  if (positions_.empty()) return p;
  int best = 0;
  for (int i = 1; i < static_cast<int>(positions_.size()); ++i)
    if (score(i, car, velocity) < score(best, car, velocity)) best = i;
  if (live_ < 0 || live_ >= static_cast<int>(positions_.size()) ||
      score(best, car, velocity) < 0.8f * score(live_, car, velocity))
    live_ = best;
  p.eye = positions_[static_cast<size_t>(live_)];
  p.target = car + Eigen::Vector3f(0, 0, 0.3f);
  p.fov_deg = zoom_fov((p.target - p.eye).norm());
  return p;
}

const char* CameraRig::mode_name() const {
  switch (mode_) {
    case Mode::kChase: return "chase";
    case Mode::kBumper: return "bumper";
    case Mode::kOrbit: return "orbit";
    case Mode::kTrackside: return "trackside";
    default: return "free";
  }
}

void CameraRig::cycle() {
  Mode next = static_cast<Mode>((static_cast<int>(mode_) + 1) % static_cast<int>(Mode::kCount));
  if (next == Mode::kTrackside && (!trackside_ || trackside_->empty())) next = Mode::kChase;
  set_mode(next);
}

void CameraRig::set_mode(Mode m) {
  if (m == Mode::kFree && mode_ != Mode::kFree) {
    // Start the free camera where the current one is, looking the same way.
    free_pos_ = last_.eye;
    const Eigen::Vector3f d = (last_.target - last_.eye).normalized();
    free_yaw_ = std::atan2(d.y(), d.x());
    free_pitch_ = std::asin(std::clamp(d.z(), -1.0f, 1.0f));
  }
  mode_ = m;
}

void CameraRig::snap(const CameraSubject& s) {
  const Eigen::Vector3f fwd = s.orientation * Eigen::Vector3f::UnitX();
  const Eigen::Vector3f flat = Eigen::Vector3f(fwd.x(), fwd.y(), 0).normalized();
  // Exactly where the spring rests, moving with the subject: no swing-in (and no motion blur) on the first frame.
  chase_eye_ = s.position - 6.5f * flat + Eigen::Vector3f(0, 0, 2.0f);
  chase_vel_ = s.velocity;
  look_ = s.position + Eigen::Vector3f(0, 0, 0.6f) + 2.0f * flat;
  initialised_ = true;
}

CameraPose CameraRig::update(float dt, const CameraSubject& s, const CameraControls& c) {
  if (!initialised_) snap(s);
  dt = std::clamp(dt, 0.0f, 0.1f);
  const Eigen::Vector3f up(0, 0, 1);
  const Eigen::Vector3f fwd = s.orientation * Eigen::Vector3f::UnitX();
  Eigen::Vector3f flat(fwd.x(), fwd.y(), 0);
  flat = flat.squaredNorm() > 1e-6f ? flat.normalized() : Eigen::Vector3f::UnitX();
  CameraPose p;
  switch (mode_) {
    case Mode::kChase: {
      // Critically damped spring (omega = 5 rad/s) towards 6.5 m behind and 2 m above, with the car's velocity
      // fed forward so the lag does not grow with speed.
      const Eigen::Vector3f want = s.position - 6.5f * flat + 2.0f * up;
      const float w = 5.0f;
      const Eigen::Vector3f acc = w * w * (want - chase_eye_) - 2.0f * w * (chase_vel_ - s.velocity);
      chase_vel_ += acc * dt;
      chase_eye_ += chase_vel_ * dt;
      // In a spin the wanted point swings round faster than the spring follows and would cut across the car:
      // keep at least 4.5 m away horizontally, on the side the camera is on.
      Eigen::Vector2f off = (chase_eye_ - s.position).head<2>();
      const float d = off.norm();
      constexpr float kMinDistance = 4.5f;
      if (d < kMinDistance) {
        off = d > 1e-3f ? Eigen::Vector2f(off / d) : Eigen::Vector2f(-flat.head<2>());
        chase_eye_.head<2>() = s.position.head<2>() + kMinDistance * off;
      }
      look_ += (s.position + 0.6f * up + 2.0f * flat - look_) * std::min(1.0f, 12.0f * dt);
      p.eye = chase_eye_;
      p.target = look_;
      break;
    }
    case Mode::kBumper:
      p.eye = s.position + s.orientation * Eigen::Vector3f(1.9f, 0, 0.15f);
      p.target = p.eye + fwd;
      p.up = s.orientation * Eigen::Vector3f::UnitZ();
      break;
    case Mode::kTrackside:
      if (trackside_ && !trackside_->empty()) {
        p = trackside_->view(s.position, s.velocity);
        break;
      }
      [[fallthrough]];
    case Mode::kOrbit: {
      orbit_angle_ += 0.25f * dt + c.yaw_delta;
      p.eye = s.position + Eigen::Vector3f(7.5f * std::cos(orbit_angle_), 7.5f * std::sin(orbit_angle_), 2.2f);
      p.target = s.position + 0.3f * up;
      break;
    }
    default: {
      free_yaw_ -= c.yaw_delta;
      free_pitch_ = std::clamp(free_pitch_ - c.pitch_delta, -1.5f, 1.5f);
      const Eigen::Vector3f d(std::cos(free_pitch_) * std::cos(free_yaw_), std::cos(free_pitch_) * std::sin(free_yaw_),
                              std::sin(free_pitch_));
      const Eigen::Vector3f r = d.cross(up).normalized();
      const float v = c.fast ? 40.0f : 10.0f;
      free_pos_ += (c.forward * d + c.right * r + c.up * up) * v * dt;
      p.eye = free_pos_;
      p.target = free_pos_ + d;
    }
  }
  last_ = p;
  return p;
}

}  // namespace apex
