// Wheel calibration inside the window: the steps of input/calibrate.h as an ImGui panel, with every raw axis of
// the devices (wheel, pedals) as a live bar (the axis that moved most from the centred rest is highlighted, so the driver sees the
// wheel and pedals being read). A button on the wheel (any joystick button), Enter or the panel's Confirm button
// confirms a step; S or Skip skips an optional one; Esc, Cancel or closing the window stops the calibration
// with InputError "calibration cancelled". Used by `apex calibrate --window` and by the pause menu of
// `apex drive`.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "input/calibrate.h"
#include "platform/window.h"
#include "ui/imgui_layer.h"

namespace apex {

class WindowPrompter final : public CalibrationPrompter {
 public:
  /// `read_axes` returns the raw axes (SDL's -32768 .. 32767) of `devices`, concatenated in that order, for
  /// the bars (the same reader calibrate_wheel gets).
  WindowPrompter(Window& window, ImGuiLayer& ui, std::function<std::vector<double>()> read_axes,
                 std::vector<CalibrationDevice> devices);

  bool confirm(const std::string& instruction, bool optional) override;

  /// Called at the start of every frame of a step (before events are read) with the step's instruction and
  /// the frame number within the step: tests turn a virtual wheel and press its buttons here.
  std::function<void(const std::string& instruction, int frame)> before_frame;
  /// Called after the panel is drawn, before the buffers swap (a screenshot sees the panel).
  std::function<void(const std::string& instruction, int frame)> after_draw;

  int steps_shown() const { return step_; }
  /// The axis highlighted in the last frame drawn (-1: none moved from rest by more than an eighth of travel).
  int highlighted_axis() const { return highlighted_; }

 private:
  Window& window_;
  ImGuiLayer& ui_;
  std::function<std::vector<double>()> read_axes_;
  std::vector<CalibrationDevice> devices_;
  std::vector<double> rest_;
  int step_ = 0, highlighted_ = -1;
};

}  // namespace apex
