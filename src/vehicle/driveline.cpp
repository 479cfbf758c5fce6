#include "vehicle/driveline.h"

#include <algorithm>
#include <cmath>

#include "core/math.h"
#include "vehicle/differential.h"

namespace apex {

bool is_driven(DriveLayout layout, int wheel) {
  return layout == DriveLayout::kRear ? !is_front(wheel) : is_front(wheel);
}

double solve_wheel_spin(const WheelSpinInput& w, double omega0, double drive_torque, double dt, double* response) {
  // Backward Euler for the wheel's spin: g(w1) + Tf sgn(w1) = 0 with
  //   g(w) = I (w - w0)/h + b w - T + R Fx(w),
  // brakes and rolling resistance Tf being Coulomb friction (sgn(0) is anything in [-1, 1]: the wheel can be held).
  // The tire curve saturates and falls past its peak, so plain Newton overshoots from one side of the grip region
  // to the other (a wheel spinning down at 30 Hz then oscillated by +-25 rad/s per step). Instead: bracket the
  // root, then Newton steps kept inside the bracket with bisection as the fallback (Numerical Recipes' rtsafe).
  const double Ih = w.inertia / dt;
  auto g = [&](double x) { return Ih * (x - omega0) + w.viscous * x - drive_torque + w.radius * w.fx(x); };
  auto slope = [&](double x) {
    const double d = std::max(1e-3, 1e-4 * std::fabs(x));
    const double J = (w.fx(x + d) - w.fx(x - d)) / (2.0 * d);
    return Ih + w.viscous + w.radius * J;
  };
  auto compliance = [&](double x) {  // d(w1)/dT on the rising part of the curve only
    const double d = std::max(1e-3, 1e-4 * std::fabs(x));
    const double J = std::max(0.0, (w.fx(x + d) - w.fx(x - d)) / (2.0 * d));
    return 1.0 / (Ih + w.viscous + w.radius * J);
  };
  const double Tf = w.friction_torque;
  const double g0 = g(0.0);
  if (std::fabs(g0) <= Tf) {  // held at rest relative to the chassis by brakes / rolling resistance
    if (response) *response = 0.0;
    return 0.0;
  }
  // The root lies where h = g + c changes sign: c = +Tf for w1 > 0 (h(0) < 0), c = -Tf for w1 < 0 (h(0) > 0).
  const bool positive = g0 < 0.0;
  const double c = positive ? Tf : -Tf;
  auto h = [&](double x) { return g(x) + c; };
  double lo = 0.0, hi = 0.0;
  double step = std::max(1.0, 0.1 * std::fabs(omega0));
  if (positive) {
    hi = std::max(omega0, 0.0) + step;
    while (h(hi) < 0.0 && step < 1e7) { step *= 2.0; hi = std::max(omega0, 0.0) + step; }
  } else {
    lo = std::min(omega0, 0.0) - step;
    while (h(lo) > 0.0 && step < 1e7) { step *= 2.0; lo = std::min(omega0, 0.0) - step; }
  }
  // Invariant: h(lo) <= 0 <= h(hi). Newton with the secant slope of the last two iterates (one tire evaluation an
  // iteration; the spin solve evaluates the tire dozens of times a step, and a central difference tripled that),
  // central differences only for the first step and when the secant is unusable.
  double x = clamp(omega0, lo, hi);
  if (x == lo || x == hi) x = 0.5 * (lo + hi);
  double x_prev = 0.0, h_prev = 0.0, dh = 0.0;
  bool have_prev = false;
  for (int it = 0; it < 60; ++it) {
    const double hx = h(x);
    if (have_prev && x != x_prev) dh = (hx - h_prev) / (x - x_prev);
    if (!have_prev || !(dh > 0.0)) dh = slope(x);
    if (std::fabs(hx) < 1e-7 * (Ih + 1.0)) break;
    (hx < 0.0 ? lo : hi) = x;
    double xn = dh > 0.0 ? x - hx / dh : 0.5 * (lo + hi);
    if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);  // Newton left the bracket: bisect
    if (std::fabs(xn - x) < 1e-10 * (1.0 + std::fabs(x))) { x = xn; break; }
    x_prev = x, h_prev = hx, have_prev = true;
    x = xn;
  }
  // The response d(w1)/dT on the rising part of the curve: from the converged secant slope when there is one
  // (the iterates end a fraction of a rad/s apart), else by central differences.
  if (response) {
    const double tire = dh - Ih - w.viscous;  // R dFx/dw
    *response = have_prev && dh > 0.0 ? 1.0 / (Ih + w.viscous + std::max(0.0, tire)) : compliance(x);
  }
  return x;
}

