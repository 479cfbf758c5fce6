// Engine, clutch, gearbox, differential and wheel spin integrated together, implicitly in the tire force.
//
// Why implicit: the wheel-spin equation I dw/dt = T - R Fx(kappa(w)) is stiff (dFx/dw = R C_kappa / |V|); explicit
// Euler diverges below ~190 km/h at 60 Hz with the report's tire (docs/tires.md, "Low speed").
// Each wheel is solved with backward Euler (a bracketed Newton on the tire curve), brake + rolling resistance
// treated as Coulomb friction that can hold the wheel at rest exactly. The clutch torque is the one that would
// lock engine and carrier at the end of the step, clamped to the capacity (slip otherwise), found as the root of
// the speed mismatch on the nonlinear wheel solves: the engine is never set to a carrier speed it did not drive. Losses: the wheels get
// eta * G * Tc when the engine drives, G * Tc / eta when they drive the engine (overrun), so that in both
// directions the power out is eta times the power in. The spin rates found
// here are imposed on the ODE wheel bodies by the hinge-2 spin motors (physics/), whose reaction puts the drive
// and brake torques into the chassis.
#pragma once
#include <array>
#include <cmath>
#include <functional>

#include "core/frame.h"
#include "vehicle/driver_inputs.h"
#include "vehicle/car_params.h"
#include "vehicle/clutch.h"
#include "vehicle/engine.h"
#include "vehicle/gearbox.h"

namespace apex {

/// One wheel as the driveline sees it during a step.
struct WheelSpinInput {
  double inertia = 0.0;          ///< [kg m^2] spin inertia
  double radius = 0.0;           ///< [m]
  double friction_torque = 0.0;  ///< [N m] Coulomb capacity: brakes + rolling resistance (can hold the wheel)
  double viscous = 0.0;          ///< [N m s/rad] torque proportional to spin (linear rolling-resistance form)
  /// Tire Fx [N] at a trial spin [rad/s], all else frozen; when the second argument is not null it receives
  /// dFx/dspin [N s/rad], or NaN where the tire has no slope to give (the solve then takes secant slopes).
  std::function<double(double, double*)> fx;
};

/// What the solves of one wheel within a step share (driveline_step keeps one per wheel): the tire force with the
/// wheel held, and the last root as the next solve's start.
struct WheelSpinCache {
  double fx_held = std::nan("");  ///< [N] fx(0), the same for every solve of the step
  double omega = std::nan("");    ///< [rad/s] the last root (NaN: none yet)
  double torque = 0.0;            ///< [N m] the drive torque it was solved for
  double response = 0.0;          ///< [rad/s per N m] d(omega)/d(torque) there
};

struct DrivelineState {
  EngineState engine;
  ClutchState clutch;
  GearboxState gearbox;
  std::array<double, kNumWheels> wheel_speed{};  ///< [rad/s] spin relative to the chassis, positive forward
  double clutch_torque = 0.0;                    ///< [N m] transmitted in the last step (telemetry)
  double engine_torque = 0.0;                    ///< [N m] net crank torque in the last step (telemetry)
  std::array<double, kNumWheels> drive_torque{}; ///< [N m] at each wheel in the last step
};

/// Whether a wheel is driven for a layout.
bool is_driven(DriveLayout layout, int wheel);

/// Solves one wheel's spin for the end of the step with a given drive torque [N m]. Returns the new spin and, in
/// *response, d(omega_new)/d(drive torque) (0 when the brakes hold it).
double solve_wheel_spin(const WheelSpinInput& w, double omega0, double drive_torque, double dt,
                        double* response = nullptr, WheelSpinCache* cache = nullptr);

/// Advances the whole driveline by dt.
void driveline_step(const CarParams& car, DrivelineState& s, const DriverInputs& in,
                    const std::array<WheelSpinInput, kNumWheels>& wheels, double dt);

}  // namespace apex
