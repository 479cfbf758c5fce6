// SDL2 + GLEW context set-up: a 3.3 core context (tested on Mesa llvmpipe, GLX and EGL).
#include "platform/window.h"

#include <GL/glew.h>

// stb_image_write compiled here with internal linkage: the PNG writer is this tree's, not the exported copy another
// loaded library may bring (libdraco bundles one).
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wpedantic"
#include <stb_image_write.h>
#pragma GCC diagnostic pop

#include <algorithm>
#include <cstdlib>

#if defined(__SANITIZE_ADDRESS__)
#include <dlfcn.h>
#include <link.h>
#define APEX_PIN_LIBRARIES 1
#endif

namespace apex {
namespace {

#ifdef APEX_PIN_LIBRARIES
// AddressSanitizer builds only: pins every library loaded so far (the GL driver, libdbus and the rest that SDL and
// libglvnd load for a context), so that their unloading at exit does not hide from LeakSanitizer the memory they
// still reference; it would report that memory as leaked, with no frame it could name. Nothing of apex is hidden.
void pin_loaded_libraries() {
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void*) {
        if (info->dlpi_name && *info->dlpi_name) dlopen(info->dlpi_name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
        return 0;
      },
      nullptr);
}
#endif

}  // namespace

bool display_available() {
  const char* x = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (w && *w);
}

Window::Window(const WindowOptions& o) : offscreen_(o.offscreen), fullscreen_(o.fullscreen) {
  if (o.offscreen) setenv("SDL_VIDEODRIVER", "offscreen", 1);
  // A DISPLAY naming no X server that answers made SDL fall back to a driver that shows nothing (offscreen):
  // a window nobody can see, waiting for keys nobody can press. With only DISPLAY set, SDL is asked for X11
  // alone, and a fallback that shows nothing is refused either way.
  const char* x = std::getenv("DISPLAY");
  const char* wl = std::getenv("WAYLAND_DISPLAY");
  const bool x_only = !o.offscreen && !std::getenv("SDL_VIDEODRIVER") && x && *x && !(wl && *wl);
  if (x_only) SDL_SetHint(SDL_HINT_VIDEODRIVER, "x11");
  const std::string no_display = "start the X server, or render without one: apex drive --offscreen --frames 60 "
                                 "--screenshot shots/";
  if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_EVENTS) != 0) {
    if (x_only) throw PlatformError("no X server answers at DISPLAY=" + std::string(x) + "; " + no_display);
    throw PlatformError(std::string("SDL_Init(video) failed: ") + SDL_GetError());
  }
  const std::string driver = SDL_GetCurrentVideoDriver() ? SDL_GetCurrentVideoDriver() : "";
  if (!o.offscreen && (driver == "offscreen" || driver == "dummy" || driver == "evdev")) {
    SDL_QuitSubSystem(SDL_INIT_VIDEO | SDL_INIT_EVENTS);
    throw PlatformError("no display answers (SDL fell back to its \"" + driver + "\" driver, which shows nothing); " +
                        no_display);
  }
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 24);
  Uint32 flags = SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE;
  if (o.fullscreen) flags |= SDL_WINDOW_FULLSCREEN_DESKTOP;
  window_ = SDL_CreateWindow(o.title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, o.width, o.height, flags);
  if (!window_) {
    const std::string why = SDL_GetError();
    SDL_QuitSubSystem(SDL_INIT_VIDEO | SDL_INIT_EVENTS);
    throw PlatformError("SDL_CreateWindow failed: " + why);
  }
  context_ = SDL_GL_CreateContext(window_);
#ifdef APEX_PIN_LIBRARIES
  pin_loaded_libraries();  // the driver is loaded now, whether or not it gave a context
#endif
  if (!context_) {
    const std::string why = SDL_GetError();
    SDL_DestroyWindow(window_);
    SDL_QuitSubSystem(SDL_INIT_VIDEO | SDL_INIT_EVENTS);
    throw PlatformError("OpenGL 3.3 core context failed: " + why);
  }
  glewExperimental = GL_TRUE;
  const GLenum e = glewInit();
  // Debian's GLEW is GLX-only: under EGL it reports GLEW_ERROR_NO_GLX_DISPLAY but has loaded every entry point.
  if (e != GLEW_OK && !(e == GLEW_ERROR_NO_GLX_DISPLAY && glGenVertexArrays)) {
    SDL_GL_DeleteContext(context_);
    SDL_DestroyWindow(window_);
    SDL_QuitSubSystem(SDL_INIT_VIDEO | SDL_INIT_EVENTS);
    throw PlatformError(std::string("glewInit failed: ") + reinterpret_cast<const char*>(glewGetErrorString(e)));
  }
  while (glGetError() != GL_NO_ERROR) {
  }
  set_vsync(o.vsync);
}

Window::~Window() {
  if (context_) SDL_GL_DeleteContext(context_);
  if (window_) SDL_DestroyWindow(window_);
  SDL_QuitSubSystem(SDL_INIT_VIDEO | SDL_INIT_EVENTS);  // not SDL_Quit: joysticks opened by others stay valid
}

int Window::width() const {
  int w = 0, h = 0;
  SDL_GL_GetDrawableSize(window_, &w, &h);
  return w;
}

int Window::height() const {
  int w = 0, h = 0;
  SDL_GL_GetDrawableSize(window_, &w, &h);
  return h;
}

void Window::toggle_fullscreen() {
  fullscreen_ = !fullscreen_;
  SDL_SetWindowFullscreen(window_, fullscreen_ ? SDL_WINDOW_FULLSCREEN_DESKTOP : 0);
}

void Window::set_vsync(bool on) {
  // Adaptive vsync first (tears only when late), then plain; ignore failure (offscreen has no vsync).
  if (on && SDL_GL_SetSwapInterval(-1) == 0) return;
  SDL_GL_SetSwapInterval(on ? 1 : 0);
}

void Window::swap() { SDL_GL_SwapWindow(window_); }

std::vector<uint8_t> Window::read_back() const {
  const int w = width(), h = height();
  std::vector<uint8_t> px(static_cast<size_t>(w) * h * 4), flipped(px.size());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  for (int y = 0; y < h; ++y)  // GL rows start at the bottom
    std::copy_n(px.begin() + static_cast<long>(y) * w * 4, w * 4, flipped.begin() + static_cast<long>(h - 1 - y) * w * 4);
  for (size_t i = 3; i < flipped.size(); i += 4) flipped[i] = 255;
  return flipped;
}

bool Window::save_png(const std::string& path, std::string& error) const {
  const std::vector<uint8_t> px = read_back();
  if (!stbi_write_png(path.c_str(), width(), height(), 4, px.data(), width() * 4)) {
    error = path + ": cannot write PNG (missing folder or no permission)";
    return false;
  }
  return true;
}

}  // namespace apex
