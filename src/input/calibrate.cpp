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
                             const std::vector<CalibrationDevice>& devices, WheelMapping m) {
  // Global axis index (into read_axes' vector) -> device and axis.
  std::vector<std::pair<int, int>> where;
  for (size_t d = 0; d < devices.size(); ++d)
    for (int a = 0; a < devices[d].axes; ++a) where.emplace_back(static_cast<int>(d), a);
  std::vector<int> new_index(devices.size(), -1);  // calibrated device -> index in the new device list
  std::vector<std::string> names;
  const auto use = [&](int global) {
    const int d = where[global].first;
    if (new_index[d] < 0) new_index[d] = static_cast<int>(names.size()), names.push_back(devices[d].name);
    return new_index[d];
  };

  p.confirm("Centre the wheel, take your feet off the pedals, then confirm.", false);
  const std::vector<double> rest = read_axes();
  p.confirm("Turn the wheel fully LEFT and hold it there, then confirm.", false);
  const std::vector<double> left = read_axes();
  double travel = 0.0;
  const int steer = moved_axis(rest, left, -1, &travel);
  if (steer < 0 || travel < kMinTravel || steer >= static_cast<int>(where.size())) {
    throw InputError(Error{"", 0, "calibrate", "no axis moved when the wheel was turned left: is this the wheel?"});
  }
  p.confirm("Turn the wheel fully RIGHT and hold it there, then confirm.", false);
  const std::vector<double> right = read_axes();
  if (static_cast<int>(right.size()) <= steer) {
    throw InputError(Error{"", 0, "calibrate", "the wheel was disconnected during the calibration"});
  }
  const int steer_device = use(steer);
  m.steering.device = steer_device;
  m.steering.axis = where[steer].second;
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
    if (a < 0 || t < kMinTravel || a >= static_cast<int>(where.size())) {
      throw InputError(Error{"", 0, "calibrate", std::string("no axis moved when the ") + name + " was pressed"});
    }
    base.present = true;
    base.device = use(a);
    base.axis = where[a].second;
    base.released = rest[a];
    base.pressed = pressed[a];
    base.invert = false;
    return base;
  };
  m.throttle = pedal("THROTTLE", false, m.throttle);
  m.brake = pedal("BRAKE", false, m.brake);
  m.clutch = pedal("CLUTCH", true, m.clutch);

  // Base's devices: one whose pattern matches a calibrated device's name is that device; the others (a shifter
  // that was not touched) are kept after the calibrated ones. Every device reference follows.
  std::vector<int> remap(m.devices.size(), -1);
  for (size_t k = 0; k < m.devices.size(); ++k) {
    for (size_t n = 0; n < names.size() && remap[k] < 0; ++n)
      if (names[n].find(m.devices[k]) != std::string::npos) remap[k] = static_cast<int>(n);
  }
  for (size_t k = 0; k < m.devices.size(); ++k) {
    if (remap[k] >= 0) continue;
    const bool referenced = [&] {
      for (const ButtonRef* b : {&m.shift_up, &m.shift_down, &m.horn, &m.handbrake, &m.reset, &m.restart})
        if (b->device == static_cast<int>(k)) return true;
      for (const ButtonRef& b : m.h_gears)
        if (b.device == static_cast<int>(k)) return true;
      return m.ffb_device == static_cast<int>(k);
    }();
    if (referenced) remap[k] = static_cast<int>(names.size()), names.push_back(m.devices[k]);
  }
  const auto follow = [&](int d) { return d >= 0 && d < static_cast<int>(remap.size()) ? remap[d] : -1; };
  for (ButtonRef* b : {&m.shift_up, &m.shift_down, &m.horn, &m.handbrake, &m.reset, &m.restart})
    if (b->mapped()) b->device = follow(b->device), b->button = b->device < 0 ? -1 : b->button;
  for (ButtonRef& b : m.h_gears)
    if (b.mapped()) b.device = follow(b.device), b.button = b.device < 0 ? -1 : b.button;
  if (m.ffb_device >= 0) m.ffb_device = follow(m.ffb_device);
  m.devices = names;
  return m;
}

}  // namespace apex