void driveline_step(const CarParams& car, DrivelineState& s, const DriverInputs& in,
                    const std::array<WheelSpinInput, kNumWheels>& wheels, double dt) {
  const DrivelineParams& dp = car.driveline;
  const EngineParams& ep = car.engine;
  std::array<int, 2> driven{};
  int nd = 0;
  for (int i = 0; i < kNumWheels; ++i)
    if (is_driven(dp.layout, i)) driven[nd++] = i;
  // Road speed seen at the carrier: the undriven wheels' rolling speed over the driven wheels' radius.
  double road = 0.0;
  for (int i = 0; i < kNumWheels; ++i)
    if (!is_driven(dp.layout, i)) road += 0.5 * s.wheel_speed[i] * wheels[i].radius;
  const double carrier = road / wheels[driven[0]].radius;

  gearbox_update(dp, ep, s.gearbox, in, s.engine.speed, carrier, dt);
  const double G = gearbox_ratio(dp, s.gearbox);
  const bool in_gear = s.gearbox.gear != kGearNeutral;
  const bool shifting = s.gearbox.shift_timer > 0.0;
  const double capacity =
      clutch_update(car.clutch, s.clutch, in.clutch, s.engine.speed, in_gear, shifting, dp.shift_time, dt);
  // Torque cut while the gearbox is between gears (an automated shift, or a driver lifting): the engine does not
  // flare to the limiter and dump that energy into the next gear.
  engine_stall_update(ep, s.engine, !in_gear || in.clutch > 0.9);
  const double Te = engine_torque(ep, s.engine, shifting ? 0.0 : in.throttle);
  s.engine_torque = Te;
  const double Ie = ep.inertia;

  std::array<double, kNumWheels> w1{}, resp{};
  s.drive_torque.fill(0.0);
  for (int i = 0; i < kNumWheels; ++i)
    if (!is_driven(dp.layout, i)) w1[i] = solve_wheel_spin(wheels[i], s.wheel_speed[i], 0.0, dt);

  // Losses: eta when the engine drives the wheels, 1/eta when they drive it (overrun).
  const auto eta_for = [&](double tc) { return tc >= 0.0 ? dp.efficiency : 1.0 / dp.efficiency; };
  // The driven wheels' spins for a clutch torque tc: the axle torque eta G tc split by the differential, each
  // wheel solved against its (nonlinear) tire. Leaves w1, resp and T for that torque; returns the carrier speed.
  std::array<double, 2> T{};
  double solved_for = std::nan("");  // the clutch torque w1, resp and T were last solved for
  const auto solve_axle = [&](double tc) {
    solved_for = tc;
    const double Ta = eta_for(tc) * G * tc;
    T = {0.5 * Ta, 0.5 * Ta};
    for (int pass = 0; pass < 2; ++pass) {
      for (int k = 0; k < 2; ++k) {
        const int i = driven[k];
        w1[i] = solve_wheel_spin(wheels[i], s.wheel_speed[i], T[k], dt, &resp[i]);
      }
      const double lim = diff_lock_limit(dp, Ta);
      if (lim <= 0.0 || pass == 1) break;
      const double compliance = resp[driven[0]] + resp[driven[1]];
      if (compliance <= 0.0) break;
      // Torque moved from the faster to the slower side that would equalise them, limited by the clutch pack.
      const double dT = clamp((w1[driven[0]] - w1[driven[1]]) / compliance, -lim, lim);
      T[0] -= dT;
      T[1] += dT;
    }
    return 0.5 * (w1[driven[0]] + w1[driven[1]]);
  };
  double Tc = 0.0;
  bool locked = false;
  if (G != 0.0 && capacity > 0.0) {
    // The clutch torque that leaves engine and carrier turning together at the end of the step:
    //   mismatch(tc) = [w_e + h (Te - tc) / Ie] - G * carrier(tc) = 0,
    // decreasing in tc. Newton from the last step's torque with the wheels' linearised response as the slope,
    // then false position (Illinois) in a bracket: the root is found on the nonlinear wheel solves, because past
    // a tire's peak the linear response under-predicts how far a torque spins the wheel up, and an engine slaved
    // to that over-driven carrier would gain speed from nothing.
    const auto mismatch = [&](double tc) { return s.engine.speed + dt * (Te - tc) / Ie - G * solve_axle(tc); };
    const double tol = 1e-7 * (1.0 + std::fabs(s.engine.speed));  // [rad/s] at the crank
    const auto newton = [&](double x, double fx) {
      const double kc = eta_for(x) * G * G * 0.25 * (resp[driven[0]] + resp[driven[1]]);
      return clamp(x + fx / (dt / Ie + kc), -capacity, capacity);
    };
    double a = clamp(s.clutch_torque, -capacity, capacity), fa = mismatch(a);
    double x = a, fx = fa;
    bool done = std::fabs(fa) <= tol;
    // Newton steps until the root is bracketed (or found); stop at the capacity: beyond it the clutch slips.
    double b = a, fb = fa;
    for (int it = 0; !done && it < 8 && fb * fa > 0.0; ++it) {
      a = b, fa = fb;
      b = newton(a, fa);
      if (b == a) break;  // at the capacity and still short
      fb = mismatch(b);
      x = b, fx = fb;
      done = std::fabs(fb) <= tol;
    }
    if (!done && fb * fa > 0.0) {
      // Not bracketed: either the capacity is not enough (slip) or Newton crept; widen geometrically.
      const double dir = fa > 0.0 ? 1.0 : -1.0;
      double step = std::max(10.0, std::fabs(b - a));
      while (fb * dir > 0.0 && b * dir < capacity) {
        a = b, fa = fb;
        b = clamp(b + dir * step, -capacity, capacity);
        fb = mismatch(b);
        step *= 2.0;
      }
      x = b, fx = fb;
      done = std::fabs(fb) <= tol;
      if (fb * dir > 0.0) done = true, x = dir * capacity;  // even the full capacity does not bring them together
    }
    for (int it = 0, side = 0; !done && it < 50; ++it) {
      x = (a * fb - b * fa) / (fb - fa);
      fx = mismatch(x);
      if (std::fabs(fx) <= tol || std::fabs(b - a) <= 1e-9 * (1.0 + std::fabs(x))) break;
      if (fx * fa > 0.0) {
        a = x, fa = fx;
        if (side == -1) fb *= 0.5;
        side = -1;
      } else {
        b = x, fb = fx;
        if (side == 1) fa *= 0.5;
        side = 1;
      }
    }
    Tc = x;
    locked = std::fabs(x) < capacity || std::fabs(fx) <= tol;
  }
  const double wc = solved_for == Tc ? 0.5 * (w1[driven[0]] + w1[driven[1]]) : solve_axle(Tc);  // for the torque chosen
  s.clutch.locked = locked;
  s.clutch_torque = Tc;
  for (int k = 0; k < 2; ++k) s.drive_torque[driven[k]] = T[k];

  // The engine by its own equation: with the torque found, locked means it equals G * carrier within the
  // tolerance; a carrier the solve could not match (a tire curve folding over) never drags the engine along.
  double we = s.engine.speed + dt * (Te - Tc) / Ie;
  if (locked && std::fabs(we - G * wc) <= 1e-6 * (1.0 + std::fabs(we))) we = G * wc;
  s.engine.speed = std::max(we, 0.0);
  s.wheel_speed = w1;
}

}  // namespace apex
