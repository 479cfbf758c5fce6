// The one place the renderer includes the GL loader, and the error type every GL resource throws.
#pragma once
#include <GL/glew.h>

#include <stdexcept>
#include <string>

namespace apex {

/// A renderer resource could not be created: a shader file missing or failing to compile (with the GL log),
/// an incomplete framebuffer. Caught by `apex drive` and reported with exit code 2.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace apex
