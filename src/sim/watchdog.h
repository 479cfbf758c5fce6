// Watchdog: NaN or runaway state, or a car below the ground, is a status flag with a clear message, never a
// silent garbage trajectory.
#pragma once
#include <cstdint>
#include <string>

namespace apex {

class PhysicsWorld;
struct SimSnapshot;

/// Status flags (StepStatus) for the current state.
uint32_t check_state(const PhysicsWorld& world, const SimSnapshot& snap, double ground_min_z);
/// Words for a status, e.g. "non-finite state (NaN) at t = 3.210 s".
std::string describe_status(uint32_t status, const SimSnapshot& snap);

}  // namespace apex
