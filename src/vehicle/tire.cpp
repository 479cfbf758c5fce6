#include "vehicle/tire.h"

#include <cmath>
#include <vector>

#include "core/math.h"
#include "core/units.h"
#include "vehicle/pacejka89.h"

namespace apex {
namespace {

using units::deg_to_rad;
using units::rad_to_deg;

// Pacejka '89 in ISO signs. The raw formula gives Fy > 0 and Mz < 0 for alpha > 0; in ISO a patch sliding left
// (alpha > 0) is pushed right and turned towards its velocity, so Fy_iso = -Fy_raw and Mz_iso = -Mz_raw. A mirrored
// (right-side) tire sees -alpha and returns the opposite lateral outputs: Fy_R(alpha) = -Fy_L(-alpha).
class Pacejka89Tire final : public TireModel {
 public:
  using TireModel::forces;
  explicit Pacejka89Tire(const TireParams& p) : TireModel(p) {
    // Peak slips depend on load only (camber moves the lateral peak by a few percent; ignored for normalising).
    for (int i = 0; i < kTable; ++i) {
      const double fz_kN = std::max(i * kStep_kN, 0.05);
      peak_kappa_[i] = pacejka89::peak_slip_percent(p.pacejka, fz_kN) / 100.0;
      peak_alpha_[i] = deg_to_rad(pacejka89::peak_slip_deg(p.pacejka, fz_kN, 0.0));
    }
  }

  TireForces forces(const TireSlip& s) const override {
    return compute(s.fz, s.slip_ratio, s.slip_angle, s.camber, s.mirrored, true);
  }
  double longitudinal_force(const TireSlip& s) const override {
    return compute(s.fz, s.slip_ratio, s.slip_angle, s.camber, s.mirrored, false).fx;
  }

  // D of the magic formula: Fz (b1 Fz + b2), Fz (a1 Fz + a2), in N for Fz in kN.
  double peak_fx(double fz) const override {
    const double z = std::max(fz, 0.0) / 1000.0;
    const auto& b = params_.pacejka.b;
    return std::max(params_.friction_scale * z * (b[1] * z + b[2]), 1e-6);
  }
  double peak_fy(double fz) const override {
    const double z = std::max(fz, 0.0) / 1000.0;
    const auto& a = params_.pacejka.a;
    return std::max(params_.friction_scale * z * (a[1] * z + a[2]), 1e-6);
  }
  double slip_stiffness(double fz) const override {
    const double h = 1e-4;
    return (forces(fz, h, 0.0, 0.0, false).fx - forces(fz, -h, 0.0, 0.0, false).fx) / (2.0 * h);
  }
  // The load form F = Crr Fz at the patch, as a moment about the axle.
  double rolling_resistance_moment(double fz, double, double) const override {
    return params_.rolling_resistance * std::max(fz, 0.0) * params_.radius;
  }

