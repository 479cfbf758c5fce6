// Shared by the loader tests: the text of the InputError a call throws.
#pragma once
#include <functional>
#include <string>

#include "core/error.h"

namespace apex::test {

/// Runs f and returns the InputError's text ("" if nothing was thrown).
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace apex::test
