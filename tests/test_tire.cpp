// Single-tire rig: the Pacejka '89 formula against its closed form, ISO signs, mirroring, combined slip, and the
// low-speed model. No ODE involved.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/units.h"
#include "io/car_loader.h"
#include "vehicle/pacejka89.h"
#include "vehicle/tire.h"

namespace apex {
namespace {

using units::deg_to_rad;

TireParams report_tire() { return load_tire(std::string(APEX_SOURCE_DIR) + "/params/tires/report_2010.toml"); }

// The reference's sanity values for the report's set (docs/tires.md).
TEST(Pacejka89, ReferenceSanityValues) {
  const auto p = report_tire().pacejka;
  EXPECT_NEAR(pacejka89::fx(p, 4.0, 10.0), 6437.0, 1.0);
  EXPECT_NEAR(pacejka89::fy(p, 4.0, 4.0, 0.0), 5137.0, 1.0);
}

// Fx at zero slip is exactly zero (Sh = Sv = 0 for this set), Fx is odd in slip.
TEST(Pacejka89, LongitudinalZeroAndOdd) {
  const auto p = report_tire().pacejka;
  for (double fz : {2.0, 4.0, 6.0}) {
    EXPECT_EQ(pacejka89::fx(p, fz, 0.0), 0.0);
    EXPECT_NEAR(pacejka89::fx(p, fz, 7.0), -pacejka89::fx(p, fz, -7.0), 1e-9);
  }
}

// Peak force and the slip where it occurs, as the formula gives them: the peak is D = Fz (b1 Fz + b2) (for the
// lateral curve D + Sv), reached where C atan(...) = pi/2.
TEST(Pacejka89, PeakSlipAndForceAt2_4_6kN) {
  const auto p = report_tire().pacejka;
  for (double fz : {2.0, 4.0, 6.0}) {
    const double kp = pacejka89::peak_slip_percent(p, fz);
    const double D = fz * (p.b[1] * fz + p.b[2]);
    EXPECT_NEAR(pacejka89::fx(p, fz, kp), D, 1e-6 * D) << fz;
    // A scan confirms no larger value elsewhere.
    double best = 0.0;
    for (double s = 0.0; s < 100.0; s += 0.01) best = std::max(best, pacejka89::fx(p, fz, s));
    EXPECT_NEAR(best, D, 1e-6 * D);
    const double ap = pacejka89::peak_slip_deg(p, fz, 0.0);
    const double f0 = pacejka89::fy(p, fz, 0.0, 0.0);
    double best_y = 0.0;
    for (double a = 0.0; a < 45.0; a += 0.001) best_y = std::max(best_y, pacejka89::fy(p, fz, a, 0.0) - f0);
    EXPECT_NEAR(pacejka89::fy(p, fz, ap, 0.0) - f0, best_y, 1e-6 * best_y);
  }
}

// ISO 8855 signs at the vehicle boundary: a driving slip pushes forward, a patch sliding left (alpha > 0) is
// pushed right and turned towards its velocity (Mz > 0).
TEST(TireModel, IsoSigns) {
  auto m = make_tire_model(report_tire());
  EXPECT_GT(m->forces(4000, 0.05, 0.0, 0.0, false).fx, 0.0);
  EXPECT_LT(m->forces(4000, -0.05, 0.0, 0.0, false).fx, 0.0);
  const TireForces f = m->forces(4000, 0.0, deg_to_rad(3.0), 0.0, false);
  EXPECT_LT(f.fy, 0.0);
  EXPECT_GT(f.mz, 0.0);
}

// Mirrored mounting: the right tire's lateral outputs are the left's reflected, so ply-steer and conicity of a pair
// cancel: Fy_R(alpha) = -Fy_L(-alpha) exactly, and at zero slip the pair's sum is zero.
TEST(TireModel, MirroredLeftRightSymmetry) {
  auto m = make_tire_model(report_tire());
  for (double a_deg : {-6.0, -1.0, 0.0, 2.0, 8.0}) {
    const double a = deg_to_rad(a_deg);
    const TireForces l = m->forces(4000, 0.03, a, deg_to_rad(1.0), false);
    const TireForces r = m->forces(4000, 0.03, -a, deg_to_rad(1.0), true);
    EXPECT_DOUBLE_EQ(l.fy, -r.fy);
    EXPECT_DOUBLE_EQ(l.mz, -r.mz);
    EXPECT_DOUBLE_EQ(l.fx, r.fx);
  }
  const double sum = m->forces(4000, 0, 0, 0, false).fy + m->forces(4000, 0, 0, 0, true).fy;
  EXPECT_NEAR(sum, 0.0, 1e-9);
  EXPECT_GT(std::fabs(m->forces(4000, 0, 0, 0, false).fy), 100.0);  // the single tire does pull (ply-steer)
}

// Both combined-slip models keep the resultant inside the friction ellipse (Fx/Dx)^2 + (Fy/Dy)^2 <= 1 over a grid
// of slips and loads, and combined slip reduces each force below its pure-slip value.
TEST(TireModel, CombinedSlipInsideEllipse) {
  for (CombinedSlip model : {CombinedSlip::kFrictionEllipse, CombinedSlip::kSlipVector}) {
    TireParams p = report_tire();
    p.combined_slip = model;
    auto m = make_tire_model(p);
    for (double fz : {2000.0, 4000.0, 6000.0})
      for (double k = -1.0; k <= 1.0; k += 0.05)
        for (double a = -20.0; a <= 20.0; a += 1.0) {
          const TireForces f = m->forces(fz, k, deg_to_rad(a), 0.0, false);
          const double e = std::hypot(f.fx / m->peak_fx(fz), f.fy / m->peak_fy(fz));
          // The vertical shift Sv (conicity; camber thrust) rides on top of the peak D in the formula itself, so
          // the bound is the ellipse plus Sv's share: the pure curves are never clamped.
          const double sv = std::fabs(pacejka89::fy_vertical_shift(p.pacejka, fz / 1000.0, 0.0)) / m->peak_fy(fz);
          ASSERT_LE(e, 1.0 + sv + 1e-12) << fz << " " << k << " " << a;
        }
    // Adding slip angle to a braking/driving tire costs lateral force relative to pure cornering; the slip-vector
    // model also takes longitudinal force (the ellipse serves Fx first and leaves it whole).
    const TireForces comb = m->forces(4000, 0.08, deg_to_rad(6.0), 0.0, false);
    EXPECT_LT(std::fabs(comb.fy), std::fabs(m->forces(4000, 0.0, deg_to_rad(6.0), 0.0, false).fy));
    if (model == CombinedSlip::kSlipVector) {
      EXPECT_LT(comb.fx, m->forces(4000, 0.08, 0.0, 0.0, false).fx);
    }
  }
}

// The pure curves equal the formula exactly, camber included: no clamp removes the camber thrust (Sv) at the
// peak. The case: Fz 6 kN, slip angle -8 deg, camber 2 deg, where the formula gives Fy = -8665 N (ISO sign
// flipped: +8665 N); the old ellipse clamp gave 8160 N. Both combined-slip models, pure lateral and longitudinal.
TEST(TireModel, PureCurvesEqualTheFormulaWithCamber) {
  for (CombinedSlip model : {CombinedSlip::kFrictionEllipse, CombinedSlip::kSlipVector}) {
    TireParams p = report_tire();
    p.combined_slip = model;
    auto m = make_tire_model(p);
    EXPECT_NEAR(pacejka89::fy(p.pacejka, 6.0, -8.0, 2.0), -8665.0, 1.0);
    for (double a : {-12.0, -8.0, -3.0, 4.0, 10.0}) {
      for (double g : {-2.0, 0.0, 2.0}) {
        EXPECT_NEAR(m->forces(6000, 0.0, deg_to_rad(a), deg_to_rad(g), false).fy,
                    -p.friction_scale * pacejka89::fy(p.pacejka, 6.0, a, g), 1e-9) << a << " " << g;
      }
    }
    for (double k : {-0.5, -0.1, 0.13, 0.6}) {
      EXPECT_NEAR(m->forces(6000, k, 0.0, 0.0, false).fx, p.friction_scale * pacejka89::fx(p.pacejka, 6.0, 100 * k),
                  1e-9);
    }
  }
}

// The slip-vector model does not favour Fx: at a combined operating point where both slips are at their peaks,
// it gives a larger share of lateral force than the report's ellipse (which serves Fx first).
TEST(TireModel, SlipVectorSharesGripBetterThanEllipse) {
  TireParams p = report_tire();
  p.combined_slip = CombinedSlip::kFrictionEllipse;
  auto ellipse = make_tire_model(p);
  p.combined_slip = CombinedSlip::kSlipVector;
  auto vec = make_tire_model(p);
  const double k = 0.10, a = deg_to_rad(5.0);
  EXPECT_GT(std::fabs(vec->forces(4000, k, a, 0, false).fy), std::fabs(ellipse->forces(4000, k, a, 0, false).fy) + 100);
}

// Low-speed model: a tire at rest whose patch is pushed sideways builds a restoring force from the bristle
// deflection (no 1/V blow-up), limited by the friction ellipse.
TEST(TirePatch, BristleHoldsAtRestAndSaturates) {
  TireParams p = report_tire();
  auto m = make_tire_model(p);
  PatchKinematics k;
  k.fz = 4000;
  k.corner_mass = 4000 / 9.81;
  k.dt = 1.0 / 60.0;
  k.vy = 0.01;  // creeping left at 1 cm/s
  TireState s;
  const TireOutput o1 = tire_patch_forces(*m, s, k, 0.0);
  EXPECT_LT(o1.f.fy, 0.0);  // pushes right, against the creep
  EXPECT_EQ(o1.blend, 0.0);
  EXPECT_TRUE(std::isfinite(o1.slip_angle));
  k.vy = 0.4;  // a fast slide for the bristle (below blend_low): the force is at the ellipse, not beyond
  const TireOutput o2 = tire_patch_forces(*m, s, k, 0.0);
  EXPECT_NEAR(std::fabs(o2.f.fy), m->peak_fy(4000), 1e-6 * m->peak_fy(4000));
  // Well above blend_high the steady-state model alone acts.
  k.vx = 30.0;
  k.vy = 0.5;
  const TireOutput o3 = tire_patch_forces(*m, s, k, 30.0 / p.radius);
  EXPECT_EQ(o3.blend, 1.0);
  EXPECT_NEAR(o3.f.fy, m->forces(4000, 0.0, std::atan2(0.5, 30.0), 0.0, false).fy, 1e-9);
}

// The patch tests' grid: both sides, speeds over the bristle, blend and slip ranges, lateral slips, slip ratios.
template <class F>
void for_patch_grid(double dt, F f) {
  for (bool mirrored : {false, true})
    for (double vx : {0.0, 0.3, 1.2, 8.0, 40.0})
      for (double vy : {-2.0, 0.0, 0.7})
        for (double slip : {-1.0, -0.05, 0.0, 0.08, 0.5}) {
          PatchKinematics k;
          k.fz = 3500;
          k.corner_mass = 3500 / 9.81;
          k.dt = dt;
          k.vx = vx;
          k.vy = vy;
          k.mirrored = mirrored;
          k.surface_friction = 0.8;
          f(k, slip);
        }
}

// The spin solve's Fx-only evaluation is the same function as the full one's Fx (it only skips Mz and the lateral
// cap, which Fx does not depend on): equal to the last bit over slip ratio, slip angle, speed (bristle, blend and
// slip regions), both combined-slip models and both sides of the car.
TEST(TirePatch, LongitudinalOnlyEvaluationMatchesTheFullOne) {
  for (CombinedSlip model : {CombinedSlip::kFrictionEllipse, CombinedSlip::kSlipVector}) {
    TireParams p = report_tire();
    p.combined_slip = model;
    auto m = make_tire_model(p);
    for_patch_grid(1.0 / 60.0, [&](const PatchKinematics& k, double slip) {
      TireState st{0.002, -0.001};
      const double omega = (1.0 + slip) * k.vx / p.radius;
      EXPECT_EQ(tire_patch_fx(*m, st, k, omega), tire_patch_forces(*m, st, k, omega).f.fx)
          << "vx " << k.vx << " vy " << k.vy << " slip " << slip;
    });
  }
}

// The spin solve's prepared Fx (PatchFx: the slip-independent part once a step) is tire_patch_fx to the last bit
// at every speed (over the low-speed blend the prepared curve, under it the general path), for the C5's Magic
// Formula tyre and the report's '89 tire, both sides, relaxed slips; where it gives a slope it matches central
// differences in the spin (step 1e-5 rad/s: within 1e-6 of the slip stiffness's scale R C0 / v).
TEST(TirePatch, PreparedLongitudinalForceMatchesTheGeneralOneAndItsSlope) {
  for (const char* file : {"/params/tires/c5_rear.toml", "/params/tires/report_2010.toml"}) {
    const TireParams p = load_tire(std::string(APEX_SOURCE_DIR) + file);
    auto m = make_tire_model(p);
    for_patch_grid(1.0 / 1000.0, [&](PatchKinematics k, double slip) {
      k.camber = 0.01;
      const TireState st{0.002, -0.001, 0.03, 0.01};
      set_relaxation(*m, st, k);
      const PatchFx fx(*m, st, k);
      const double omega = (1.0 + slip) * k.vx / p.radius;
      double slope = 0.0;
      ASSERT_EQ(fx(omega), tire_patch_fx(*m, st, k, omega)) << file << " vx " << k.vx << " slip " << slip;
      ASSERT_EQ(fx(omega, &slope), tire_patch_fx(*m, st, k, omega));
      if (std::isnan(slope)) return;
      const double d = 1e-5;
      const double fd = (tire_patch_fx(*m, st, k, omega + d) - tire_patch_fx(*m, st, k, omega - d)) / (2 * d);
      EXPECT_NEAR(slope, fd, 1e-6 * m->slip_stiffness(k.fz) * p.radius / std::max(std::fabs(k.vx), 0.5))
          << file << " vx " << k.vx << " vy " << k.vy << " slip " << slip;
    });
  }
}

}  // namespace
}  // namespace apex
