// The SDL2 window and its OpenGL 3.3 core context (GLEW-loaded). Offscreen mode uses SDL's offscreen video
// driver (EGL, no display), which is how tests and `apex drive --offscreen` see the picture.
#pragma once
#include <SDL.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace apex {

/// Window or GL context creation failed; the message says which step and SDL's or GLEW's reason.
class PlatformError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct WindowOptions {
  int width = 1280, height = 720;  ///< [px] initial drawable size
  bool offscreen = false;          ///< SDL_VIDEODRIVER=offscreen (EGL), no display needed
  bool vsync = true;
  bool fullscreen = false;
  std::string title = "apex";
};

/// True when a window can be opened on a display (X11 DISPLAY or WAYLAND_DISPLAY set).
bool display_available();

class Window {
 public:
  explicit Window(const WindowOptions& options);  ///< throws PlatformError
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  SDL_Window* sdl() const { return window_; }
  SDL_GLContext gl_context() const { return context_; }
  int width() const;   ///< [px] drawable
  int height() const;  ///< [px] drawable
  bool offscreen() const { return offscreen_; }
  void toggle_fullscreen();
  void set_vsync(bool on);
  void swap();
  /// The back buffer as RGBA8, top row first (call before swap()).
  std::vector<uint8_t> read_back() const;
  /// Writes the back buffer as PNG; returns false (with the reason in `error`) if it cannot.
  bool save_png(const std::string& path, std::string& error) const;

 private:
  SDL_Window* window_ = nullptr;
  SDL_GLContext context_ = nullptr;
  bool offscreen_ = false;
  bool fullscreen_ = false;
};

}  // namespace apex
