// Interactive wheel calibration: the driver centres the wheel, turns it to both locks and presses each pedal;
// the axes that moved most become steering and pedals, with their raw ranges. The prompts go through an
// interface so the same steps run in the terminal (apex calibrate) and can be scripted in tests.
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

/// Runs the steps against `read_axes` (the device's current raw axis values, refreshed on each call) and returns
/// `base` with device 0 named `device_name` and the steering, throttle, brake and (if not skipped) clutch axes
/// calibrated on it; other devices, buttons and force feedback are kept from `base`. Pedals on a separate device
/// are not calibrated here (edit their ranges in the file). Throws InputError when the wheel did not move,
/// or a pedal moved the steering axis.
WheelMapping calibrate_wheel(CalibrationPrompter& prompter, const std::function<std::vector<double>()>& read_axes,
                             const std::string& device_name, WheelMapping base);

}  // namespace apex
