// The joysticks taking part in a calibration: every attached one whose SDL name contains a filter (all by
// default), opened for as long as the set lives, their axes read as one vector in device order (what
// calibrate_wheel and the calibration screen read). SDL's joystick subsystem must be initialised.
#pragma once
#include <string>
#include <vector>

#include "input/calibrate.h"

struct _SDL_Joystick;

namespace apex {

class JoystickSet {
 public:
  explicit JoystickSet(const std::string& filter = "");
  ~JoystickSet();
  JoystickSet(const JoystickSet&) = delete;
  JoystickSet& operator=(const JoystickSet&) = delete;

  bool empty() const { return js_.empty(); }
  const std::vector<CalibrationDevice>& devices() const { return devices_; }
  /// Every device's raw axes, concatenated in the order of devices() (fresh: updates SDL's joystick state).
  std::vector<double> read_axes() const;

 private:
  std::vector<_SDL_Joystick*> js_;
  std::vector<CalibrationDevice> devices_;
};

}  // namespace apex