 private:
  // The combined-slip model; with_mz = false skips the aligning moment (Fx and Fy are the same either way).
  TireForces compute(double fz, double kappa, double alpha, double camber, bool mirrored, bool with_mz) const {
    if (fz <= 0.0) return {};
    const double fz_kN = fz / 1000.0;
    const double s = mirrored ? -1.0 : 1.0;
    const double scale = params_.friction_scale;
    const double gamma_deg = rad_to_deg(camber);
    const auto& P = params_.pacejka;
    auto fx0 = [&](double k) { return scale * pacejka89::fx(P, fz_kN, 100.0 * k); };
    auto fy0 = [&](double a) { return -s * scale * pacejka89::fy(P, fz_kN, rad_to_deg(s * a), gamma_deg); };
    auto mz0 = [&](double a) { return -s * scale * pacejka89::mz(P, fz_kN, rad_to_deg(s * a), gamma_deg); };
    // The lateral vertical shift (camber thrust, conicity) in ISO signs: not bounded by the peak D.
    const double sv = -s * scale * pacejka89::fy_vertical_shift(P, fz_kN, gamma_deg);
    const double dx = peak_fx(fz), dy = peak_fy(fz);

    TireForces f;
    double wy = 1.0;  // the share of the pure lateral curve the combined model uses (its Sv is scaled alike)
    if (params_.combined_slip == CombinedSlip::kFrictionEllipse) {
      // The report's (Racer's): longitudinal first, lateral gets what the ellipse leaves.
      f.fx = fx0(kappa);
      const double u = clamp(f.fx / dx, -1.0, 1.0);
      wy = std::sqrt(1.0 - u * u);
      f.fy = fy0(alpha) * wy;
      if (with_mz) f.mz = mz0(alpha) * wy;
    } else {
      // Normalised slip vector: each slip divided by its peak slip; the pure curves are evaluated at the combined
      // slip magnitude and shared out along the slip direction, so neither direction is favoured.
      const double kp = interp(peak_kappa_, fz_kN), ap = interp(peak_alpha_, fz_kN);
      const double sx = kappa / kp, sy = alpha / ap;
      const double rho = std::hypot(sx, sy);
      if (rho < 1e-9) {
        f = {fx0(kappa), fy0(alpha), with_mz ? mz0(alpha) : 0.0};
      } else {
        const double wx = std::fabs(sx) / rho;
        wy = std::fabs(sy) / rho;
        f.fx = wx * fx0(std::copysign(rho * kp, kappa));
        const double a_eq = std::copysign(rho * ap, alpha);
        f.fy = wy * fy0(a_eq);
        if (with_mz) f.mz = wy * mz0(a_eq);
      }
    }
    // In combined slip the two forces can together exceed the friction ellipse; keep the offset-free part inside
    // it. The pure curves are never clamped (each part is at most its D) and equal the formula, camber included.
    const double fy_core = f.fy - wy * sv;
    const double e = std::hypot(f.fx / dx, fy_core / dy);
    if (e > 1.0) {
      f.fx /= e;
      f.fy = fy_core / e + wy * sv;
      f.mz /= e;
    }
    return f;
  }

  static constexpr int kTable = 41;
  static constexpr double kStep_kN = 0.25;  // table covers 0..10 kN
  double interp(const std::array<double, kTable>& t, double fz_kN) const {
    const double x = clamp(fz_kN / kStep_kN, 0.0, kTable - 1.0001);
    const int i = static_cast<int>(x);
    return lerp(t[i], t[i + 1], x - i);
  }
  std::array<double, kTable> peak_kappa_{}, peak_alpha_{};
};

// The Magic Formula (vehicle/magic_formula.h) in the patch frame. The file's coefficients describe a tyre of its
// TYRESIDE in ISO-W; apex's frame is ISO-W of a left tyre, with camber outward. A mounting on the other side than
// the file's is mirrored: slip angle in and Fy, Mz, Mx out change sign. Outward camber is an ISO-W inclination of
// -camber for a left tyre and, mirrored, for a right one: the file always sees -camber for a left-side file and
// +camber for a right-side one.
class MagicFormulaTire final : public TireModel {
 public:
  using TireModel::forces;
  explicit MagicFormulaTire(const TireParams& p)
      : TireModel(p), pure_only_(p.mf.RBX1 == 0.0 || p.mf.RBY1 == 0.0) {}

  TireForces forces(const TireSlip& s) const override {
    const double m = mirror(s) ? -1.0 : 1.0;
    const MfOutput o = magic_formula(params_.mf, input(s, m));
    TireForces f{o.fx, m * o.fy, m * o.mz, m * o.mx, o.my};
    if (pure_only_) {
      // A file without combined-slip coefficients does not couple Fx and Fy: keep the resultant inside the
      // ellipse of the pure peaks instead (the '89 tire's rule; tir_reader notes it).
      const double e = std::hypot(f.fx / peak_fx(s.fz), f.fy / peak_fy(s.fz));
      if (e > 1.0) { f.fx /= e; f.fy /= e; f.mz /= e; }
    }
    return f;
  }
  double longitudinal_force(const TireSlip& s) const override {
    if (pure_only_) return forces(s).fx;
    return magic_formula(params_.mf, input(s, mirror(s) ? -1.0 : 1.0), MfOutputs::kFxOnly).fx;
  }
  LongitudinalCurve longitudinal_curve(const TireSlip& s) const override {
    if (pure_only_) return {*this, s};  // the friction ellipse couples Fx to Fy: no curve of its own
    return {*this, s, mf_fx_curve(params_.mf, input(s, mirror(s) ? -1.0 : 1.0))};
  }
  double peak_fx(double fz) const override { return peak_force(mf_peak_mu_x(params_.mf, fz), fz); }
  double peak_fy(double fz) const override { return peak_force(mf_peak_mu_y(params_.mf, fz), fz); }
  double slip_stiffness(double fz) const override { return mf_slip_stiffness(params_.mf, fz); }
  double rolling_resistance_moment(double fz, double vx, double camber) const override {
    return std::fabs(mf_rolling_moment(params_.mf, fz, vx, camber_in_file(camber)));
  }
  double relaxation_length_x(double fz) const override { return mf_relaxation_length_x(params_.mf, fz); }
  double relaxation_length_y(double fz) const override { return mf_relaxation_length_y(params_.mf, fz); }
  LoadTerms load_terms(double fz) const override {
    const MfLoadTerms t = mf_load_terms(params_.mf, fz);
    return {peak_force(t.peak_mu_x, fz), peak_force(t.peak_mu_y, fz), t.slip_stiffness, t.relaxation_length_x,
            t.relaxation_length_y};
  }

