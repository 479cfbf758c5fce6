// Dear ImGui on an apex Window: the context and its SDL2 + OpenGL 3 backends, created and destroyed together.
// The HUD, the pause menu and the calibration screen draw through it.
#pragma once
#include <SDL.h>

#include "platform/window.h"

namespace apex {

class ImGuiLayer {
 public:
  explicit ImGuiLayer(Window& window);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  /// Passes an SDL event to ImGui (mouse, keys, text).
  void process(const SDL_Event& e);
  /// Starts a frame (ImGui::NewFrame); draw with ImGui calls, then end_frame().
  void begin_frame();
  /// Renders the frame's draw lists into the bound framebuffer.
  void end_frame();
};

}  // namespace apex
