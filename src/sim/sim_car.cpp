#include "sim/sim_car.h"

#include <cmath>
#include <string>
#include <type_traits>

#include "core/units.h"
#include "sim/force_feedback.h"
#include "sim/state_hash.h"
#include "sim/watchdog.h"
#include "vehicle/aero.h"
#include "vehicle/steering.h"
#include "vehicle/suspension.h"

namespace apex {
namespace {

constexpr double g0 = units::kStandardGravity;

// Static load [N] on one wheel from the CG position.
double static_wheel_load(const CarParams& c, int i) {
  const double f = c.chassis.front_weight_fraction;
  return 0.5 * c.chassis.total_mass * g0 * (is_front(i) ? f : 1.0 - f);
}

// Wheel centre position in the vehicle frame at static ride height.
Vec3 wheel_design_position(const CarParams& c, int i, double static_radius) {
  const double x = is_front(i) ? c.cg_to_front_axle() : -c.cg_to_rear_axle();
  const double y = (is_left(i) ? 0.5 : -0.5) * c.axle(i).track;
  return {x, y, static_radius - c.chassis.cg_height};
}

}  // namespace

SimCar::SimCar(const CarParams& car, const SpawnPose& pose, const GroundMesh& ground, const GroundIndex& index,
               PhysicsWorld& physics, double dt)
    : car_(car), ground_(&ground), index_(&index), dt_(dt) {
  for (int i = 0; i < kNumWheels; ++i) {
    tire_model_[i] = make_tire_model(car_.tire(i));
    sprung_corner_mass_[i] = static_wheel_load(car_, i) / g0 - car_.tire(i).mass;
    sag_[i] = sprung_corner_mass_[i] * g0 / car_.axle(i).spring_rate;
  }
  last_valid_ = spawn_ = pose;
  spawn_builds(last_valid_, chassis_build_, wheel_build_);
  body_ = &physics.car(physics.add_car(chassis_build_, wheel_build_));
  // Contacts: the tires' radial springs as the softness of their ground contacts.
  std::array<TireContact, kNumWheels> tc;
  for (int i = 0; i < kNumWheels; ++i) tc[i] = {car_.tire(i).vertical_stiffness, car_.tire(i).vertical_damping};
  body_->set_tire_contact(tc);
  drive_.engine.speed = car_.engine.idle_speed;
  drive_.gearbox.gear = kGearNeutral;
  update_snapshot(DriverInputs{}, dt_);
  prev_velocity_ = snap_.chassis.velocity;
}

SimCar::~SimCar() = default;

void SimCar::spawn_builds(const SpawnPose& pose, ChassisBuild& cb, std::array<WheelBuild, kNumWheels>& wb) const {
  // Spawn frame: on the ground below the spawn point (or just above it), heading along `pose.heading` projected
  // onto the ground plane there, body z along the ground's normal.
  const Vec3& sp = pose.position;
  const auto hit = index_->below(sp.x(), sp.y(), sp.z() + 2.0);
  const Vec3 n = hit ? hit->normal : Vec3::UnitZ();
  Vec3 origin(sp.x(), sp.y(), hit ? hit->z : sp.z());
  if (pose.at_height && sp.z() > origin.z()) origin.z() = sp.z();  // asked to start in the air: it drops
  const Vec3 heading(std::cos(pose.heading), std::sin(pose.heading), 0);
  const Vec3 fwd = (heading - n * n.dot(heading)).normalized();
  Eigen::Matrix3d R;
  R.col(0) = fwd;
  R.col(1) = n.cross(fwd);
  R.col(2) = n;
  const Quat q = Quat(R) * Quat(Eigen::AngleAxisd(pose.roll, Vec3::UnitX()));
  // Uneven ground under the footprint: lift the car so that no tire starts below the ground, plus 2 cm; it then
  // drops onto its wheels.
  double lift = 0.0;
  for (int i = 0; i < kNumWheels; ++i) {
    const Vec3 p = wheel_design_position(car_, i, car_.tire(i).radius);
    const Vec3 under = origin + q * Vec3(p.x(), p.y(), 0.0);
    const auto h = index_->below(under.x(), under.y(), under.z() + 1.0);
    if (h) lift = std::max(lift, (h->z - under.z()) / std::max(n.z(), 0.1));
  }
  if (lift > 1e-4) origin += (lift + 0.02) * n;  // on a plane the car is built exactly on its wheels
  // The joints are built at static ride height: the hinge-2 spring's zero is the static position and the static
  // load k * sag is an explicit preload (see substep). ODE applies the joint's lateral and longitudinal forces to
  // the chassis at the chassis-side anchor, which sits `travel` away from the wheel centre; with the zero at the
  // unloaded position that offset was the whole sag (0.11 m on the C5) and added a spurious pitch couple of
  // 0.11 m x Fx, 25 % too much longitudinal load transfer. Measured from static ride it is only the dynamic travel.
  double wheel_mass = 0.0;
  for (int i = 0; i < kNumWheels; ++i) wheel_mass += car_.tire(i).mass;
  cb = ChassisBuild{};
  cb.mass = car_.chassis.total_mass - wheel_mass;
  cb.inertia = {car_.chassis.inertia_xx, car_.chassis.inertia_yy, car_.chassis.inertia_zz};
  cb.orientation = q;
  cb.position = origin + q * Vec3(0, 0, car_.chassis.cg_height);
  cb.box_size = {car_.chassis.body_length, car_.chassis.body_width, car_.chassis.body_height};
  cb.box_offset = {0, 0, car_.chassis.body_ground_clearance + 0.5 * car_.chassis.body_height - car_.chassis.cg_height};
  for (int i = 0; i < kNumWheels; ++i) {
    const TireParams& t = car_.tire(i);
    const Vec3 p = wheel_design_position(car_, i, t.radius);
    wb[i] = WheelBuild{};
    wb[i].position = origin + q * Vec3(p.x(), p.y(), p.z() + car_.chassis.cg_height);
    wb[i].radius = t.radius;
    wb[i].width = t.width;
    wb[i].mass = t.mass;
    wb[i].spin_inertia = t.spin_inertia;
    wb[i].steerable = is_front(i);
    wb[i].max_steer = car_.steering.max_steer * 1.5;  // stops beyond the rack's range (Ackermann inner wheel)
  }
}

void SimCar::reset(const SpawnPose& pose) {
  ChassisBuild cb;
  std::array<WheelBuild, kNumWheels> wb;
  spawn_builds(pose, cb, wb);
  body_->place(cb, wb);
  drive_ = DrivelineState{};
  drive_.engine.speed = car_.engine.idle_speed;
  drive_.gearbox.gear = kGearNeutral;
  tire_state_ = {};
  abs_ = AbsState{};
  tc_ = TractionControlState{};
  last_valid_ = SpawnPose{pose.position, pose.heading};  // a reset from here stands the car on its wheels
  ++placements_;
  update_snapshot(DriverInputs{}, dt_);
  prev_velocity_ = snap_.chassis.velocity;
}

void SimCar::set_initial_speed(double v, int gear) {
  ++placements_;
  std::array<double, kNumWheels> r{};
  for (int i = 0; i < kNumWheels; ++i) {
    r[i] = car_.tire(i).radius;
    drive_.wheel_speed[i] = v / r[i];
  }
  body_->set_rolling_speed(v, r);
  if (gear != kGearNeutral && gear != kGearKeep) {
    drive_.gearbox = GearboxState{};
    drive_.gearbox.gear = gear;
    drive_.gearbox.target = gear;
    const int d = car_.driveline.layout == DriveLayout::kRear ? kRearLeft : kFrontLeft;
    const double w = std::fabs(gearbox_ratio(car_.driveline, drive_.gearbox) * drive_.wheel_speed[d]);
    drive_.engine.speed = std::max(w, car_.engine.idle_speed);
    drive_.clutch.closed = true;
    drive_.clutch.locked = true;
    drive_.clutch.engagement = 1.0;
  }
  update_snapshot(snap_.inputs, dt_);
  prev_velocity_ = snap_.chassis.velocity;
}

uint32_t SimCar::finish_step(const DriverInputs& in, double dt, double time, double ground_min_z) {
  update_snapshot(in, dt);
  snap_.time = time;
  snap_.status = check_state(*body_, snap_, ground_min_z);
  // The last place all four tires touched the ground, for a reset after the car leaves the mesh.
  bool grounded = snap_.status == kStepOk;
  Vec3 contact_mean(0, 0, 0);
  for (int i = 0; i < kNumWheels; ++i) {
    grounded = grounded && snap_.wheels[i].contact;
    contact_mean += 0.25 * body_->patch(i).point;
  }
  if (grounded) last_valid_ = SpawnPose{contact_mean, snap_.yaw};
  return snap_.status;
}

// The car's part of a substep, after the world's collide (the contacts, with the tires' radial springs as their
// softness) and before its rigid-body step: steering and brakes -> tire kinematics -> driver aids -> driveline
// (implicit wheel spin with the tire) -> tire forces at the patches -> suspension, anti-roll bars, aero -> actuators.
void SimCar::apply_forces(const DriverInputs& in, double h) {
  PhysicsCar& W = *body_;
  const BodyKinematics ch = W.chassis();
  const Vec3 ch_up = ch.orientation * Vec3::UnitZ();

  // Steering (rack + Ackermann) and brakes.
  const double mean_steer = steer_command(car_.steering, in);
  const auto steer = wheel_steer_angles(car_.steering, car_.wheelbase, car_.front.track, mean_steer);
  std::array<double, kNumWheels> brake{}, handbrake{};
  const double pedal = clamp(in.brake, 0.0, 1.0);
  for (int i = 0; i < kNumWheels; ++i) {
    const double share = is_front(i) ? car_.brakes.front_bias : 1.0 - car_.brakes.front_bias;
    brake[i] = 0.5 * share * car_.brakes.max_torque * pedal;
    if (!is_front(i)) handbrake[i] = car_.brakes.handbrake_torque * clamp(in.handbrake, 0.0, 1.0);
  }

  // Tire kinematics in the patch frame: x = spin axis x normal (heading on the ground), y = normal x x.
  std::array<WheelKinematics, kNumWheels> wk;
  std::array<PatchKinematics, kNumWheels> pk;
  std::array<Vec3, kNumWheels> tx, ty;
  std::array<double, kNumWheels> pitch_spin{};
  std::array<WheelSpinInput, kNumWheels> spin_in;
  std::array<PatchFx, kNumWheels> patch_fx;  // each tire's Fx at trial spins, prepared once for the step
  for (int i = 0; i < kNumWheels; ++i) {
    wk[i] = W.wheel(i);
    const ContactPatch& cp = W.patch(i);
    const Vec3 n = cp.contacts > 0 ? cp.normal : ch_up;
    tx[i] = wk[i].spin_axis.cross(n).normalized();
    ty[i] = n.cross(tx[i]);
    const TireParams& tp = car_.tire(i);
    const Surface& surf = ground_->surfaces[std::min<size_t>(cp.surface, ground_->surfaces.size() - 1)];
    PatchKinematics& k = pk[i];
    k.fz = cp.contacts > 0 ? cp.normal_force : 0.0;
    k.vx = wk[i].body.velocity.dot(tx[i]);
    k.vy = wk[i].body.velocity.dot(ty[i]);
    // Outward camber: a left wheel whose axle tilts up at its left end leans its top to the right (inward).
    const double lean = std::asin(clamp(wk[i].spin_axis.dot(n), -1.0, 1.0));
    k.camber = is_left(i) ? -lean : lean;
    k.mirrored = !is_left(i);
    k.surface_friction = surf.friction;
    k.corner_mass = k.fz / g0;
    k.dt = h;
    set_relaxation(*tire_model_[i], tire_state_[i], k);
    // The tire sees the absolute spin: the driveline's relative spin plus the chassis rotation about the axle.
    pitch_spin[i] = ch.angular_velocity.dot(wk[i].spin_axis);
    WheelSpinInput& s = spin_in[i];
    s.inertia = tp.spin_inertia;
    s.radius = tp.radius;
    // Rolling resistance: the tire model's moment (Crr Fz R for '89, the .tir's speed-dependent My for MF).
    const double rr = car_.resistance.rolling == RollingModel::kLoad
                          ? surf.rolling_resistance * tire_model_[i]->rolling_resistance_moment(k.fz, k.vx, k.camber)
                          : 0.0;
    s.friction_torque = rr;  // + the brakes, after the ABS below
    s.viscous = car_.resistance.rolling == RollingModel::kLinear
                    ? 0.25 * car_.resistance.linear_coefficient * tp.radius * tp.radius
                    : 0.0;
    patch_fx[i] = PatchFx(*tire_model_[i], tire_state_[i], k);
    s.fx = [f = &patch_fx[i], ps = pitch_spin[i]](double w, double* slope) { return (*f)(w + ps, slope); };
  }

  // Driver aids (vehicle/driver_aids.h) on the kinematic slip at the start of the substep (wheel speed against the
  // true ground speed; the ABS's floor is its own minimum speed, below which it stands aside anyway): ABS scales
  // each wheel's pedal brake torque (the handbrake bypasses it, as in the car), traction control the throttle the
  // driveline sees. The snapshot keeps the driver's own inputs.
  AbsInputs abs_in;
  abs_in.speed = std::fabs(ch.velocity.dot(ch.orientation * Vec3::UnitX()));
  abs_in.pedal = pedal > 0.0;
  double drive_slip = -1e300;
  const double drive_sign = drive_.gearbox.gear < 0 ? -1.0 : 1.0;  // wheelspin in reverse is negative slip
  for (int i = 0; i < kNumWheels; ++i) {
    const double v_roll = (drive_.wheel_speed[i] + pitch_spin[i]) * car_.tire(i).radius;
    abs_in.slip[i] = aid_slip_ratio(v_roll, pk[i].vx, std::max(car_.abs.min_speed, 0.1));
    if (is_driven(car_.driveline.layout, i)) {
      const double tc_slip = aid_slip_ratio(v_roll, pk[i].vx, car_.traction_control.min_reference_speed);
      drive_slip = std::max(drive_slip, drive_sign * tc_slip);
    }
  }
  const std::array<double, kNumWheels> modulator = abs_step(car_.abs, abs_, abs_in, h);
  for (int i = 0; i < kNumWheels; ++i) {
    brake[i] = brake[i] * modulator[i] + handbrake[i];
    spin_in[i].friction_torque += brake[i];
  }
  DriverInputs aided = in;
  if (car_.traction_control.enabled) {
    aided.throttle *= traction_control_step(car_.traction_control, tc_, drive_slip, in.throttle > 0.0, h);
  }

  driveline_step(car_, drive_, aided, spin_in, h);

  // Tire forces at the final spin, applied at the contact patch; commit the tire states.
  for (int i = 0; i < kNumWheels; ++i) {
    const ContactPatch& cp = W.patch(i);
    WheelSnapshot& ws = snap_.wheels[i];
    const TireOutput out = tire_patch_forces(*tire_model_[i], tire_state_[i], pk[i], drive_.wheel_speed[i] + pitch_spin[i]);
    tire_state_[i] = out.next;
    if (cp.contacts > 0 && pk[i].fz > 0.0) {
      W.add_wheel_force(i, out.f.fx * tx[i] + out.f.fy * ty[i], cp.point);
      W.add_wheel_torque(i, out.f.mz * cp.normal + out.f.mx * tx[i]);
    }
    // Gyroscopic moment of the spinning wheel. The ODE wheel bodies do not spin (the driveline integrates the
    // spin), so the precession torque of the spin's angular momentum L = I w a is applied here: turning the axle
    // a at the wheel body's rate Omega takes dL/dt = Omega x L from the car, whose reaction L x Omega acts on the
    // wheel (in a turn it rolls the car outward; about 26 N m a wheel at 130 km/h and 0.2 rad/s).
    const Vec3 L = car_.tire(i).spin_inertia * (drive_.wheel_speed[i] + pitch_spin[i]) * wk[i].spin_axis;
    ws.gyro_torque = L.cross(wk[i].body.angular_velocity);
    W.add_wheel_torque(i, ws.gyro_torque);
    ws.fz = pk[i].fz;
    ws.force = out.f;
    ws.slip_ratio = out.slip_ratio;
    ws.slip_angle = out.slip_angle;
    ws.camber = pk[i].camber;
    ws.tire_blend = out.blend;
    ws.brake_torque = brake[i];
    ws.drive_torque = drive_.drive_torque[i];
    ws.surface = cp.surface;
    ws.contact = cp.contacts > 0;
    ws.on_road = ws.contact && ground_->surfaces[std::min<size_t>(cp.surface, ground_->surfaces.size() - 1)].kind ==
                                   SurfaceKind::kRoad;
    ws.barrier = cp.barrier;
  }
  snap_.chassis_ground_contacts = W.chassis_ground_contacts();
  snap_.wall_contact = W.chassis_barrier_contact();
  for (const WheelSnapshot& w : snap_.wheels) snap_.wall_contact = snap_.wall_contact || w.barrier;

  // Suspension: spring exact, damper matched to the step, bump/rebound by the direction of travel. The spring force
  // k (sag + s) is split into the implicit ERP/CFM part k s (s = travel from static ride height, the joint's zero)
  // and the constant static preload k sag, added explicitly. Past a travel limit the bump-stop rate joins the
  // implicit spring and its offset joins the explicit part.
  for (int i = 0; i < kNumWheels; ++i) {
    const AxleSuspensionParams& a = car_.axle(i);
    const double s = wk[i].travel;
    double k = a.spring_rate;
    double c = wk[i].travel_rate > 0.0 ? a.damper_bump : a.damper_rebound;
    const double s_bump = a.travel_bump, s_droop = -a.travel_rebound;
    double preload = a.spring_rate * sag_[i];  // explicit force along the strut, positive pushes the wheel down
    if (s > s_bump) { k += a.bump_stop_rate; preload -= a.bump_stop_rate * s_bump; }
    else if (s < s_droop) { k += a.bump_stop_rate; preload -= a.bump_stop_rate * s_droop; }
    const double cm = step_matched_damping(sprung_corner_mass_[i], k, c, h);
    const SoftConstraint sc = soft_constraint(k, cm, h);
    W.set_suspension(i, sc.erp, sc.cfm);
    W.add_strut_force(i, preload);
  }
  // Anti-roll bars: torque k_arb * (s_l - s_r) / t about the roll axis, as opposite forces at the two wheels.
  for (int axle = 0; axle < 2; ++axle) {
    const int l = 2 * axle, r = l + 1;
    const AxleSuspensionParams& a = axle == 0 ? car_.front : car_.rear;
    const double f = a.anti_roll_rate * (wk[l].travel - wk[r].travel) / (a.track * a.track);
    W.add_strut_force(l, f);
    W.add_strut_force(r, -f);
    snap_.wheels[l].arb_force = f;
    snap_.wheels[r].arb_force = -f;
  }
  // Aerodynamics at the CG (drag along the air velocity), downforce at the axles.
  const double kd = drag_constant(car_.aero);
  const double v = ch.velocity.norm();
  if (v > 1e-6) W.add_chassis_force(-kd * v * ch.velocity, ch.position);
  const Vec3 fwd = ch.orientation * Vec3::UnitX();
  const double vx = ch.velocity.dot(fwd);
  if (car_.aero.downforce_front > 0.0 || car_.aero.downforce_rear > 0.0) {
    W.add_chassis_force(-car_.aero.downforce_front * vx * vx * ch_up, ch.position + car_.cg_to_front_axle() * fwd);
    W.add_chassis_force(-car_.aero.downforce_rear * vx * vx * ch_up, ch.position - car_.cg_to_rear_axle() * fwd);
  }

  // Actuators: the steering rack (the rear wheels held straight). The wheel bodies do not spin (PhysicsCar).
  for (int i = 0; i < kNumWheels; ++i)
    W.set_steer_target(i, steer[i], is_front(i) ? car_.steering.max_steer_torque : 1e5, h);
}

void fill_chassis_snapshot(SimSnapshot& snap, const BodyKinematics& chassis, Vec3& prev_velocity, double dt) {
  snap.chassis = chassis;
  const Mat3 R = snap.chassis.orientation.toRotationMatrix();
  snap.velocity_body = R.transpose() * snap.chassis.velocity;
  snap.accel_body = R.transpose() * ((snap.chassis.velocity - prev_velocity) / dt);
  prev_velocity = snap.chassis.velocity;
  snap.angular_velocity_body = R.transpose() * snap.chassis.angular_velocity;
  snap.yaw = std::atan2(R(1, 0), R(0, 0));
  snap.pitch = std::asin(clamp(-R(2, 0), -1.0, 1.0));
  snap.roll = std::atan2(R(2, 1), R(2, 2));
  snap.speed = snap.chassis.velocity.norm();
}

void SimCar::update_snapshot(const DriverInputs& in, double dt) {
  const PhysicsCar& W = *body_;
  fill_chassis_snapshot(snap_, W.chassis(), prev_velocity_, dt);
  for (int i = 0; i < kNumWheels; ++i) {
    const WheelKinematics w = W.wheel(i);
    WheelSnapshot& ws = snap_.wheels[i];
    ws.center = w.body.position;
    ws.steer = w.steer_angle;
    ws.spin = drive_.wheel_speed[i];
    ws.travel = w.travel;
    ws.abs_active = abs_.channel[i].active;
  }
  snap_.tc_active = tc_.active;
  snap_.tc_throttle_factor = tc_.throttle_factor;
  snap_.steer_axis_torque = {W.steer_axis_torque(kFrontLeft), W.steer_axis_torque(kFrontRight)};
  snap_.steering_wheel_torque = kingpin_torque(snap_.wheels[kFrontLeft].force, snap_.wheels[kFrontRight].force,
                                               car_.steering.mechanical_trail) /
                                car_.steering.steering_ratio;
  snap_.engine_speed = drive_.engine.speed;
  snap_.engine_torque = drive_.engine_torque;
  snap_.engine_throttle = drive_.engine.throttle;
  snap_.gear = drive_.gearbox.gear;
  snap_.clutch_engagement = drive_.clutch.engagement;
  snap_.clutch_torque = drive_.clutch_torque;
  snap_.clutch_locked = drive_.clutch.locked;
  snap_.inputs = in;
}

SimCarState SimCar::save_state() const {
  SimCarState s;
  s.body = body_->save_state();
  s.tire = tire_state_;
  s.drive = drive_;
  s.abs = abs_;
  s.tc = tc_;
  s.prev_velocity = {prev_velocity_.x(), prev_velocity_.y(), prev_velocity_.z()};
  s.last_valid = last_valid_;
  return s;
}

void SimCar::restore_state(const SimCarState& s) {
  body_->restore_state(s.body);
  tire_state_ = s.tire;
  drive_ = s.drive;
  abs_ = s.abs;
  tc_ = s.tc;
  last_valid_ = s.last_valid;
  const double t = snap_.time;
  const uint32_t status = snap_.status;
  snap_ = SimSnapshot{};
  snap_.time = t;
  snap_.status = status;
  update_snapshot(DriverInputs{}, dt_);
  prev_velocity_ = Vec3(s.prev_velocity[0], s.prev_velocity[1], s.prev_velocity[2]);
  ++placements_;
}

uint64_t SimCar::state_hash() const {
  // Every field a replay saves and restores (car_state.h's one list), so that a state the hash calls equal is one
  // a keyframe would also call equal: clutch, gearbox timers and the limiter included.
  SimCarState s = save_state();
  StateHasher h;
  visit_fields(s, [&h](const std::string&, auto& v) {
    using T = std::remove_reference_t<decltype(v)>;
    if constexpr (std::is_same_v<T, double>) h.add(v);
    else h.add_word(static_cast<uint64_t>(v));
  });
  return h.value();
}

}  // namespace apex
