// The vehicle tire: a steady-state force model behind one interface (Pacejka '89 for the report's car, the Magic
// Formula from a .tir file), in apex's patch frame, mirrored for right-side tires, with transient slip (relaxation
// lengths) and the low-speed treatment that lets a car stand, start and stop at any step size. Pure math: tested
// on a single-tire rig with no ODE.
//
// The patch frame is ISO 8855's at the contact patch: x forward along the wheel plane, y left, z along the ground
// normal; slip angle atan(vy / |vx|) > 0 when the patch slides left (then Fy < 0 on a normal tire); camber is
// positive with the top of the wheel leaning outward, away from the car. For a left tire this is the .tir's ISO-W
// frame exactly; the Magic Formula model converts camber and mirrors a right-side mounting once, in tire.cpp.
#pragma once
#include <array>
#include <memory>
#include <optional>

#include "vehicle/tire_params.h"

namespace apex {

struct TireForces {
  double fx = 0.0;  ///< [N] longitudinal, positive forward (tire frame)
  double fy = 0.0;  ///< [N] lateral, positive left
  double mz = 0.0;  ///< [N m] aligning moment, positive counter-clockwise seen from above
  double mx = 0.0;  ///< [N m] overturning moment about the patch x axis (Magic Formula only)
  double my = 0.0;  ///< [N m] rolling resistance moment about the spin axis, negative opposing forward rolling
};

/// The operating point of one tire.
struct TireSlip {
  double fz = 0.0;          ///< [N] normal load (>= 0)
  double slip_ratio = 0.0;  ///< [-]
  double slip_angle = 0.0;  ///< [rad] positive when the patch slides left
  double camber = 0.0;      ///< [rad] outward
  bool mirrored = false;    ///< mounted on the right side of the car
  double vx = 0.0;          ///< [m/s] forward speed of the wheel centre (speed-dependent terms)
};

class TireModel;

/// Fx of one tire model as a function of the slip ratio alone, at one load, slip angle, camber and speed
/// (TireModel::longitudinal_curve): the Magic Formula's slip-independent part is computed once for the many trial
/// slips of the wheel-spin solve; other models evaluate longitudinal_force each time.
class LongitudinalCurve {
 public:
  LongitudinalCurve(const TireModel& model, const TireSlip& s) : model_(&model), slip_(s) {}
  LongitudinalCurve(const TireModel& model, const TireSlip& s, const MfFxCurve& mf)
      : model_(&model), slip_(s), mf_(mf), prepared_(true) {}
  /// model.longitudinal_force(s with slip_ratio kappa) [N], bit for bit; *dfx_dkappa [N] its exact derivative,
  /// or NaN where the model has none (then a caller differentiates numerically).
  double operator()(double kappa, double* dfx_dkappa = nullptr) const;
  /// The curve gives its exact derivative (operator()'s *dfx_dkappa is not NaN).
  bool has_slope() const { return prepared_; }

 private:
  const TireModel* model_;
  TireSlip slip_;
  MfFxCurve mf_;
  bool prepared_ = false;
};

/// Steady-state force model of one tire (the run-time selectable part, `model = "..."` in the tire file).
class TireModel {
 public:
  virtual ~TireModel() = default;
  /// Combined-slip steady-state forces in the patch frame.
  virtual TireForces forces(const TireSlip& s) const = 0;
  TireForces forces(double fz, double slip_ratio, double slip_angle, double camber, bool mirrored) const {
    return forces(TireSlip{fz, slip_ratio, slip_angle, camber, mirrored, 0.0});
  }
  /// forces().fx alone: what the implicit wheel-spin solve evaluates many times.
  virtual double longitudinal_force(const TireSlip& s) const { return forces(s).fx; }
  /// longitudinal_force at s's load, slip angle, camber and speed for any slip ratio (s.slip_ratio not used).
  virtual LongitudinalCurve longitudinal_curve(const TireSlip& s) const { return {*this, s}; }
  /// Peak longitudinal and lateral force [N] at a load (scales included): the friction ellipse's axes.
  virtual double peak_fx(double fz) const = 0;
  virtual double peak_fy(double fz) const = 0;
  /// Longitudinal slip stiffness dFx/dkappa at zero slip [N per unit slip], for diagnostics and step sizing.
  virtual double slip_stiffness(double fz) const = 0;
  /// Rolling resistance moment [N m] >= 0 that opposes the spin at load fz [N], speed vx [m/s], camber [rad].
  virtual double rolling_resistance_moment(double fz, double vx, double camber) const = 0;
  /// Relaxation lengths [m] of the longitudinal and lateral slip at a load; 0 = steady state (no lag).
  virtual double relaxation_length_x(double /*fz*/) const { return 0.0; }
  virtual double relaxation_length_y(double /*fz*/) const { return 0.0; }
  /// The load-only quantities a step needs, together (a model shares their load terms): peak_fx, peak_fy,
  /// the relaxation lengths and (where the longitudinal one is > 0, the only use of it then) slip_stiffness at
  /// fz > 0, each as its own function gives it.
  struct LoadTerms {
    double peak_fx = 0.0, peak_fy = 0.0;  ///< [N]
    double slip_stiffness = 0.0;          ///< [N per unit slip]
    double relaxation_length_x = 0.0, relaxation_length_y = 0.0;  ///< [m]
  };
  virtual LoadTerms load_terms(double fz) const {
    LoadTerms t{peak_fx(fz), peak_fy(fz), 0.0, relaxation_length_x(fz), relaxation_length_y(fz)};
    if (t.relaxation_length_x > 0.0) t.slip_stiffness = slip_stiffness(fz);
    return t;
  }
  const TireParams& params() const { return params_; }

