// The vehicle tire: a steady-state force model behind one interface (Pacejka '89 today), mapped to ISO 8855
// signs, mirrored for right-side tires, combined slip, friction scale, and the low-speed treatment that lets a car
// stand, start and stop at any step size. Pure math: tested on a single-tire rig with no ODE.
#pragma once
#include <array>
#include <memory>

#include "vehicle/tire_params.h"

namespace apex {

struct TireForces {
  double fx = 0.0;  ///< [N] longitudinal, positive forward (tire frame)
  double fy = 0.0;  ///< [N] lateral, positive left
  double mz = 0.0;  ///< [N m] aligning moment, positive counter-clockwise seen from above
};

/// Steady-state force model of one tire (the run-time selectable part, `model = "..."` in the tire file).
class TireModel {
 public:
  virtual ~TireModel() = default;
  /// Combined-slip steady-state forces in ISO signs. fz [N] >= 0; slip_ratio [-]; slip_angle [rad] (positive when
  /// the patch slides left); camber [rad] outward; mirrored: mount on the right side (lateral inputs and outputs
  /// mirrored, so that left and right tires of a car cancel their ply-steer and conicity).
  virtual TireForces forces(double fz, double slip_ratio, double slip_angle, double camber, bool mirrored) const = 0;
  /// forces().fx alone (the aligning moment is skipped): what the implicit wheel-spin solve evaluates many times.
  virtual double longitudinal_force(double fz, double slip_ratio, double slip_angle, double camber,
                                    bool mirrored) const {
    return forces(fz, slip_ratio, slip_angle, camber, mirrored).fx;
  }
  /// Peak longitudinal and lateral force [N] at a load (friction scale included): the friction ellipse's axes.
  virtual double peak_fx(double fz) const = 0;
  virtual double peak_fy(double fz) const = 0;
  /// Longitudinal slip stiffness dFx/dkappa at zero slip [N per unit slip], for diagnostics and step sizing.
  virtual double slip_stiffness(double fz) const = 0;
  const TireParams& params() const { return params_; }

 protected:
  explicit TireModel(const TireParams& p) : params_(p) {}
  TireParams params_;
};

/// Builds the model named by params.model; the loader has validated the name.
std::unique_ptr<TireModel> make_tire_model(const TireParams& params);

/// Per-tire state carried between steps: the bristle (anchor) deflection of the low-speed model.
struct TireState {
  double bristle_x = 0.0;  ///< [m] patch displacement from its anchor, tire frame x
  double bristle_y = 0.0;  ///< [m] tire frame y
};

/// What the tire sees in one step, in the tire (patch) frame.
struct PatchKinematics {
  double fz = 0.0;               ///< [N] normal load on the patch
  double vx = 0.0;               ///< [m/s] velocity of the wheel centre over the ground along the tire x axis
  double vy = 0.0;               ///< [m/s] along the tire y axis (positive left)
  double camber = 0.0;           ///< [rad] outward
  bool mirrored = false;         ///< right-side tire
  double surface_friction = 1.0; ///< [-] friction scale of the surface under the patch
  double corner_mass = 0.0;      ///< [kg] mass the patch pushes laterally (Fz/g): sizes the low-speed terms
  double dt = 0.0;               ///< [s] step
};

struct TireOutput {
  TireForces f;              ///< force on the tire from the road, tire frame
  double slip_ratio = 0.0;   ///< [-] as used by the steady-state model
  double slip_angle = 0.0;   ///< [rad]
  double blend = 0.0;        ///< [-] 0 = bristle (standstill) model, 1 = steady-state slip model
  TireState next;            ///< state after this step (commit only once per step)
};

/// Forces for a wheel spinning at omega [rad/s] (positive rolling forward). Does not modify state: the driveline
/// calls it at trial spin rates for its implicit solve, the simulation commits `next` once per step.
TireOutput tire_patch_forces(const TireModel& model, const TireState& state, const PatchKinematics& k, double omega);
/// tire_patch_forces(...).f.fx, computed without the lateral force's cap and the aligning moment (same value).
double tire_patch_fx(const TireModel& model, const TireState& state, const PatchKinematics& k, double omega);

}  // namespace apex
