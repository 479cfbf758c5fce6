#include "physics/ode_library.h"

#include <ode/ode.h>

namespace apex::physics {
namespace {
struct OdeLibrary {
  OdeLibrary() { dInitODE2(0); }
  ~OdeLibrary() { dCloseODE(); }
};
}  // namespace

void ensure_ode_initialised() { static OdeLibrary lib; }

}  // namespace apex::physics
