// ABS and traction control as slip controllers: a controller decides at fixed control instants (k *
// control_period of its own clock, whatever the sim step) and sets an actuator phase; between instants the
// actuator moves at its physical rate (hydraulic modulator: dump and build rates; throttle: cut and restore
// rates). Stepping a controller over h [s] integrates that piecewise exactly and returns the actuator's mean over
// the interval, so the brake or drive impulse of a step does not depend on the step, only the sampling does: the
// sim supplies one slip sample per step, and an instant that finds no new sample since the previous instant (a
// step longer than the control period) holds the actuator rather than act twice on the same information. With
// steps up to the control period (100 Hz and faster for 10 ms) every instant has its own sample.
//
// The slip is kinematic, from the wheel speed and the ground speed the caller passes (the sim's true speed, a
// perfect reference-speed estimator; a real ECU estimates it from the four wheel speeds), not the tire's relaxed
// slip, which lags it and made the ABS catch a lock late. Slip ratios follow core/frame.h: (omega R - vx) / |vx|,
// negative when braking.
#pragma once
#include <array>

#include "core/frame.h"
#include "vehicle/car_params.h"

namespace apex {

/// Slip ratio for the aids: (v_roll - vx) / max(|vx|, floor) [-], v_roll = omega R [m/s], vx the patch's ground
/// speed along the wheel heading [m/s], floor [m/s] > 0.
double aid_slip_ratio(double v_roll, double vx, double floor);

/// One ABS channel's hydraulic phase: build (inlet open, pressure rises at apply_rate), hold (both valves shut),
/// dump (outlet open, pressure falls at release_rate).
enum class AbsPhase : int { kBuild = 0, kHold = 1, kDump = 2 };

struct AbsChannelState {
  double modulator = 1.0;  ///< [-] wheel brake pressure / the driver's, in [0, 1]
  AbsPhase phase = AbsPhase::kBuild;
  double lock_level = 1.0; ///< [-] modulator when the wheel last started to lock (slip passed the threshold)
  double last_slip = 0.0;  ///< [-] the slip sample of the last decision
  bool active = false;     ///< regulating: from the first dump until the wheel is stable at full pressure again
};

struct AbsState {
  double clock = 0.0;    ///< [s] time since the last control instant, in [0, control_period)
  bool holding = false;  ///< no new sample at the last instant: every channel holds until the next one
  std::array<AbsChannelState, kNumWheels> channel{};
};

struct AbsInputs {
  std::array<double, kNumWheels> slip{};  ///< [-] each wheel's slip ratio now (negative when braking)
  double speed = 0.0;                     ///< [m/s] car speed over the ground, >= 0
  bool pedal = false;                     ///< the driver's brake pedal is pressed
};

/// Advances the four-channel ABS by h [s] and returns each channel's mean modulator over the interval: the factor
/// on the driver's (pedal) brake torque for this step. Disabled, it returns 1 and leaves the state alone.
///
/// Decision at each control instant, per channel, with slip s (the classic three phases):
///   s < -release_slip   -> dump; the channel becomes active and remembers the modulator where the wheel began
///                          to lock (lock level); once the wheel is spinning back up (s above the last sample)
///                          it holds instead: dumping on while the wheel already recovers would dump far too
///                          deep (the wheel-acceleration signal of real units, from two slip samples);
///   s > -reapply_slip   -> build: fast (apply_rate) up to rebuild_fraction x the lock level, then slowly
///                          (probe_rate, the stepped build-up) towards full pressure; a channel found at full
///                          pressure with the wheel stable is no longer active;
///   in between          -> hold (an active channel keeps the pressure that holds the wheel inside the band,
///                          near the tire's peak); an inactive one leaves the driver's pressure alone.
/// Below min_speed or with the pedal released the controller stands aside: modulator 1 (the driver's pressure
/// passes straight through), inactive; so the car can stop and hold on its brakes.
std::array<double, kNumWheels> abs_step(const AbsParams& p, AbsState& s, const AbsInputs& in, double h);

struct TractionControlState {
  double clock = 0.0;            ///< [s] time since the last control instant
  double throttle_factor = 1.0;  ///< [-] multiplies the driver's throttle, in [0, 1]
  double rate = 0.0;             ///< [1/s] the factor's rate decided at the last instant (< 0 cutting)
  double last_slip = 0.0;        ///< [-] the drive-slip sample of the last decision
  bool holding = false;          ///< no new sample at the last instant: the factor stays where it is
  bool active = false;           ///< the factor is below 1: traction control holds the throttle back
};

/// Advances traction control by h [s] and returns the mean throttle factor over the interval. drive_slip is the
/// worst driven wheel's slip ratio (aid_slip_ratio with min_reference_speed), throttle whether the driver's
/// throttle is open. At each control instant the factor's rate is set in proportion to the slip error
/// e = drive_slip - slip_target: -cut_rate e / slip_band above the target, -restore_rate e / slip_band below it,
/// saturating at the full rates one slip_band away (integral action: the factor settles where the slip is at the
/// target). Above the target with the slip already falling since the last sample it holds: the cut so far is
/// working, and the wheels' spin (engine inertia, a slipping launch clutch) answers it with a lag that cutting on
/// would overshoot. With the throttle closed the factor is reset to 1. Disabled, it returns 1 and leaves the state
/// alone.
double traction_control_step(const TractionControlParams& p, TractionControlState& s, double drive_slip,
                             bool throttle, double h);

}  // namespace apex
