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
  // g(w1) = I (w1 - w0)/h + b w1 - T + R Fx(w1) + Tf sgn(w1) = 0, Fx linearised at the iterate wk.
  double wk = omega0;
  double A = w.inertia / dt + w.viscous;
  bool held = false;
  for (int it = 0; it < 3; ++it) {
    const double f = w.fx(wk);
    const double d = std::max(1e-3, 1e-4 * std::fabs(wk));
    // Only the rising part of the curve stiffens the wheel; past the peak the slope is dropped (A >= I/h), which
    // keeps the solve a contraction.
    const double J = std::max(0.0, (w.fx(wk + d) - w.fx(wk - d)) / (2.0 * d));
    A = w.inertia / dt + w.viscous + w.radius * J;
    // Residual at w1 = 0 without friction, then the Coulomb cases.
    const double r0 = -w.inertia * omega0 / dt - drive_torque + w.radius * (f - J * wk);
    double w1;
    if (std::fabs(r0) <= w.friction_torque) { w1 = 0.0; held = true; }
    else if (r0 < 0.0) { w1 = -(r0 + w.friction_torque) / A; held = false; }
    else { w1 = -(r0 - w.friction_torque) / A; held = false; }
    if (std::fabs(w1 - wk) < 1e-9) { wk = w1; break; }
    wk = w1;
  }
  if (response) *response = held ? 0.0 : 1.0 / A;
  return wk;
}

void driveline_step(const CarParams& car, DrivelineState& s, const DriverInputs& in,
                    const std::array<WheelSpinInput, kNumWheels>& wheels, double dt) {
  const DrivelineParams& dp = car.driveline;
  const EngineParams& ep = car.engine;
  std::array<int, 2> driven{};
  int nd = 0;
  for (int i = 0; i < kNumWheels; ++i)
    if (is_driven(dp.layout, i)) driven[nd++] = i;
  const double carrier = 0.5 * (s.wheel_speed[driven[0]] + s.wheel_speed[driven[1]]);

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

  // Free response of the driven wheels (no clutch torque), and their compliance to axle torque.
  for (int k = 0; k < 2; ++k) {
    const int i = driven[k];
    w1[i] = solve_wheel_spin(wheels[i], s.wheel_speed[i], 0.0, dt, &resp[i]);
  }
  double Tc = 0.0, eta = dp.efficiency;
  bool locked = false;
  if (G != 0.0 && capacity > 0.0) {
    const double wc_free = 0.5 * (w1[driven[0]] + w1[driven[1]]);
    // Engine speed change per N m of clutch torque: -h/Ie; carrier (seen at the crank) per N m: kc. Solved for
    // drive first; if the engine turns out to be driven (overrun), again with the overrun loss factor.
    auto clutch_need = [&](double e) {
      const double kc = e * G * G * 0.25 * (resp[driven[0]] + resp[driven[1]]);
      return (s.engine.speed + dt * Te / Ie - G * wc_free) / (dt / Ie + kc);
    };
    double need = clutch_need(eta);
    if (need < 0.0) {
      eta = 1.0 / dp.efficiency;
      need = clutch_need(eta);
    }
    Tc = clamp(need, -capacity, capacity);
    locked = std::fabs(need) <= capacity;
  }
  s.clutch.locked = locked;
  s.clutch_torque = Tc;

  // Axle torque through the gearbox, split by the differential.
  const double Ta = eta * G * Tc;
  std::array<double, 2> T = {0.5 * Ta, 0.5 * Ta};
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
  for (int k = 0; k < 2; ++k) s.drive_torque[driven[k]] = T[k];

  double we = s.engine.speed + dt * (Te - Tc) / Ie;
  if (locked) we = G * 0.5 * (w1[driven[0]] + w1[driven[1]]);
  s.engine.speed = std::max(we, 0.0);
  s.wheel_speed = w1;
}

}  // namespace apex
