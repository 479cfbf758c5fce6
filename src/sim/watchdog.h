// Watchdog: NaN or runaway state, or a car below the ground, is a status flag with a clear message, never a
// silent garbage trajectory.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace apex {

class PhysicsCar;
struct SimSnapshot;

/// Status flags from the bodies alone: a PhysicsCar::state_vector() layout (chassis first). Non-finite values,
/// chassis speed or rotation beyond physical bounds, chassis 5 m below ground_min_z [m].
uint32_t check_bodies(const std::vector<double>& state, double ground_min_z);
/// Status flags (StepStatus) for the current state: check_bodies plus the driveline's wheel spins.
uint32_t check_state(const PhysicsCar& car, const SimSnapshot& snap, double ground_min_z);
/// Words for a status, e.g. "non-finite state (NaN) at t = 3.210 s".
std::string describe_status(uint32_t status, const SimSnapshot& snap);

}  // namespace apex
