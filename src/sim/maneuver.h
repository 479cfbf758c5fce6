// Closed-loop and scripted test maneuvers (the study tools, issue 7): straight-line acceleration, braking,
// coast-down, ISO 4138 steady-state circle, ISO 7401 step steer, sine steer, ISO 3888-1 double lane change,
// lift-off in a corner, a flying lap, and timed inputs. Each runs on a Simulation built by the caller, reports its
// headline results as named numbers with units and calls an observer after every step (telemetry, analysis).
// Plain data in, plain data out: the scenario file (io/scenario_loader) fills ManeuverSpec.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "sim/lap.h"
#include "sim/simulation.h"

namespace apex {

enum class ManeuverKind {
  kInputs,              ///< timed inputs (a schedule) for a duration
  kAcceleration,        ///< full throttle from rest: 0-60 mph, 0-100 km/h, quarter mile
  kBraking,             ///< full brakes from initial_speed to rest
  kCoastDown,           ///< neutral from initial_speed to final_speed
  kSteadyStateCircle,   ///< ISO 4138 constant radius, slowly increasing speed: understeer gradient
  kStepSteer,           ///< ISO 7401 step steer at constant speed: yaw-rate response time, overshoot
  kSineSteer,           ///< sinusoidal steer at constant speed: yaw-rate gain and phase
  kDoubleLaneChange,    ///< ISO 3888-1 path at constant speed
  kLiftOff,             ///< steady on a circle, then throttle off with the steering held (ISO 9816)
  kFlyingLap,           ///< an out-lap of the ground's closed path, then the timed lap
  kTopSpeed,            ///< full throttle in the top gears: the speed where the car stops accelerating
};
const char* maneuver_name(ManeuverKind k);
/// The names maneuver_name gives, in enum order (the scenario file's `type`).
std::vector<std::string> maneuver_names();

struct ManeuverSpec {
  ManeuverKind kind = ManeuverKind::kInputs;
  double duration = 10.0;           ///< [s] kInputs: run time; kStepSteer/kSineSteer/kLiftOff: time after the event
  double initial_speed = 0.0;       ///< [m/s] braking, coast-down, and the constant-speed maneuvers
  double final_speed = 0.0;         ///< [m/s] coast-down end; steady-state circle end speed
  double distance = 402.336;        ///< [m] acceleration run length (quarter mile)
  double radius = 40.0;             ///< [m] steady-state circle, lift-off
  double speed_ramp = 0.3;          ///< [m/s^2] steady-state circle speed increase (quasi-static)
  double lateral_accel = 4.0;       ///< [m/s^2] lift-off: steady lateral acceleration before lifting
  double steer = 0.0;               ///< [rad] road-wheel: step size, sine amplitude
  double steering_wheel = 0.0;      ///< [rad] instead of steer when non-zero: steer = this / steering ratio
  int steer_line = 0;               ///< the scenario file's line giving steer or steering_wheel (0: none), for errors
  double steer_time = 0.1;          ///< [s] step steer: time for the step (ISO 7401: as fast as possible)
  double frequency = 0.5;           ///< [Hz] sine steer
  std::vector<double> frequencies;  ///< [Hz] sine steer frequency response: each in turn (overrides frequency)
  double cycles = 3.0;              ///< [-] sine steer
  double lane_offset = 3.5;         ///< [m] double lane change lateral offset
  bool left = true;                 ///< circle and steps turn left (positive steer)
  std::function<DriverInputs(double)> inputs;  ///< kInputs: inputs at time t [s] since the start (io/inputs_loader)
  LapSettings lap;                  ///< kFlyingLap
};

struct Metric {
  std::string name;   ///< e.g. "0-100 km/h"
  double value = 0.0; ///< in `unit`
  std::string unit;   ///< e.g. "s", "m", "g", "deg/g"
};

struct ManeuverResult {
  bool ok = false;
  std::string message;           ///< why not
  std::vector<Metric> metrics;   ///< headline results, in print order
  /// ISO 4138 understeer curve: (lateral accel [m/s^2], road-wheel steer [rad]) samples (steady-state circle).
  std::vector<std::pair<double, double>> understeer_curve;
  double value(const std::string& name) const;  ///< metric by name; NaN if absent
};

using StepObserver = std::function<void(const SimSnapshot&)>;
/// Returns true to stop the run early (e.g. Ctrl-C); checked before every step.
using StopRequest = std::function<bool()>;

/// Where the maneuver wants to start on a built-in ground, and which ground it uses when the scenario names none:
/// dragstrip for the straight-line ones, flat for the handling ones (spawned at x = -400 m so that the car stays
/// on the 1 km pad), "" for the flying lap (the caller's track).
std::string default_ground_for(ManeuverKind k);
/// Adjusts a built-in ground's spawn for the maneuver (see default_ground_for).
void place_for_maneuver(ManeuverKind k, GroundMesh& g);

/// Throws InputError (key maneuver.steer_deg, ...) for a maneuver the car cannot drive as asked: a step or sine
/// steer beyond its steering lock. run_maneuver calls it; callers with a file to name call it first.
void check_maneuver(const CarParams& car, const ManeuverSpec& spec);

/// Runs the maneuver on `sim` (built at rest at the ground's spawn). The observer sees every step.
ManeuverResult run_maneuver(Simulation& sim, const ManeuverSpec& spec, const StepObserver& observe = {},
                            const StopRequest& stop = {});

/// The ISO 3888-1 double lane change centre line: x from 0 (start of the entry lane) along +x, offset to +y.
std::vector<Vec2> double_lane_change_path(double offset, double x0, double y0);
/// A closed circle of radius r through (x0, y0) tangent to +x, turning left (centre (x0, y0 + r)) or right.
std::vector<Vec2> circle_path(double r, double x0, double y0, bool left);
/// The forward gear that puts the engine near the middle of its range at road speed v [m/s].
int cruise_gear(const CarParams& car, double v);
/// The lowest forward gear that reaches v [m/s] below 95 % of the redline (the top gear if none does).
int lowest_gear_to(const CarParams& car, double v);

}  // namespace apex
