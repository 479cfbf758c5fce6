#include "input/calibrate.h"

#include <cmath>

#include "core/error.h"

namespace apex {
namespace {

constexpr double kMinTravel = 4096.0;  // raw units: an eighth of half travel; less is "did not move"

// The axis (other than `exclude`) that moved most between two readings.
int moved_axis(const std::vector<double>& rest, const std::vector<double>& now, int exclude, double* travel) {
  int best = -1;
  double most = 0.0;
  for (size_t a = 0; a < rest.size() && a < now.size(); ++a) {
    if (static_cast<int>(a) == exclude) continue;
    const double d = std::fabs(now[a] - rest[a]);
    if (d > most) most = d, best = static_cast<int>(a);
  }
  *travel = most;
  return best;
}

}  // namespace

WheelMapping calibrate_wheel(CalibrationPrompter& p, const std::function<std::vector<double>()>& read_axes,
                             const std::string& device_name, WheelMapping m) {
  // The calibrated device becomes device 0 (steering and pedals); other devices (a shifter) keep their places.
  if (m.devices.empty()) m.devices = {device_name};
  else m.devices[0] = device_name;
  m.steering.device = 0;
  p.confirm("Centre the wheel, take your feet off the pedals, then confirm.", false);
  const std::vector<double> rest = read_axes();
  p.confirm("Turn the wheel fully LEFT and hold it there, then confirm.", false);
  const std::vector<double> left = read_axes();
  double travel = 0.0;
  const int steer = moved_axis(rest, left, -1, &travel);
  if (steer < 0 || travel < kMinTravel) {
    throw InputError(Error{"", 0, "calibrate", "no axis moved when the wheel was turned left: is this the wheel?"});
  }
  p.confirm("Turn the wheel fully RIGHT and hold it there, then confirm.", false);
  const std::vector<double> right = read_axes();
  m.steering.axis = steer;
  m.steering.center = rest[steer];
  m.steering.left = left[steer];
  m.steering.right = right[steer];
  m.steering.invert = false;
  if (!((m.steering.left < m.steering.center) == (m.steering.center < m.steering.right))) {
    throw InputError(Error{"", 0, "calibrate", "the wheel's axis did not pass through the centre from left to right"});
  }
  m.combined_pedals = false;
  const auto pedal = [&](const char* name, bool optional, PedalAxis base) {
    if (!p.confirm(std::string("Press the ") + name + " pedal fully and hold it, then confirm" +
                       (optional ? " (or skip if there is none)." : "."),
                   optional)) {
      return PedalAxis{};
    }
    const std::vector<double> pressed = read_axes();
    double t = 0.0;
    const int a = moved_axis(rest, pressed, steer, &t);
    if (a < 0 || t < kMinTravel) {
      throw InputError(Error{"", 0, "calibrate", std::string("no axis moved when the ") + name + " was pressed"});
    }
    base.present = true;
    base.device = 0;
    base.axis = a;
    base.released = rest[a];
    base.pressed = pressed[a];
    base.invert = false;
    return base;
  };
  m.throttle = pedal("THROTTLE", false, m.throttle);
  m.brake = pedal("BRAKE", false, m.brake);
  m.clutch = pedal("CLUTCH", true, m.clutch);
  return m;
}

}  // namespace apex
