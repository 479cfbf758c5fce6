// The force-feedback output layer behind an interface, so the logic is testable without hardware (SDL has no
// virtual haptic device): a device takes a torque as a fraction of its full scale.
#pragma once
#include <string>

namespace apex {

class HapticDevice {
 public:
  virtual ~HapticDevice() = default;
  virtual bool supported() const = 0;             ///< false: the device has no usable force-feedback effect
  virtual std::string describe() const = 0;       ///< what it is / why it is not supported
  /// Constant force, fraction of full scale in [-1, 1], positive turning the rim left.
  virtual void set_constant(double fraction) = 0;
  virtual void stop() = 0;
};

/// Drives a HapticDevice from device torques [N m]: converts to a fraction of max_torque, skips unchanged
/// commands, and reports absence of support once instead of failing.
class FfbOutput {
 public:
  FfbOutput(HapticDevice& dev, double max_torque) : dev_(dev), max_torque_(max_torque) {}
  /// Returns the fraction sent (0 when unsupported).
  double send(double torque);
  const std::string& message() const { return message_; }  ///< "" or why nothing is felt

 private:
  HapticDevice& dev_;
  double max_torque_;
  double last_ = 1e9;
  std::string message_;
};

}  // namespace apex
