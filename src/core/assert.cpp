#include "core/assert.h"

#include <cstdio>
#include <cstdlib>

namespace apex {
namespace {
void default_handler(const char* expr, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: assertion failed: %s\n", file, line, expr);
}
AssertHandler g_handler = &default_handler;
}  // namespace

AssertHandler set_assert_handler(AssertHandler handler) {
  AssertHandler old = g_handler;
  g_handler = handler ? handler : &default_handler;
  return old;
}

void assert_fail(const char* expr, const char* file, int line) {
  g_handler(expr, file, line);
  std::abort();  // a handler that wants to continue must throw or longjmp
}

}  // namespace apex