 private:
  // [N] a friction ellipse axis: |mu| Fz, never zero
  static double peak_force(double mu, double fz) { return std::max(std::fabs(mu) * fz, 1e-6); }
  bool mirror(const TireSlip& s) const { return s.mirrored != params_.mf.right_side; }
  double camber_in_file(double camber) const { return params_.mf.right_side ? camber : -camber; }
  MfInput input(const TireSlip& s, double m) const {
    return {s.fz, s.slip_ratio, m * s.slip_angle, camber_in_file(s.camber), s.vx};
  }
  bool pure_only_;
};

}  // namespace

double LongitudinalCurve::operator()(double kappa, double* dfx_dkappa) const {
  if (prepared_) return mf_fx(mf_, kappa, dfx_dkappa);
  if (dfx_dkappa) *dfx_dkappa = std::nan("");
  TireSlip s = slip_;
  s.slip_ratio = kappa;
  return model_->longitudinal_force(s);
}

std::unique_ptr<TireModel> make_tire_model(const TireParams& params) {
  if (params.model == TireModelKind::kMagicFormula) return std::make_unique<MagicFormulaTire>(params);
  return std::make_unique<Pacejka89Tire>(params);
}

// Low-speed treatment (docs/tires.md, "Low speed"). Three parts:
//  1. Slip denominators floored at blend_low, slip ratio clamped to +-10: no 1/V singularity.
//  2. Below blend_low the patch force comes from a damped bristle anchored to the road (cure 4): deflection
//     delta integrates the patch sliding velocity, F = -k delta - c v, limited by the friction ellipse (then the
//     anchor slides). A parked car on a slope holds with a static deflection F/k and no creep. k and c are sized
//     for the step (omega_b = min(sqrt(k_tire/m), 0.5/h), critical damping) so the explicit coupling with the
//     bodies stays stable at 30 Hz; the wheel-spin side is solved implicitly by the driveline. Smoothly blended to
//     the steady-state model between blend_low and blend_high.
//  3. The steady-state lateral force is limited to what stops the lateral sliding of the corner mass in half a
//     step (|Fy| <= 0.5 m |vy| / h): the explicit coupling of F = C_alpha vy / V with the body velocity is unstable
//     when h C_alpha / (m V) > 2 (below ~10 km/h at 60 Hz). Steady state is unchanged; only the slip angle needed
//     for a given force grows at low speed and large steps.
namespace {

// [m/s] the slip ratio's denominator: |vx| floored at the low-speed blend (no 1/V singularity)
double slip_reference_speed(const TireParams& p, double vx) {
  return std::max(std::fabs(vx), std::max(p.low_speed_blend_low, 0.1));
}

// tire_patch_forces, or (full = false) only what f.fx needs: the spin solve's many trial evaluations.
TireOutput patch_forces(const TireModel& model, const TireState& state, const PatchKinematics& k, double omega,
                        bool full) {
  TireOutput out;
  const TireParams& p = model.params();
  const double v_roll = omega * p.radius;
  const double v_ref = slip_reference_speed(p, k.vx);
  const double kappa_ss = clamp((v_roll - k.vx) / v_ref, -10.0, 10.0);
  const double slip_angle_ss = std::atan2(k.vy, v_ref);
  const double speed = std::max(std::hypot(k.vx, k.vy), std::fabs(v_roll));
  const double w = smoothstep(p.low_speed_blend_low, p.low_speed_blend_high, speed);
  out.blend = w;
  // Transient slip (docs/tires.md, "Transient slip"), not in the bristle range, where the anchor model is the
  // transient model; both fade in with the blend.
  // Lateral: the relaxed slip angle follows the kinematic one over the relaxation length (exact for a slip held
  // over the step, so the lag is the tire's whatever the step).
  const double ry = w * k.relax_y;
  out.slip_angle = (1.0 - ry) * slip_angle_ss + ry * state.slip_angle;
  // Longitudinal: the same lag of the slip ratio, over the tangent relaxation length of set_relaxation().
  const double rx = w * k.relax_x;
  const double kappa = (1.0 - rx) * kappa_ss + rx * state.slip_ratio;
  out.slip_ratio = kappa;

  if (k.fz <= 0.0 || k.dt <= 0.0) {
    out.next = {};
    return out;
  }
  out.next.slip_angle = out.slip_angle;
  out.next.slip_ratio = kappa;
  const double mu = k.surface_friction;
  const double m = std::max(k.corner_mass, 1.0);
  const TireSlip slip{k.fz, kappa, out.slip_angle, k.camber, k.mirrored, k.vx};
  TireForces ss;
  if (full) {
    ss = model.forces(slip);
    ss.fx *= mu; ss.fy *= mu; ss.mz *= mu; ss.mx *= mu;
    const double fy_cap = 0.5 * m * std::fabs(k.vy) / k.dt;
    if (std::fabs(ss.fy) > fy_cap) {
      const double r = fy_cap / std::fabs(ss.fy);
      ss.fy *= r; ss.mz *= r;
    }
  } else {
    ss.fx = mu * model.longitudinal_force(slip);
  }

  // Bristle: patch sliding velocity relative to the road, deflection after this step.
  const double vpx = k.vx - v_roll, vpy = k.vy;
  const double omega_b = std::min(std::sqrt(p.vertical_stiffness / m), 0.5 / k.dt);
  const double kb = m * omega_b * omega_b, cb = 2.0 * m * omega_b;
  double dx = state.bristle_x + k.dt * vpx, dy = state.bristle_y + k.dt * vpy;
  double bx = -kb * dx - cb * vpx, by = -kb * dy - cb * vpy;
  const double ex = mu * (k.peak_fx > 0.0 ? k.peak_fx : model.peak_fx(k.fz));
  const double ey = mu * (k.peak_fy > 0.0 ? k.peak_fy : model.peak_fy(k.fz));
  const double e = std::hypot(bx / ex, by / ey);
  if (e > 1.0) {  // sliding: force on the ellipse, anchor follows so that the spring alone carries that force
    bx /= e; by /= e;
    dx = -(bx + cb * vpx) / kb;
    dy = -(by + cb * vpy) / kb;
    const double lim_x = ex / kb, lim_y = ey / kb;
    dx = clamp(dx, -lim_x, lim_x);
    dy = clamp(dy, -lim_y, lim_y);
  }

  out.f.fx = w * ss.fx + (1.0 - w) * bx;
  out.f.fy = w * ss.fy + (1.0 - w) * by;
  out.f.mz = w * ss.mz;
  out.f.mx = w * ss.mx;
  out.f.my = ss.my;
  out.next.bristle_x = (1.0 - w) * dx;  // the anchor is released as the steady-state model takes over
  out.next.bristle_y = (1.0 - w) * dy;
  return out;
}

}  // namespace

void set_relaxation(const TireModel& model, const TireState& state, PatchKinematics& k) {
  const TireModel::LoadTerms load = model.load_terms(k.fz);
  k.peak_fx = k.fz > 0.0 ? load.peak_fx : 0.0;
  k.peak_fy = k.fz > 0.0 ? load.peak_fy : 0.0;
  const double sy = load.relaxation_length_y;
  const double travel = std::fabs(k.vx) * k.dt;  // [m] rolled this step
  k.relax_y = sy > 0.0 ? std::exp(-travel / sy) : 0.0;
  // The slip ratio's lag (docs/tires.md, "Transient slip"): the contact point sits on a carcass spring
  // c_x = C0 / sigma0 (C0 the slip stiffness and sigma0 the relaxation length at this load); with the contact point
  // massless, c_x u = Fx(kappa') and du/dt = rim slip speed - v kappa' give, linearised about the last step's
  // kappa', a first-order lag over sigma_t = sigma0 Ct / C0, Ct = dFx/dkappa there. At small slip that is sigma0;
  // towards the peak the lag shortens, and past it (the patch sliding) the force is the steady state's. A constant
  // sigma0 would instead keep a sliding tire's force for metres after the wheel spin changed.
  k.relax_x = 0.0;
  const double s0 = load.relaxation_length_x;
  const double c0 = s0 > 0.0 && k.fz > 0.0 ? load.slip_stiffness : 0.0;
  if (c0 > 0.0) {
    const LongitudinalCurve fx = model.longitudinal_curve({k.fz, 0.0, state.slip_angle, k.camber, k.mirrored, k.vx});
    double ct = 0.0;
    if (fx.has_slope()) {  // the Magic Formula's exact dFx/dkappa
      fx(state.slip_ratio, &ct);
    } else {               // central differences over +-1e-3 of slip
      constexpr double d = 1e-3;
      const double ka = state.slip_ratio - d, kb = ka + 2.0 * d;
      ct = (fx(kb) - fx(ka)) / (2.0 * d);
    }
    const double sigma = s0 * clamp(ct / c0, 0.0, 1.0);
    const double v = slip_reference_speed(model.params(), k.vx);
    k.relax_x = sigma > 0.0 ? std::exp(-v * k.dt / sigma) : 0.0;
  }
}

TireOutput tire_patch_forces(const TireModel& model, const TireState& state, const PatchKinematics& k,
                             double omega) {
  return patch_forces(model, state, k, omega, true);
}

double tire_patch_fx(const TireModel& model, const TireState& state, const PatchKinematics& k, double omega) {
  return patch_forces(model, state, k, omega, false).f.fx;
}

}  // namespace apex

