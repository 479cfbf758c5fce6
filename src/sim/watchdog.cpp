#include "sim/watchdog.h"

#include <cmath>
#include <cstdio>

#include "physics/world.h"
#include "sim/simulation.h"

namespace apex {
namespace {
constexpr double kMaxSpeed = 150.0;          // [m/s] no road car goes faster; a solver explosion does
constexpr double kMaxRotation = 60.0;        // [rad/s] chassis; a car tumbling down a cliff stays below ~20
constexpr double kMaxWheelSpin = 1500.0;     // [rad/s] wheel relative spin (~1700 km/h at the rim)
}  // namespace

uint32_t check_bodies(const std::vector<double>& state, double ground_min_z) {
  for (double v : state)
    if (!std::isfinite(v)) return kStepNonFinite;
  uint32_t s = kStepOk;
  const Vec3 position(state[0], state[1], state[2]), velocity(state[3], state[4], state[5]),
      rotation(state[6], state[7], state[8]);
  if (velocity.norm() > kMaxSpeed || rotation.norm() > kMaxRotation) s |= kStepRunaway;
  if (position.z() < ground_min_z - 5.0) s |= kStepFellOff;
  return s;
}

uint32_t check_state(const PhysicsCar& car, const SimSnapshot& snap, double ground_min_z) {
  uint32_t s = check_bodies(car.state_vector(), ground_min_z);
  if (s & kStepNonFinite) return s;
  for (const auto& w : snap.wheels)
    if (std::fabs(w.spin) > kMaxWheelSpin) s |= kStepRunaway;
  return s;
}

std::string describe_status(uint32_t status, const SimSnapshot& snap) {
  std::string what;
  if (status & kStepNonFinite) what += "non-finite state (NaN or infinity)";
  if (status & kStepRunaway) what += std::string(what.empty() ? "" : ", ") + "runaway state (speed or rotation beyond physical bounds)";
  if (status & kStepFellOff) what += std::string(what.empty() ? "" : ", ") + "car fell below the ground";
  char buf[96];
  std::snprintf(buf, sizeof buf, " at t = %.3f s (speed %.1f m/s)", snap.time, snap.speed);
  return what + buf;
}

}  // namespace apex
