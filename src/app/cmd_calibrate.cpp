// apex calibrate: the interactive wheel calibration (centre, both locks, each pedal), writing the wheel file; in
// the terminal, or with --window on the calibration screen (ui/calibration_screen.h), the same steps
// (input/calibrate.h) either way. `apex drive` offers the window's version in its pause menu.
#include <CLI/CLI.hpp>
#include <SDL.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/paths.h"
#include "core/error.h"
#include "core/units.h"
#include "input/calibrate.h"
#include "input/joystick_set.h"
#include "io/wheel_loader.h"
#include "platform/window.h"
#include "ui/calibration_screen.h"
#include "ui/imgui_layer.h"

namespace apex {
namespace {

struct CalibrateOptions {
  std::string device, from, out;
  double rotation_deg = 0.0;
  double wait_s = 10.0;
  bool window = false;
};

class TerminalPrompter final : public CalibrationPrompter {
 public:
  bool confirm(const std::string& instruction, bool optional) override {
    std::printf("%s\n  [Enter]%s > ", instruction.c_str(), optional ? " or s [Enter] to skip" : "");
    std::fflush(stdout);
    std::string line;
    if (!std::getline(std::cin, line)) throw InputError(Error{"", 0, "calibrate", "input ended before calibration finished"});
    return !(optional && (line == "s" || line == "S"));
  }
};

int run(const CalibrateOptions& o) {
  if (o.window && !display_available()) {
    throw InputError(Error{"", 0, "--window", "no display (DISPLAY and WAYLAND_DISPLAY are unset); run apex calibrate "
                                              "without --window to calibrate in the terminal"});
  }
  const std::string from = o.from.empty() ? data_path("params/input/wheel.toml") : o.from;
  const std::string out = o.out.empty() ? data_path("params/input/wheel.toml") : o.out;
  WheelMapping base = load_wheel_mapping(from);
  if (o.rotation_deg > 0.0) base.steering.rotation = units::deg_to_rad(o.rotation_deg);
  if (SDL_Init(SDL_INIT_JOYSTICK | SDL_INIT_EVENTS) != 0) {
    throw InputError(Error{"", 0, "calibrate", std::string("SDL joystick subsystem: ") + SDL_GetError()});
  }
  // Every joystick that matches (a wheel and separate pedals are two), waiting for the first to appear.
  std::unique_ptr<JoystickSet> set;
  for (int tries = 0; tries <= static_cast<int>(o.wait_s * 10); ++tries) {
    set = std::make_unique<JoystickSet>(o.device);
    if (!set->empty()) break;
    SDL_Delay(100);
  }
  if (set->empty()) {
    set.reset();
    SDL_Quit();
    throw InputError(Error{"", 0, "--device", o.device.empty() ? "no joystick or wheel is connected"
                                                               : "no joystick matches \"" + o.device + "\""});
  }
  for (const CalibrationDevice& d : set->devices()) std::printf("calibrating with %s (%d axes)\n", d.name.c_str(), d.axes);
  std::printf("buttons and force feedback are kept from %s\n", from.c_str());
  const auto read = [&set] { return set->read_axes(); };
  WheelMapping m;
  try {
    if (o.window) {
      WindowOptions wo;
      wo.width = 720, wo.height = 480, wo.title = "apex: wheel calibration";
      Window window(wo);
      ImGuiLayer ui(window);
      WindowPrompter prompter(window, ui, read, set->devices());
      m = calibrate_wheel(prompter, read, set->devices(), base);
    } else {
      TerminalPrompter prompter;
      m = calibrate_wheel(prompter, read, set->devices(), base);
    }
  } catch (...) {
    set.reset();
    SDL_Quit();
    throw;
  }
  set.reset();
  SDL_Quit();
  save_wheel_mapping(m, out);
  std::printf("steering: device %d axis %d (left %.0f, centre %.0f, right %.0f, %.0f deg lock to lock); throttle: "
              "device %d axis %d; brake: device %d axis %d%s\nwrote %s\n", m.steering.device, m.steering.axis,
              m.steering.left, m.steering.center, m.steering.right, units::rad_to_deg(m.steering.rotation),
              m.throttle.device, m.throttle.axis, m.brake.device, m.brake.axis,
              m.clutch.present ? ("; clutch: device " + std::to_string(m.clutch.device) + " axis " + std::to_string(m.clutch.axis)).c_str() : "; no clutch", out.c_str());
  return 0;
}

}  // namespace

Command add_calibrate_command(CLI::App& app) {
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App* cmd = app.add_subcommand("calibrate", "interactive steering wheel and pedal calibration (terminal, or --window)");
  cmd->add_option("--device", o->device, "only joysticks whose name contains this (default: every one connected: a wheel and separate pedals calibrate together)");
  cmd->add_option("--from", o->from, "wheel file whose buttons and force feedback are kept (default params/input/wheel.toml)");
  cmd->add_option("--out", o->out, "wheel file to write (default params/input/wheel.toml)");
  cmd->add_option("--rotation-deg", o->rotation_deg, "the wheel's lock-to-lock rotation (default: from --from)")
      ->check(CLI::Range(90.0, 3600.0));
  cmd->add_flag("--window", o->window, "calibrate in a window (live axis bars; a wheel button confirms each step)");
  cmd->add_option("--wait-s", o->wait_s, "how long to wait for the device to appear")->check(CLI::Range(0.0, 600.0));
  return [o] { return run(*o); };
}

}  // namespace apex
