// A steering wheel, pedals and shifter as numbers: which device axis or button is which control, calibrated
// ranges, dead zones and curves, and the mapping from raw device values to DriverInputs. Plain data and pure
// functions: the SDL side (src/input) only fills RawDeviceInput. Loaded from params/input/wheel.toml.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "vehicle/driver_inputs.h"
#include "sim/force_feedback.h"

namespace apex {

/// The steering axis: raw values at full left, centre and full right (calibration), rim rotation lock to lock.
struct SteeringAxis {
  int device = 0, axis = 0;
  double left = -32768, center = 0, right = 32767;  ///< raw device values
  double rotation = 900.0 * 3.14159265358979323846 / 180.0;  ///< [rad] lock to lock (900 deg: +-450 deg)
  double dead_zone = 0.0;  ///< [-] of half travel around the centre
  double gamma = 1.0;      ///< [-] response curve exponent (1 linear, > 1 finer near the centre)
  bool invert = false;
};

/// A pedal axis: raw values released and fully pressed (calibration; pressed < released for inverted pedals).
struct PedalAxis {
  bool present = false;
  int device = 0, axis = 0;
  double released = -32768, pressed = 32767;
  double dead_zone = 0.0;  ///< [-] of travel ignored at the released end
  double gamma = 1.0;
  bool invert = false;
};

struct ButtonRef {
  int device = -1, button = -1;  ///< device -1: not mapped
  bool mapped() const { return device >= 0 && button >= 0; }
};

struct WheelMapping {
  std::vector<std::string> devices;  ///< device name patterns (substring of the SDL name, "" = any joystick)
  SteeringAxis steering;
  PedalAxis throttle, brake, clutch;
  bool combined_pedals = false;      ///< throttle and brake on one axis: `throttle` describes it, brake the other half
  ButtonRef shift_up, shift_down, horn, handbrake, reset, restart;
  std::array<ButtonRef, 7> h_gears;  ///< H-pattern: reverse, then gears 1..6; unmapped slots stay -1
  int ffb_device = -1;               ///< index into devices, -1 = no force feedback
  FfbParams ffb;
};

/// Raw state of the configured devices, indexed as WheelMapping::devices.
struct RawDeviceInput {
  std::vector<std::vector<double>> axes;  ///< [device][axis] raw value
  std::vector<std::vector<bool>> buttons; ///< [device][button]
  double axis(int d, int a) const;        ///< NaN if absent (unplugged): pedals read released, steering centred
  bool button(int d, int b) const;
};

/// Edge detection for sequential shift buttons between calls.
struct WheelMapState {
  bool shift_up = false, shift_down = false;
  bool reset = false, restart = false;  ///< wheel_commands' buttons as last read
};

/// What the wheel's reset and restart buttons ask for, on their press (edges, as the shift buttons).
struct WheelCommands {
  bool reset = false;    ///< back on four wheels where the car last stood
  bool restart = false;  ///< back to where the drive began
};
WheelCommands wheel_commands(const WheelMapping& m, const RawDeviceInput& raw, WheelMapState& state);

/// Normalised steering [-1 .. 1], positive = rim turned left.
double steering_position(const SteeringAxis& s, double raw);
/// Normalised pedal travel [0 .. 1].
double pedal_position(const PedalAxis& p, double raw);

/// The driver's inputs: steering_wheel_angle (rim angle 1:1, half the rotation at full lock), pedals, handbrake,
/// shift requests on button presses (edges), an H-pattern gear while its button is held (neutral when none is).
DriverInputs map_wheel(const WheelMapping& m, const RawDeviceInput& raw, WheelMapState& state, bool automatic);

}  // namespace apex
