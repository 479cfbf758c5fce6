// Programmer-error checks. On in Debug and RelWithDebInfo (and whenever APEX_ENABLE_ASSERT is defined), with a
// replaceable handler so tests can trap a failure. Never use for input validation: that is io/'s job.
#pragma once

namespace apex {

using AssertHandler = void (*)(const char* expr, const char* file, int line);
/// Installs a handler; returns the previous one. The default prints and aborts.
AssertHandler set_assert_handler(AssertHandler handler);
[[noreturn]] void assert_fail(const char* expr, const char* file, int line);

}  // namespace apex

#if !defined(NDEBUG) || defined(APEX_ENABLE_ASSERT)
#define APEX_ASSERT(cond) ((cond) ? (void)0 : ::apex::assert_fail(#cond, __FILE__, __LINE__))
#else
#define APEX_ASSERT(cond) ((void)0)
#endif