namespace apex {

PatchFx::PatchFx(const TireModel& model, const TireState& state, const PatchKinematics& k)
    : model_(&model), state_(&state), k_(&k) {
  // patch_forces' steps that do not depend on omega. Over blend_high the blend is 1 at every spin (the speed it
  // is taken at is at least hypot(vx, vy)): the steady-state model alone, at a slip angle fixed for the step.
  const TireParams& p = model.params();
  zero_ = k.fz <= 0.0 || k.dt <= 0.0;
  fast_ = !zero_ && p.low_speed_blend_high > p.low_speed_blend_low &&
          std::hypot(k.vx, k.vy) >= p.low_speed_blend_high;
  if (!fast_) return;
  radius_ = p.radius;
  v_ref_ = slip_reference_speed(p, k.vx);
  const double slip_angle_ss = std::atan2(k.vy, v_ref_);
  const double ry = 1.0 * k.relax_y;
  const double slip_angle = (1.0 - ry) * slip_angle_ss + ry * state.slip_angle;
  relax_x_ = 1.0 * k.relax_x;
  mu_ = k.surface_friction;
  curve_.emplace(model.longitudinal_curve({k.fz, 0.0, slip_angle, k.camber, k.mirrored, k.vx}));
}

double PatchFx::operator()(double omega, double* slope) const {
  if (zero_) {
    if (slope) *slope = 0.0;
    return 0.0;
  }
  if (!fast_) {
    if (slope) *slope = std::nan("");
    return patch_forces(*model_, *state_, *k_, omega, false).f.fx;
  }
  const double v_roll = omega * radius_;
  const double raw = (v_roll - k_->vx) / v_ref_;
  const double kappa_ss = clamp(raw, -10.0, 10.0);
  const double kappa = (1.0 - relax_x_) * kappa_ss + relax_x_ * state_->slip_ratio;
  if (!slope) return mu_ * (*curve_)(kappa);
  double dfx = 0.0;
  const double fx = mu_ * (*curve_)(kappa, &dfx);
  *slope = kappa_ss == raw ? mu_ * dfx * (1.0 - relax_x_) * radius_ / v_ref_ : 0.0;
  return fx;
}

}  // namespace apex
