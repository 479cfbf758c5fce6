#include "input/sdl_wheel.h"

#include <SDL.h>

#include <algorithm>

namespace apex {
namespace {

class SdlHaptic final : public HapticDevice {
 public:
  explicit SdlHaptic(SDL_Joystick* js) {
    if (!js) { why_ = "the force-feedback device is not connected"; return; }
    if (!SDL_JoystickIsHaptic(js)) { why_ = std::string(SDL_JoystickName(js)) + " has no haptic interface"; return; }
    h_ = SDL_HapticOpenFromJoystick(js);
    if (!h_) { why_ = std::string("SDL_HapticOpenFromJoystick: ") + SDL_GetError(); return; }
    // The best effect the device has for a torque set every frame: a constant force; else a sine of zero
    // magnitude whose offset is the level (the usual stand-in on wheels without a constant-force effect).
    const unsigned int caps = SDL_HapticQuery(h_);
    SDL_zero(effect_);
    if (caps & SDL_HAPTIC_CONSTANT) {
      effect_.type = SDL_HAPTIC_CONSTANT;
      effect_.constant.direction.type = SDL_HAPTIC_CARTESIAN;
      effect_.constant.direction.dir[0] = 1;  // positive level pushes along +x of the device: the rim to the left
      effect_.constant.length = SDL_HAPTIC_INFINITY;
      kind_ = "constant force";
    } else if (caps & SDL_HAPTIC_SINE) {
      effect_.type = SDL_HAPTIC_SINE;
      effect_.periodic.direction.type = SDL_HAPTIC_CARTESIAN;
      effect_.periodic.direction.dir[0] = 1;
      effect_.periodic.length = SDL_HAPTIC_INFINITY;
      effect_.periodic.period = 1000;  // [ms]; irrelevant at zero magnitude
      effect_.periodic.magnitude = 0;
      kind_ = "sine offset (no constant-force effect)";
    } else {
      why_ = "the device has neither a constant-force nor a periodic effect";
      return;
    }
    id_ = SDL_HapticNewEffect(h_, &effect_);
    if (id_ < 0) { why_ = std::string("SDL_HapticNewEffect: ") + SDL_GetError(); return; }
    SDL_HapticRunEffect(h_, id_, 1);
    ok_ = true;
  }
  ~SdlHaptic() override {
    if (h_) SDL_HapticClose(h_);
  }
  bool supported() const override { return ok_; }
  std::string describe() const override { return ok_ ? kind_ : why_; }
  void set_constant(double f) override {
    const auto level = static_cast<Sint16>(std::clamp(f, -1.0, 1.0) * 32767.0);
    if (effect_.type == SDL_HAPTIC_CONSTANT) effect_.constant.level = level;
    else effect_.periodic.offset = level;
    SDL_HapticUpdateEffect(h_, id_, &effect_);
  }
  void stop() override {
    if (ok_) SDL_HapticStopEffect(h_, id_);
  }

 private:
  SDL_Haptic* h_ = nullptr;
  SDL_HapticEffect effect_{};
  int id_ = -1;
  bool ok_ = false;
  std::string why_, kind_;
};

bool matches(const std::string& pattern, const char* name) {
  return pattern.empty() || (name && std::string(name).find(pattern) != std::string::npos);
}

}  // namespace

struct SdlWheel::Impl {
  WheelMapping m;
  std::vector<SDL_Joystick*> js;  // per mapped device, nullptr when absent
  std::vector<std::string> messages;
  std::unique_ptr<SdlHaptic> haptic;
};

SdlWheel::SdlWheel(const WheelMapping& m) : impl_(new Impl) {
  impl_->m = m;
  impl_->js.assign(m.devices.size(), nullptr);
  bind();
}

SdlWheel::~SdlWheel() {
  impl_->haptic.reset();
  for (SDL_Joystick* j : impl_->js)
    if (j) SDL_JoystickClose(j);
}

void SdlWheel::bind() {
  Impl& m = *impl_;
  // Drop handles of devices that went away.
  for (size_t d = 0; d < m.js.size(); ++d) {
    if (m.js[d] && !SDL_JoystickGetAttached(m.js[d])) {
      m.messages.push_back("disconnected: " + std::string(SDL_JoystickName(m.js[d]) ? SDL_JoystickName(m.js[d]) : "?"));
      if (static_cast<int>(d) == m.m.ffb_device) m.haptic.reset();
      SDL_JoystickClose(m.js[d]);
      m.js[d] = nullptr;
    }
  }
  // Bind free devices to the first matching joystick not already in use.
  for (size_t d = 0; d < m.js.size(); ++d) {
    if (m.js[d]) continue;
    for (int i = 0; i < SDL_NumJoysticks(); ++i) {
      const SDL_JoystickID id = SDL_JoystickGetDeviceInstanceID(i);
      const bool taken = std::any_of(m.js.begin(), m.js.end(), [&](SDL_Joystick* j) {
        return j && SDL_JoystickInstanceID(j) == id;
      });
      if (taken || !matches(m.m.devices[d], SDL_JoystickNameForIndex(i))) continue;
      m.js[d] = SDL_JoystickOpen(i);
      if (m.js[d]) m.messages.push_back("connected: " + std::string(SDL_JoystickName(m.js[d])));
      break;
    }
    if (!m.js[d]) m.messages.push_back("no device matches \"" + m.m.devices[d] + "\"");
  }
  if (m.m.ffb_device >= 0 && !m.haptic) m.haptic = std::make_unique<SdlHaptic>(m.js[m.m.ffb_device]);
  if (!m.haptic) m.haptic = std::make_unique<SdlHaptic>(nullptr);
}

void SdlWheel::handle_event(const void* ev) {
  const auto* e = static_cast<const SDL_Event*>(ev);
  if (e->type == SDL_JOYDEVICEADDED || e->type == SDL_JOYDEVICEREMOVED) {
    if (e->type == SDL_JOYDEVICEADDED && impl_->haptic && !impl_->haptic->supported()) impl_->haptic.reset();
    bind();
  }
}

RawDeviceInput SdlWheel::read() const {
  RawDeviceInput r;
  for (SDL_Joystick* j : impl_->js) {
    std::vector<double> axes;
    std::vector<bool> buttons;
    if (j) {
      for (int a = 0; a < SDL_JoystickNumAxes(j); ++a) axes.push_back(SDL_JoystickGetAxis(j, a));
      for (int b = 0; b < SDL_JoystickNumButtons(j); ++b) buttons.push_back(SDL_JoystickGetButton(j, b) != 0);
    }
    r.axes.push_back(std::move(axes));
    r.buttons.push_back(std::move(buttons));
  }
  return r;
}

bool SdlWheel::connected(int d) const {
  return d >= 0 && d < static_cast<int>(impl_->js.size()) && impl_->js[d] != nullptr;
}

std::vector<std::string> SdlWheel::take_messages() {
  std::vector<std::string> out;
  out.swap(impl_->messages);
  return out;
}

HapticDevice& SdlWheel::haptic() { return *impl_->haptic; }

}  // namespace apex