 protected:
  explicit TireModel(const TireParams& p) : params_(p) {}
  TireParams params_;
};

/// Builds the model named by params.model; the loader has validated the name.
std::unique_ptr<TireModel> make_tire_model(const TireParams& params);

/// Per-tire state carried between steps: the bristle (anchor) deflection of the low-speed model and the relaxed
/// (transient) slip ratio and slip angle.
struct TireState {
  double bristle_x = 0.0;   ///< [m] patch displacement from its anchor, tire frame x
  double bristle_y = 0.0;   ///< [m] tire frame y
  double slip_ratio = 0.0;  ///< [-] relaxed slip ratio after the last step
  double slip_angle = 0.0;  ///< [rad] relaxed slip angle after the last step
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
  /// [-] share of the last step's relaxed slip angle kept this step, exp(-|vx| dt / sigma_y), from
  /// set_relaxation(); 0 = steady-state slip (no relaxation length, or not set)
  double relax_y = 0.0;
  /// [-] the same for the relaxed slip ratio, exp(-v dt / sigma_t), with the tangent relaxation length sigma_t
  /// (set_relaxation())
  double relax_x = 0.0;
  /// [N] the model's peak Fx and Fy at k.fz (the low-speed model's friction ellipse), from set_relaxation(); 0 =
  /// not set (each force evaluation then asks the model: the spin solve makes dozens of them a step)
  double peak_fx = 0.0, peak_fy = 0.0;
};

/// Fills k.relax_y and k.relax_x from the model's relaxation lengths at k.fz, k.vx, k.dt and the tire's state,
/// and k.peak_fx, k.peak_fy at k.fz (once per step).
void set_relaxation(const TireModel& model, const TireState& state, PatchKinematics& k);

struct TireOutput {
  TireForces f;              ///< force on the tire from the road, tire frame
  double slip_ratio = 0.0;   ///< [-] as used by the steady-state model
  double slip_angle = 0.0;   ///< [rad] as used by the steady-state model (relaxed when the tire has a length)
  double blend = 0.0;        ///< [-] 0 = bristle (standstill) model, 1 = steady-state slip model
  TireState next;            ///< state after this step (commit only once per step)
};

/// Forces for a wheel spinning at omega [rad/s] (positive rolling forward). Does not modify state: the driveline
/// calls it at trial spin rates for its implicit solve, the simulation commits `next` once per step.
TireOutput tire_patch_forces(const TireModel& model, const TireState& state, const PatchKinematics& k, double omega);
/// tire_patch_forces(...).f.fx, computed without the lateral force's cap and the aligning moment (same value).
double tire_patch_fx(const TireModel& model, const TireState& state, const PatchKinematics& k, double omega);

/// tire_patch_fx of one step's kinematics at trial spins, with what does not depend on the spin computed once
/// (slip angle, blend, the model's LongitudinalCurve): the wheel-spin solve evaluates it a few times per wheel.
class PatchFx {
 public:
  PatchFx() = default;
  PatchFx(const TireModel& model, const TireState& state, const PatchKinematics& k);
  /// tire_patch_fx(model, state, k, omega) [N] bit for bit (a zero force's sign aside); *slope = dFx/domega
  /// [N s/rad], exact, or NaN where there is none (the low-speed blend, which moves with the spin; models
  /// without a curve of their own).
  double operator()(double omega, double* slope = nullptr) const;

 private:
  const TireModel* model_ = nullptr;
  const TireState* state_ = nullptr;
  const PatchKinematics* k_ = nullptr;
  bool fast_ = false;       ///< steady-state model alone at every spin (speed over the blend), with a curve
  bool zero_ = false;       ///< no load or no step: no force
  double radius_ = 0.0;     ///< [m]
  double v_ref_ = 0.0;      ///< [m/s] the slip ratio's denominator
  double relax_x_ = 0.0;    ///< [-] share of the last step's slip ratio kept
  double mu_ = 1.0;         ///< [-] surface friction
  std::optional<LongitudinalCurve> curve_;
};

}  // namespace apex
