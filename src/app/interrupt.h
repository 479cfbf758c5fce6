// Ctrl-C (SIGINT), SIGTERM (kill, a job scheduler's stop) and SIGHUP (a closed terminal) end a long run the same
// way: the loop polls requested(), closes its files (every complete row kept), prints its summary and exits with
// 128 + the signal's number (130, 143, 129). While a scope lives the three signals only set a flag.
#pragma once

namespace apex {

class InterruptScope {
 public:
  InterruptScope();   ///< clears the flag and installs the handlers
  ~InterruptScope();  ///< restores the previous handlers
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
  static bool requested();
  static int exit_code();       ///< 128 + the signal received (0 if none)
  static const char* signal_name();  ///< "SIGINT", "SIGTERM", "SIGHUP" or "" if none
};

}  // namespace apex
