#include "app/interrupt.h"

#include <atomic>
#include <csignal>

namespace apex {
namespace {

std::atomic<int> g_signal{0};
extern "C" void on_signal(int s) { g_signal = s; }
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
void (*g_previous[3])(int) = {SIG_DFL, SIG_DFL, SIG_DFL};

}  // namespace

InterruptScope::InterruptScope() {
  g_signal = 0;
  for (int i = 0; i < 3; ++i) g_previous[i] = std::signal(kSignals[i], on_signal);
}

InterruptScope::~InterruptScope() {
  for (int i = 0; i < 3; ++i) std::signal(kSignals[i], g_previous[i]);
}

bool InterruptScope::requested() { return g_signal.load() != 0; }

int InterruptScope::exit_code() { return g_signal.load() ? 128 + g_signal.load() : 0; }

const char* InterruptScope::signal_name() {
  switch (g_signal.load()) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "";
  }
}

}  // namespace apex
