// Driving with keys: digital keys become smooth inputs a car can be driven with. The steering wheel turns at a
// rate that falls with speed (full lock quickly when parking, small corrections at 200 km/h) and returns to
// centre when released; pedals ramp. Plain logic: the window maps its key events to KeyActions (bindings in
// params/input/keyboard.toml, io/keyboard_loader.h).
#pragma once
#include <string>
#include <vector>

#include "vehicle/driver_inputs.h"

namespace apex {

/// The bindable actions, in the order of kKeyActionNames.
enum KeyAction : int {
  kActThrottle, kActBrake, kActSteerLeft, kActSteerRight, kActShiftUp, kActShiftDown, kActHorn, kActHandbrake,
  kActClutch, kActReset, kActCameraCycle, kActToggleGearbox, kActPause, kActMouseLook, kActCameraForward,
  kActCameraBack, kActCameraLeft, kActCameraRight,
  // Replay playback (apex drive --replay), where the driving keys do nothing: optional in keyboard.toml.
  kActReplayPause, kActReplaySlower, kActReplayFaster, kActReplayBack, kActReplayForward, kActReplayBackLong,
  kActReplayForwardLong, kActReplayPreviousLap, kActReplayNextLap, kActReplayPreviousCar, kActReplayNextCar,
  // Back to where the drive began, at rest (the next run of a point-to-point road); optional too.
  kActRestart,
  kNumKeyActions
};
extern const char* const kKeyActionNames[kNumKeyActions];  ///< "throttle", "brake", ... (keyboard.toml keys)
/// The first action a keyboard.toml may leave out (the replay keys and restart): those take kDefaultOptionalKeys.
inline constexpr int kFirstOptionalKeyAction = kActReplayPause;
/// The optional actions' default SDL key names, from kActReplayPause on.
extern const char* const kDefaultOptionalKeys[kNumKeyActions - kFirstOptionalKeyAction];

struct KeyboardSteering {
  double rate_standstill = 540.0 * 3.14159265358979323846 / 180.0;  ///< [rad/s] rim rate at rest
  double rate_half_speed = 20.0;   ///< [m/s] speed at which the rim rate has halved: rate = r0 / (1 + v / this)
  double return_rate = 2.0;        ///< [-] centring speed as a multiple of the turning rate
  double lock = 450.0 * 3.14159265358979323846 / 180.0;  ///< [rad] rim angle at full lock (the car's lock)
  double pedal_rate = 4.0;         ///< [1/s] pedal travel per second (full in 0.25 s)
};

struct KeyBindings {
  std::vector<std::string> keys[kNumKeyActions];  ///< SDL key names per action (several allowed)
  std::vector<int> lines[kNumKeyActions];          ///< source line of each name (for error messages)
  KeyboardSteering steering;
  std::string file;                                ///< the file they came from
};

/// What the D position of an automatic does: with the automatic shifter on, the box in neutral and the throttle
/// pressed (and no shift asked for), select first. `current_gear` is the car's gear (SimSnapshot::gear). Applied
/// to the merged keyboard and wheel inputs, so pressing the throttle pulls away without a shift key.
inline void engage_first_from_neutral(DriverInputs& in, int current_gear) {
  if (in.automatic && current_gear == kGearNeutral && in.throttle > 0.0 && in.gear == kGearKeep && !in.shift_up &&
      !in.shift_down) {
    in.gear = 1;
  }
}

class KeyboardDriver {
 public:
  explicit KeyboardDriver(const KeyboardSteering& s) : s_(s) {}
  /// `down[a]`: is action a's key held now. Shift requests are sent on the press; the gearbox toggle flips
  /// automatic/manual on its press.
  DriverInputs update(const bool (&down)[kNumKeyActions], double speed, double dt);
  double steering_wheel_angle() const { return angle_; }
  bool automatic() const { return automatic_; }

 private:
  KeyboardSteering s_;
  double angle_ = 0.0, throttle_ = 0.0, brake_ = 0.0, clutch_ = 0.0;
  bool automatic_ = true;
  bool prev_[kNumKeyActions] = {};
};

}  // namespace apex
