#include "io/wheel_loader.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/units.h"
#include "io/toml_reader.h"

namespace apex {
namespace {

constexpr double kRawMin = -32768.0, kRawMax = 32767.0;  // SDL joystick axis range

int device_index(const TomlTable& t, size_t devices) {
  const double d = t.number("device", Range::closed(0, 63));
  if (!std::isfinite(d)) return 0;  // the key is missing: finish() says so
  if (d >= static_cast<double>(devices) || d != std::floor(d)) {
    t.fail("device", "must be the index of a [[device]] entry (0.." + std::to_string(devices - 1) + ")");
  }
  return static_cast<int>(d);
}

int index_key(const TomlTable& t, std::string_view key) {
  const double v = t.number(key, Range::closed(0, 255));
  if (!std::isfinite(v)) return 0;  // the key is missing: finish() says so
  if (v != std::floor(v)) t.fail(key, "must be a whole number");
  return static_cast<int>(v);
}

PedalAxis pedal(const TomlTable& t, size_t devices) {
  PedalAxis p;
  p.present = true;
  p.device = device_index(t, devices);
  p.axis = index_key(t, "axis");
  p.released = t.number("released", Range::closed(kRawMin, kRawMax));
  p.pressed = t.number("pressed", Range::closed(kRawMin, kRawMax));
  p.dead_zone = t.optional_number("dead_zone", Range::closed(0.0, 0.9)).value_or(0.0);
  p.gamma = t.optional_number("gamma", Range::closed(0.2, 5.0)).value_or(1.0);
  p.invert = t.optional_boolean("invert").value_or(false);
  return p;
}

ButtonRef button(const TomlTable& parent, std::string_view key, size_t devices) {
  ButtonRef b;
  if (!parent.has(key)) return b;
  const TomlTable t = parent.sub(key);
  b.device = device_index(t, devices);
  b.button = index_key(t, "button");
  return b;
}

}  // namespace

WheelMapping load_wheel_mapping(const std::string& path) {
  const TomlTable root = TomlTable::load(path);
  WheelMapping m;
  for (const TomlTable& d : root.table_array("device")) m.devices.push_back(d.string("name"));
  const size_t n = std::max<size_t>(m.devices.size(), 1);

  const TomlTable s = root.sub("steering");
  m.steering.device = device_index(s, n);
  m.steering.axis = index_key(s, "axis");
  m.steering.left = s.number("left", Range::closed(kRawMin, kRawMax));
  m.steering.center = s.number("center", Range::closed(kRawMin, kRawMax));
  m.steering.right = s.number("right", Range::closed(kRawMin, kRawMax));
  m.steering.rotation = units::deg_to_rad(s.number("rotation_deg", Range::closed(90.0, 3600.0)));
  m.steering.dead_zone = s.optional_number("dead_zone", Range::closed(0.0, 0.5)).value_or(0.0);
  m.steering.gamma = s.optional_number("gamma", Range::closed(0.2, 5.0)).value_or(1.0);
  m.steering.invert = s.optional_boolean("invert").value_or(false);

  if (root.has("combined_pedals")) {
    m.combined_pedals = true;
    m.throttle = pedal(root.sub("combined_pedals"), n);
    root.forbid({"throttle", "brake"}, "[combined_pedals]");
  } else {
    m.throttle = pedal(root.sub("throttle"), n);
    m.brake = pedal(root.sub("brake"), n);
  }
  if (root.has("clutch")) m.clutch = pedal(root.sub("clutch"), n);

  if (root.has("buttons")) {
    const TomlTable b = root.sub("buttons");
    m.shift_up = button(b, "shift_up", n);
    m.shift_down = button(b, "shift_down", n);
    m.horn = button(b, "horn", n);
    m.handbrake = button(b, "handbrake", n);
    m.reset = button(b, "reset", n);
    m.restart = button(b, "restart", n);
  }
  if (root.has("h_shifter")) {
    const TomlTable h = root.sub("h_shifter");
    const int dev = device_index(h, n);
    const std::vector<double> gears = h.number_array("gear_buttons", Range::closed(0, 255), 1);
    if (gears.size() > 6) h.fail("gear_buttons", "at most 6 gears");
    for (size_t g = 0; g < gears.size(); ++g) m.h_gears[g + 1] = {dev, static_cast<int>(gears[g])};
    if (h.has("reverse_button")) m.h_gears[0] = {dev, index_key(h, "reverse_button")};
  }
  if (root.has("ffb")) {
    const TomlTable f = root.sub("ffb");
    m.ffb_device = device_index(f, n);
    m.ffb.gain = f.number("gain", Range::at_least(0.0));
    m.ffb.max_torque = f.number("max_torque_N_m", Range::greater_than(0.0));
    m.ffb.limiter_knee = f.number("limiter_knee", Range::left_open(0.0, 1.0));
    m.ffb.damping = f.number("damping_N_m_s_per_rad", Range::at_least(0.0));
    m.ffb.min_torque = f.number("min_torque_N_m", Range::at_least(0.0));
    m.ffb.centring = f.number("centring_N_m_per_rad", Range::at_least(0.0));
    m.ffb.centring_speed = f.number("centring_speed_m_per_s", Range::at_least(0.0));
    m.ffb.filter_hz = f.number("filter_hz", Range::at_least(0.0));
  }
  root.finish();
  if (m.devices.empty()) root.fail("device", "at least one [[device]] is needed");
  if (!(m.steering.left < m.steering.center && m.steering.center < m.steering.right) &&
      !(m.steering.left > m.steering.center && m.steering.center > m.steering.right)) {
    s.fail("center", "must lie between left and right");
  }
  for (const auto& [name, p] : {std::pair{"throttle", &m.throttle}, std::pair{"brake", &m.brake},
                                std::pair{"clutch", &m.clutch}}) {
    if (p->present && p->pressed == p->released) {
      root.sub(m.combined_pedals && std::string(name) == "throttle" ? "combined_pedals" : name)
          .fail("pressed", "must differ from released");
    }
  }
  return m;
}

void save_wheel_mapping(const WheelMapping& m, const std::string& path) {
  std::ostringstream o;
  o.precision(10);
  o << "# apex wheel mapping (docs/input.md), written by apex calibrate. Raw values are SDL joystick units.\n";
  for (const std::string& d : m.devices) o << "\n[[device]]\nname = \"" << d << "\"\n";
  const SteeringAxis& s = m.steering;
  o << "\n[steering]\ndevice = " << s.device << "\naxis = " << s.axis << "\nleft = " << s.left << "\ncenter = "
    << s.center << "\nright = " << s.right << "\nrotation_deg = " << units::rad_to_deg(s.rotation)
    << "\ndead_zone = " << s.dead_zone << "\ngamma = " << s.gamma << "\ninvert = " << (s.invert ? "true" : "false")
    << "\n";
  const auto pedal = [&](const char* name, const PedalAxis& p) {
    if (!p.present) return;
    o << "\n[" << name << "]\ndevice = " << p.device << "\naxis = " << p.axis << "\nreleased = " << p.released
      << "\npressed = " << p.pressed << "\ndead_zone = " << p.dead_zone << "\ngamma = " << p.gamma
      << "\ninvert = " << (p.invert ? "true" : "false") << "\n";
  };
  if (m.combined_pedals) {
    pedal("combined_pedals", m.throttle);
  } else {
    pedal("throttle", m.throttle);
    pedal("brake", m.brake);
  }
  pedal("clutch", m.clutch);
  const std::pair<const char*, const ButtonRef*> buttons[] = {{"shift_up", &m.shift_up}, {"shift_down", &m.shift_down},
                                                              {"horn", &m.horn}, {"handbrake", &m.handbrake},
                                                              {"reset", &m.reset}, {"restart", &m.restart}};
  bool any = false;
  for (const auto& [name, b] : buttons) {
    if (!b->mapped()) continue;
    if (!any) o << "\n[buttons]\n";
    any = true;
    o << name << " = { device = " << b->device << ", button = " << b->button << " }\n";
  }
  bool h = false;
  for (int g = 1; g < 7; ++g) h = h || m.h_gears[g].mapped();
  if (h) {
    o << "\n[h_shifter]\ndevice = " << m.h_gears[1].device << "\ngear_buttons = [";
    for (int g = 1; g < 7 && m.h_gears[g].mapped(); ++g) o << (g > 1 ? ", " : "") << m.h_gears[g].button;
    o << "]\n";
    if (m.h_gears[0].mapped()) o << "reverse_button = " << m.h_gears[0].button << "\n";
  }
  if (m.ffb_device >= 0) {
    const FfbParams& f = m.ffb;
    o << "\n[ffb]\ndevice = " << m.ffb_device << "\ngain = " << f.gain << "\nmax_torque_N_m = " << f.max_torque
      << "\nlimiter_knee = " << f.limiter_knee << "\ndamping_N_m_s_per_rad = " << f.damping
      << "\nmin_torque_N_m = " << f.min_torque << "\ncentring_N_m_per_rad = " << f.centring
      << "\ncentring_speed_m_per_s = " << f.centring_speed << "\nfilter_hz = " << f.filter_hz << "\n";
  }
  std::ofstream out(path);
  out << o.str();
  if (!out) throw InputError(Error{path, 0, "", "cannot write file"});
}

}  // namespace apex
