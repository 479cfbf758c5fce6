// dInitODE2 / dCloseODE exactly once per process (ODE segfaults in trimesh collision without dInitODE2).
#pragma once

namespace apex::physics {

/// Initialises ODE on first call; ODE is closed at process exit. ODE's error and debug handlers then throw
/// apex::PhysicsEngineError instead of aborting, and its messages print once each as apex warnings.
void ensure_ode_initialised();

}  // namespace apex::physics
