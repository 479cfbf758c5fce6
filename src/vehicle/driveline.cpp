#include "vehicle/driveline.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/math.h"
#include "vehicle/differential.h"

namespace apex {

bool is_driven(DriveLayout layout, int wheel) {
  return layout == DriveLayout::kRear ? !is_front(wheel) : is_front(wheel);
}

double solve_wheel_spin(const WheelSpinInput& w, double omega0, double drive_torque, double dt, double* response,
                        WheelSpinCache* cache) {
  // Backward Euler for the wheel's spin: g(w1) + Tf sgn(w1) = 0 with
  //   g(w) = I (w - w0)/h + b w - T + R Fx(w),
  // brakes and rolling resistance Tf being Coulomb friction (sgn(0) is anything in [-1, 1]: the wheel can be held).
  // The tire curve saturates and falls past its peak, so plain Newton overshoots from one side of the grip region
  // to the other (a wheel spinning down at 30 Hz then oscillated by +-25 rad/s per step). Instead: Newton steps
  // kept inside a bracket of the root, bisection as the fallback (Numerical Recipes' rtsafe).
  const double Ih = w.inertia / dt;
  auto g = [&](double x, double fx) { return Ih * (x - omega0) + w.viscous * x - drive_torque + w.radius * fx; };
  double fx_held = cache ? cache->fx_held : std::nan("");
  if (std::isnan(fx_held)) fx_held = w.fx(0.0, nullptr);
  if (cache) cache->fx_held = fx_held;
  const auto done = [&](double x, double r) {
    if (response) *response = r;
    if (cache) cache->omega = x, cache->torque = drive_torque, cache->response = r;
    return x;
  };
  const double Tf = w.friction_torque;
  const double g0 = g(0.0, fx_held);
  if (std::fabs(g0) <= Tf) return done(0.0, 0.0);  // held at rest relative to the chassis by brakes / rolling resistance
  // The root lies where h = g + c changes sign: c = +Tf for w1 > 0 (h(0) < 0), c = -Tf for w1 < 0 (h(0) > 0).
  const bool positive = g0 < 0.0;
  const double c = positive ? Tf : -Tf;
  // h and its slope: the tire's own dFx/dw where it gives one (one evaluation an iteration, quadratic
  // convergence), else NaN.
  auto h = [&](double x, double* dh) {
    double dfx = 0.0;
    const double hx = g(x, w.fx(x, &dfx)) + c;
    *dh = Ih + w.viscous + w.radius * dfx;
    return hx;
  };
  auto central_slope = [&](double x) {
    const double d = std::max(1e-3, 1e-4 * std::fabs(x));
    return Ih + w.viscous + w.radius * (w.fx(x + d, nullptr) - w.fx(x - d, nullptr)) / (2.0 * d);
  };
  // Invariant: h(lo) <= 0 <= h(hi). h(0) gives one end; the other is found by the iterates themselves (an
  // unbounded end is pushed out by doubling steps while Newton cannot be used), no evaluation spent on it.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double lo = positive ? 0.0 : -kInf, hi = positive ? kInf : 0.0;
  double step = std::max(1.0, 0.1 * std::fabs(omega0));
  // Start: this wheel's last root in this step moved by its response to the new torque, else the last step's spin.
  double x = cache && !std::isnan(cache->omega) ? cache->omega + cache->response * (drive_torque - cache->torque)
                                                 : omega0;
  if (!(x > lo && x < hi)) x = positive ? std::max(omega0, 0.0) + step : std::min(omega0, 0.0) - step;
  // Slopes where the tire has none: the secant of the last two iterates (one tire evaluation an iteration),
  // central differences for the first step and when the secant is unusable.
  double x_prev = 0.0, h_prev = 0.0, dh = 0.0;
  bool have_prev = false;
  for (int it = 0; it < 60; ++it) {
    double dh_tire = 0.0;
    const double hx = h(x, &dh_tire);
    if (!std::isnan(dh_tire)) {
      dh = dh_tire;
    } else {
      if (have_prev && x != x_prev) dh = (hx - h_prev) / (x - x_prev);
      if (!have_prev || !(dh > 0.0)) dh = central_slope(x);
    }
    if (std::fabs(hx) < 1e-7 * (Ih + 1.0)) break;
    (hx < 0.0 ? lo : hi) = x;
    double xn = dh > 0.0 ? x - hx / dh : std::nan("");
    if (!(xn > lo && xn < hi)) {  // Newton left the bracket: bisect, or push the open end out
      if (std::isfinite(lo) && std::isfinite(hi)) {
        xn = 0.5 * (lo + hi);
      } else {
        xn = positive ? lo + step : hi - step;
        step *= 2.0;
      }
    }
    if (std::fabs(xn - x) < 1e-10 * (1.0 + std::fabs(x))) { x = xn; break; }
    x_prev = x, h_prev = hx, have_prev = true;
    x = xn;
  }
  // The response d(w1)/dT on the rising part of the curve, from the last slope (the tire's, or the converged
  // secant's: the iterates end a fraction of a rad/s apart).
  const double tire = dh - Ih - w.viscous;  // R dFx/dw
  return done(x, 1.0 / (Ih + w.viscous + std::max(0.0, tire)));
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
  std::array<WheelSpinCache, kNumWheels> cache{};  // each wheel's held force and last root, for its next solve
  s.drive_torque.fill(0.0);
  for (int i = 0; i < kNumWheels; ++i)
    if (!is_driven(dp.layout, i)) w1[i] = solve_wheel_spin(wheels[i], s.wheel_speed[i], 0.0, dt, nullptr, &cache[i]);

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
        w1[i] = solve_wheel_spin(wheels[i], s.wheel_speed[i], T[k], dt, &resp[i], &cache[i]);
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
