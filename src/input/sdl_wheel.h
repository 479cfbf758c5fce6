// SDL2 joysticks as a wheel set: finds the devices of a WheelMapping by name, reads their axes and buttons into
// RawDeviceInput, follows hot-plugging (a device that appears or disappears is reported, never a crash), and
// opens the force-feedback device's haptic interface when it has one.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "input/haptic.h"
#include "sim/wheel_mapping.h"

namespace apex {

class SdlWheel {
 public:
  /// SDL's joystick, game-controller and haptic subsystems must be initialised (SDL_Init).
  explicit SdlWheel(const WheelMapping& m);
  ~SdlWheel();
  SdlWheel(const SdlWheel&) = delete;
  SdlWheel& operator=(const SdlWheel&) = delete;

  /// Handles device added/removed events (call with every SDL event) and re-binds devices by name.
  void handle_event(const void* sdl_event);
  /// Current raw state (unplugged devices read as centred/released).
  RawDeviceInput read() const;
  bool connected(int device) const;
  /// Messages since the last call: "connected: NAME", "disconnected: NAME", "no device matches \"X\"".
  std::vector<std::string> take_messages();
  /// The force-feedback device (a stand-in that reports "not supported" when there is none).
  HapticDevice& haptic();

 private:
  void bind();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace apex
