// Interactive wheel calibration: the driver centres the wheel, turns it to both locks and presses each pedal;
// the axes that moved most (on any of the devices) become steering and pedals, with their raw ranges. The
// prompts go through an interface so the same steps run in the terminal (apex calibrate), in the window
// (ui/calibration_screen.h) and scripted in tests.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "sim/wheel_mapping.h"

namespace apex {

class CalibrationPrompter {
 public:
  virtual ~CalibrationPrompter() = default;
  /// Shows an instruction and waits until the driver confirms; false = skip this step (optional pedals only).
  virtual bool confirm(const std::string& instruction, bool optional) = 0;
};

/// A joystick taking part in the calibration: SDL's name and how many axes it has.
struct CalibrationDevice {
  std::string name;
  int axes = 0;
};

/// Runs the steps against `read_axes`: the current raw axis values of every device in `devices`, concatenated
/// in that order, refreshed on each call. At each step the axis that moved most, on whichever device, is taken,
/// so a wheel with its pedals on another USB device calibrates in one go. Returns `base` with the steering,
/// throttle, brake and (if not skipped) clutch axes calibrated; its device list is the steering device, then the
/// pedals' devices, then base's other devices. Buttons, the H-shifter and force feedback stay with their device:
/// a base device whose name pattern matches a calibrated device's name becomes that device, any other is kept.
/// Throws InputError when the wheel did not move, or a pedal moved the steering axis.
WheelMapping calibrate_wheel(CalibrationPrompter& prompter, const std::function<std::vector<double>()>& read_axes,
                             const std::vector<CalibrationDevice>& devices, WheelMapping base);

}  // namespace apex
