// Plain, validated, immutable parameters of a whole car, one struct per subsystem. Loaded once by io/car_loader,
// SI units throughout (conversion happens at load). Behaviour lives in the subsystem files.
#pragma once
#include <string>
#include <vector>

#include "vehicle/tire_params.h"

namespace apex {

struct ChassisParams {
  double total_mass = 0.0;      ///< [kg] curb mass of the whole car, wheels included
  double cg_height = 0.0;       ///< [m] centre of gravity above the ground at static ride height
  double front_weight_fraction = 0.5;  ///< [-] static share of the weight on the front axle
  double inertia_xx = 0.0;      ///< [kg m^2] roll inertia of the sprung body about its CG
  double inertia_yy = 0.0;      ///< [kg m^2] pitch inertia
  double inertia_zz = 0.0;      ///< [kg m^2] yaw inertia
  double body_length = 0.0;     ///< [m] collision box of the body (not used for mass properties)
  double body_width = 0.0;      ///< [m]
  double body_height = 0.0;     ///< [m]
  double body_ground_clearance = 0.0;  ///< [m] underside of the collision box above the ground at ride height
};

struct AxleSuspensionParams {
  double track = 0.0;            ///< [m] distance between the wheel centres of the axle
  double spring_rate = 0.0;      ///< [N/m] wheel rate, at the wheel centre along the strut (hinge-2 axis 1)
  double damper_bump = 0.0;      ///< [N s/m] damping in compression, at the wheel
  double damper_rebound = 0.0;   ///< [N s/m] damping in extension, at the wheel
  double travel_bump = 0.0;      ///< [m] compression from static ride height to the bump stop
  double travel_rebound = 0.0;   ///< [m] extension from static ride height to the droop limit
  double bump_stop_rate = 0.0;   ///< [N/m] (informational for the limit constraint's softness)
  double anti_roll_rate = 0.0;   ///< [N m/rad] anti-roll bar, per radian of body roll
};

struct SteeringParams {
  double max_steer = 0.0;         ///< [rad] at the road wheels (inner wheel with Ackermann)
  double steering_ratio = 0.0;    ///< [-] steering-wheel angle / road-wheel angle
  double ackermann = 1.0;         ///< [-] 0 = parallel steer, 1 = full Ackermann geometry
  double max_steer_torque = 0.0;  ///< [N m] torque the steering rack can apply about each steering axis
  double mechanical_trail = 0.0;  ///< [m] caster trail: how far the contact patch sits behind the steering axis
};

enum class TorqueCurveKind { kQuadratic, kTable };

struct EngineParams {
  TorqueCurveKind curve = TorqueCurveKind::kTable;
  double quad_c0 = 0.0;             ///< [N m] quadratic curve T = c0 + c1*w + c2*w^2, w in rad/s (the report's,
  double quad_c1 = 0.0;             ///< [N m s/rad]   given per rpm in the file, converted at load)
  double quad_c2 = 0.0;             ///< [N m s^2/rad^2]
  std::vector<double> table_speed;  ///< [rad/s] ascending; full-throttle curve sample points
  std::vector<double> table_torque; ///< [N m]
  double idle_speed = 0.0;          ///< [rad/s]
  double redline_speed = 0.0;       ///< [rad/s] rev limiter cuts fuel above this
  double limiter_hysteresis = 0.0;  ///< [rad/s] fuel returns this far below the redline
  double inertia = 0.0;             ///< [kg m^2] crankshaft + flywheel + clutch
  double friction_torque = 0.0;     ///< [N m] constant part of friction/pumping (engine braking)
  double friction_per_speed = 0.0;  ///< [N m s/rad] part proportional to engine speed
  double throttle_gamma = 1.0;      ///< [-] throttle map: effective throttle = pedal^gamma
  double idle_gain = 0.0;           ///< [1/(rad/s)] idle controller: throttle added per rad/s below idle
  double stall_speed = 0.0;         ///< [rad/s] engine stalls below this (0 = never stalls)
  int cylinders = 8;                ///< [-] four-stroke: fires rpm / 60 * cylinders / 2 times a second (the
                                    ///< engine sound's fundamental)
};

struct ClutchParams {
  double max_torque = 0.0;          ///< [N m] torque capacity, fully engaged
  bool auto_launch = true;          ///< automatic launch clutch (engages with engine speed, like a centrifugal one)
  double launch_engage_start = 0.0; ///< [rad/s] auto clutch starts to bite at this engine speed
  double launch_engage_full = 0.0;  ///< [rad/s] auto clutch is fully engaged at this engine speed
};

enum class DriveLayout { kRear, kFront };
enum class DiffKind { kOpen, kLimitedSlip };

struct DrivelineParams {
  std::vector<double> gear_ratios;  ///< [-] forward gears 1..n, descending
  double reverse_ratio = 0.0;       ///< [-] positive number; the sign is applied by the gearbox
  double final_drive = 0.0;         ///< [-]
  double efficiency = 1.0;          ///< [-] gearbox + final drive, on driving torque
  double shift_time = 0.0;          ///< [s] clutch open, no gear, during a shift
  DriveLayout layout = DriveLayout::kRear;
  DiffKind diff = DiffKind::kOpen;
  double lsd_preload = 0.0;         ///< [N m] clutch-pack LSD locking torque at zero input
  double lsd_ramp = 0.0;            ///< [-] locking torque per N m of input torque
  // Automatic shifter map (the report's shift map after Short et al.): rpm thresholds vs throttle.
  std::vector<double> shift_throttle;  ///< [-] ascending throttle points 0..1
  std::vector<double> upshift_speed;   ///< [rad/s] engine speed to shift up, per throttle point
  std::vector<double> downshift_speed; ///< [rad/s] engine speed to shift down, per throttle point
  double min_time_between_shifts = 0.0;  ///< [s] shifter hold-off (anti-hunting)
};

struct BrakeParams {
  double max_torque = 0.0;        ///< [N m] total brake torque of all four wheels at full pedal
  double front_bias = 0.5;        ///< [-] share of max_torque on the front axle
  double handbrake_torque = 0.0;  ///< [N m] per rear wheel
};

/// Four-channel ABS: a brake-pressure modulator per wheel, decided from the wheel's slip ratio at a fixed control
/// period (vehicle/driver_aids.h). Slip thresholds are magnitudes of the (negative) braking slip ratio.
struct AbsParams {
  bool enabled = false;
  double release_slip = 0.0;      ///< [-] the channel dumps pressure when slip ratio < -release_slip,
  double reapply_slip = 0.0;      ///< [-] builds it when slip ratio > -reapply_slip (< release_slip), holds between
  double release_rate = 0.0;      ///< [1/s] modulator fall rate while dumping (1/rate: full to zero)
  double apply_rate = 0.0;        ///< [1/s] fast rise rate while building, up to rebuild_fraction x lock level,
  double rebuild_fraction = 1.0;  ///< [-] the lock level being the modulator when the wheel last began to lock
  double probe_rate = 0.0;        ///< [1/s] slow rise rate above that (stepped build-up) towards full pressure
  double control_period = 0.0;    ///< [s] the controller decides at multiples of this, whatever the sim step
  double min_speed = 0.0;         ///< [m/s] below this car speed the driver's brake acts directly
};

/// Traction control by engine throttle: the throttle is scaled down while the driven wheels spin beyond a target
/// slip ratio (vehicle/driver_aids.h).
struct TractionControlParams {
  bool enabled = false;
  double slip_target = 0.0;          ///< [-] driven-wheel slip ratio the controller holds the wheels at
  double slip_band = 0.0;            ///< [-] slip error at which the throttle moves at its full rate
  double cut_rate = 0.0;             ///< [1/s] throttle-factor fall rate at slip_target + slip_band and above
  double restore_rate = 0.0;         ///< [1/s] throttle-factor rise rate at slip_target - slip_band and below
  double control_period = 0.0;       ///< [s] decision period, whatever the sim step
  double min_reference_speed = 0.0;  ///< [m/s] slip = (v_roll - vx) / max(|vx|, this): sees wheelspin at rest
};

enum class DragModel { kCoefficient, kCombined };
enum class RollingModel { kLinear, kLoad };

struct AeroParams {
  DragModel drag = DragModel::kCoefficient;
  double drag_coefficient = 0.0;  ///< [-] Cd
  double frontal_area = 0.0;      ///< [m^2]
  double air_density = 1.225;     ///< [kg/m^3]
  double drag_constant = 0.0;     ///< [N s^2/m^2] the report's combined 0.5*rho*Cd*A (kCombined)
  double downforce_front = 0.0;   ///< [N s^2/m^2] downforce on the front axle = k * v^2
  double downforce_rear = 0.0;    ///< [N s^2/m^2]
};

struct ResistanceParams {
  RollingModel rolling = RollingModel::kLoad;  ///< kLoad uses each tire's Crr * Fz
  double linear_coefficient = 0.0;  ///< [N s/m] the report's F_rr = Crr * v for the whole car (kLinear)
};

struct CarParams {
  std::string name;
  std::string source_file;  ///< the file it was loaded from, for messages
  ChassisParams chassis;
  double wheelbase = 0.0;   ///< [m]
  AxleSuspensionParams front, rear;
  TireParams front_tire, rear_tire;
  SteeringParams steering;
  EngineParams engine;
  ClutchParams clutch;
  DrivelineParams driveline;
  BrakeParams brakes;
  AbsParams abs;
  TractionControlParams traction_control;
  AeroParams aero;
  ResistanceParams resistance;

  const AxleSuspensionParams& axle(int wheel) const { return wheel < 2 ? front : rear; }
  const TireParams& tire(int wheel) const { return wheel < 2 ? front_tire : rear_tire; }
  double cg_to_front_axle() const { return wheelbase * (1.0 - chassis.front_weight_fraction); }  ///< [m]
  double cg_to_rear_axle() const { return wheelbase * chassis.front_weight_fraction; }          ///< [m]
};

}  // namespace apex
