#include "physics/ode_library.h"

#include <ode/ode.h>

#include <cstdarg>
#include <cstdio>
#include <mutex>
#include <set>
#include <string>

#include "core/error.h"

namespace apex::physics {
namespace {

std::string format(const char* msg, va_list ap) {
  char buf[512];
  std::vsnprintf(buf, sizeof buf, msg ? msg : "", ap);
  return buf;
}

// ODE's error (dError) and debug (dDebug: its internal assertions) handlers: ODE aborts when they return, so they
// throw apex's own error, which the command-line boundary reports. apex checks what ODE would refuse before ODE
// sees it (the loaders' physical bounds, the watchdog's NaN check), so reaching here is a bug in apex.
extern "C" [[noreturn]] void on_ode_error(int num, const char* msg, va_list ap) {
  throw PhysicsEngineError("the physics engine (ODE) stopped on error " + std::to_string(num) + ": " + format(msg, ap));
}
extern "C" [[noreturn]] void on_ode_debug(int num, const char* msg, va_list ap) {
  throw PhysicsEngineError("the physics engine (ODE) failed its internal check " + std::to_string(num) + ": " +
                           format(msg, ap));
}
// Messages (warnings ODE continues after) once per message number, in apex's words.
extern "C" void on_ode_message(int num, const char* msg, va_list ap) {
  static std::mutex m;
  static std::set<int> seen;
  const std::lock_guard<std::mutex> lock(m);
  if (!seen.insert(num).second) return;
  std::fprintf(stderr, "apex: warning: physics engine: %s (once)\n", format(msg, ap).c_str());
}

struct OdeLibrary {
  OdeLibrary() {
    dSetErrorHandler(on_ode_error);
    dSetDebugHandler(on_ode_debug);
    dSetMessageHandler(on_ode_message);
    dInitODE2(0);
  }
  ~OdeLibrary() { dCloseODE(); }
};

}  // namespace

void ensure_ode_initialised() { static OdeLibrary lib; }

}  // namespace apex::physics
