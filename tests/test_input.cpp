// Steering wheel and pedals: an SDL virtual wheel drives DriverInputs through params/input/wheel.toml's kind of
// mapping (rim angle 1:1, pedals with dead zones, shift buttons), hot-plugging is reported, bad wheel files get
// clear errors, and force feedback reaches a (fake) haptic device as a fraction of its full scale.
#include <gtest/gtest.h>
#include <SDL.h>

#include <cmath>

#include "input/calibrate.h"
#include "input/haptic.h"
#include "input/sdl_wheel.h"
#include "io/keyboard_loader.h"
#include "io/wheel_loader.h"
#include "vehicle/steering.h"
#include "support.h"
#include "track_fixtures.h"

namespace apex {
namespace {

using test::source_path;

class SdlJoysticks : public ::testing::Test {
 protected:
  void SetUp() override {
    SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");
    ASSERT_EQ(SDL_Init(SDL_INIT_JOYSTICK | SDL_INIT_EVENTS), 0) << SDL_GetError();
  }
  void TearDown() override { SDL_Quit(); }
  // A virtual wheel like the shipped wheel.toml describes: 4 axes (steer, clutch, throttle, brake), 12 buttons.
  SDL_Joystick* attach_wheel() {
    const int idx = SDL_JoystickAttachVirtual(SDL_JOYSTICK_TYPE_WHEEL, 4, 12, 0);
    EXPECT_GE(idx, 0) << SDL_GetError();
    SDL_Joystick* js = SDL_JoystickOpen(idx);
    for (int a = 1; a < 4; ++a) SDL_JoystickSetVirtualAxis(js, a, 32767);  // pedals released
    SDL_JoystickUpdate();
    return js;
  }
  static void pump() {
    SDL_JoystickUpdate();
    SDL_Event e;
    while (SDL_PollEvent(&e)) {}
  }
};

TEST_F(SdlJoysticks, VirtualWheelDrivesTheCarThroughTheMapping) {
  WheelMapping m = load_wheel_mapping(source_path("params/input/wheel.toml"));
  m.devices[0] = "Virtual";  // SDL names it "Virtual Wheel"... or "Virtual Joystick": match either
  SDL_Joystick* js = attach_wheel();
  SdlWheel wheel(m);
  ASSERT_TRUE(wheel.connected(0));
  WheelMapState st;

  // Full left lock of a 900 deg wheel: the rim is at +450 deg, 1:1 to the car's steering-wheel angle, which the
  // C5's rack (ratio 16, lock 30 deg) turns into 450/16 = 28.1 deg at the road wheels.
  SDL_JoystickSetVirtualAxis(js, 0, -32768);
  pump();
  DriverInputs in = map_wheel(m, wheel.read(), st, true);
  EXPECT_NEAR(units::rad_to_deg(in.steering_wheel_angle), 450.0, 1e-9);
  const CarParams car = test::c5();
  EXPECT_NEAR(units::rad_to_deg(steer_command(car.steering, in)), 450.0 / 16.0, 1e-9);
  // A car whose lock-to-lock is the wheel's 900 deg reaches its full lock exactly.
  SteeringParams s = car.steering;
  s.max_steer = units::deg_to_rad(450.0 / s.steering_ratio);
  EXPECT_NEAR(steer_command(s, in), s.max_steer, 1e-12);
  SDL_JoystickSetVirtualAxis(js, 0, 32767);  // full right
  pump();
  EXPECT_NEAR(units::rad_to_deg(map_wheel(m, wheel.read(), st, true).steering_wheel_angle), -450.0, 1e-9);

  // Pedals: inside the 2 % dead zone nothing happens; half travel is (0.5 - 0.02) / 0.98 of throttle; the brake
  // follows its 1.5 curve.
  SDL_JoystickSetVirtualAxis(js, 2, 32767 - 600);  // 0.9 % pressed
  SDL_JoystickSetVirtualAxis(js, 3, 0);            // half brake
  pump();
  in = map_wheel(m, wheel.read(), st, true);
  EXPECT_EQ(in.throttle, 0.0);
  const double half = (32767.0 - 0.0) / 65535.0;
  EXPECT_NEAR(in.brake, std::pow((half - 0.02) / 0.98, 1.5), 1e-9);
  SDL_JoystickSetVirtualAxis(js, 2, 0);
  pump();
  EXPECT_NEAR(map_wheel(m, wheel.read(), st, true).throttle, (half - 0.02) / 0.98, 1e-9);

  // Paddles: a press is one shift request (edge), holding it asks nothing more.
  SDL_JoystickSetVirtualButton(js, 4, SDL_PRESSED);
  pump();
  EXPECT_TRUE(map_wheel(m, wheel.read(), st, true).shift_up);
  EXPECT_FALSE(map_wheel(m, wheel.read(), st, true).shift_up);
  SDL_JoystickSetVirtualButton(js, 4, SDL_RELEASED);
  SDL_JoystickSetVirtualButton(js, 5, SDL_PRESSED);
  pump();
  EXPECT_TRUE(map_wheel(m, wheel.read(), st, true).shift_down);

  // Reset and restart (buttons 9 and 8 of the shipped file): one command on the press, none while held, the other
  // untouched; a command asked again only after a release.
  SDL_JoystickSetVirtualButton(js, 9, SDL_PRESSED);
  pump();
  WheelCommands wc = wheel_commands(m, wheel.read(), st);
  EXPECT_TRUE(wc.reset);
  EXPECT_FALSE(wc.restart);
  EXPECT_FALSE(wheel_commands(m, wheel.read(), st).reset);
  SDL_JoystickSetVirtualButton(js, 9, SDL_RELEASED);
  SDL_JoystickSetVirtualButton(js, 8, SDL_PRESSED);
  pump();
  wc = wheel_commands(m, wheel.read(), st);
  EXPECT_FALSE(wc.reset);
  EXPECT_TRUE(wc.restart);
  SDL_JoystickSetVirtualButton(js, 8, SDL_RELEASED);
  pump();
  EXPECT_FALSE(wheel_commands(m, wheel.read(), st).restart);
  SDL_JoystickSetVirtualButton(js, 8, SDL_PRESSED);
  pump();
  EXPECT_TRUE(wheel_commands(m, wheel.read(), st).restart);
  SDL_JoystickSetVirtualButton(js, 8, SDL_RELEASED);

  // The shift request changes the car's gear: in a manual box, 1st then up to 2nd.
  Simulation sim(car, make_ground("flat"), test::at_rate(250));
  DriverInputs drive;
  drive.automatic = false;
  drive.gear = 1;
  for (int i = 0; i < 250; ++i) { sim.step(drive); drive.gear = kGearKeep; }
  SDL_JoystickSetVirtualButton(js, 5, SDL_RELEASED);
  SDL_JoystickSetVirtualButton(js, 4, SDL_PRESSED);
  pump();
  DriverInputs shift = map_wheel(m, wheel.read(), st, false);
  ASSERT_TRUE(shift.shift_up);
  sim.step(shift);
  for (int i = 0; i < 250; ++i) sim.step(map_wheel(m, wheel.read(), st, false));
  EXPECT_EQ(sim.snapshot().gear, 2);
  SDL_JoystickClose(js);
}

TEST_F(SdlJoysticks, HotPlugIsReportedAndUnpluggedPedalsReadReleased) {
  WheelMapping m = load_wheel_mapping(source_path("params/input/wheel.toml"));
  m.devices[0] = "Virtual";
  SdlWheel wheel(m);
  EXPECT_FALSE(wheel.connected(0));
  auto msgs = wheel.take_messages();
  ASSERT_FALSE(msgs.empty());
  EXPECT_EQ(msgs[0], "no device matches \"Virtual\"");
  WheelMapState st;
  DriverInputs in = map_wheel(m, wheel.read(), st, true);  // nothing plugged in: no throttle, no brake
  EXPECT_EQ(in.throttle, 0.0);
  EXPECT_EQ(in.brake, 0.0);
  EXPECT_EQ(in.steering_wheel_angle, 0.0);

  SDL_Joystick* js = attach_wheel();
  SDL_Event e;
  bool added = false;
  while (SDL_PollEvent(&e)) {
    wheel.handle_event(&e);
    added = added || e.type == SDL_JOYDEVICEADDED;
  }
  ASSERT_TRUE(added);
  EXPECT_TRUE(wheel.connected(0));
  msgs = wheel.take_messages();
  ASSERT_FALSE(msgs.empty());
  EXPECT_EQ(msgs.back().rfind("connected: Virtual", 0), 0u) << msgs.back();
  SDL_JoystickClose(js);
  ASSERT_EQ(SDL_JoystickDetachVirtual(0), 0) << SDL_GetError();
  while (SDL_PollEvent(&e)) wheel.handle_event(&e);
  EXPECT_FALSE(wheel.connected(0));
  msgs = wheel.take_messages();
  ASSERT_FALSE(msgs.empty());
  EXPECT_EQ(msgs.front().rfind("disconnected: ", 0), 0u);
  // The virtual wheel has no haptic interface: reported, not fatal.
  FfbOutput out(wheel.haptic(), m.ffb.max_torque);
  EXPECT_EQ(out.send(1.0), 0.0);
  EXPECT_NE(out.message().find("no force feedback"), std::string::npos);
}

// A scripted driver: at each prompt it puts the virtual wheel where the instruction says (a wheel whose axes are
// steering 0 with an off-centre rest at 300, pedals on 3 (throttle), 1 (brake), no clutch: skipped).
class ScriptedDriver final : public CalibrationPrompter {
 public:
  explicit ScriptedDriver(SDL_Joystick* js) : js_(js) {}
  bool confirm(const std::string& text, bool optional) override {
    prompts.push_back(text);
    const auto set = [&](int a, int v) { SDL_JoystickSetVirtualAxis(js_, a, static_cast<Sint16>(v)); };
    set(0, 300), set(1, 32767), set(2, 32767), set(3, 32767);  // rest
    if (text.find("LEFT") != std::string::npos) set(0, -31000);
    if (text.find("RIGHT") != std::string::npos) set(0, 30000);
    if (text.find("THROTTLE") != std::string::npos) set(3, -32000);
    if (text.find("BRAKE") != std::string::npos) set(1, -30000);
    SDL_JoystickUpdate();
    return !(optional && text.find("CLUTCH") != std::string::npos);
  }
  std::vector<std::string> prompts;

 private:
  SDL_Joystick* js_;
};

// A wheel (one axis) with its pedals on a second USB device (three axes) and an H-shifter on a third that the
// calibration does not touch: steering is found on the wheel, throttle and brake on the pedal box, and the
// base file's buttons follow their devices by name (paddles on the wheel, gears on the shifter, kept).
TEST(Calibration, WheelAndSeparatePedalsCalibrateTogether) {
  std::vector<double> axes = {0, 32767, 32767, 32767};  // wheel axis 0, then the pedals' axes 0..2
  struct Driver final : CalibrationPrompter {
    std::vector<double>* a;
    bool confirm(const std::string& text, bool optional) override {
      *a = {0, 32767, 32767, 32767};
      if (text.find("LEFT") != std::string::npos) (*a)[0] = -32000;
      if (text.find("RIGHT") != std::string::npos) (*a)[0] = 32000;
      if (text.find("THROTTLE") != std::string::npos) (*a)[2] = -32000;  // pedals axis 1
      if (text.find("BRAKE") != std::string::npos) (*a)[3] = -31000;     // pedals axis 2
      return !(optional && text.find("CLUTCH") != std::string::npos);
    }
  } driver;
  driver.a = &axes;
  WheelMapping base = load_wheel_mapping(source_path("params/input/wheel.toml"));
  base.devices = {"Wheel", "Shifter"};
  base.shift_up = {0, 4};
  base.h_gears[1] = {1, 0};  // first gear on the shifter
  base.ffb_device = 0;
  const WheelMapping m =
      calibrate_wheel(driver, [&] { return axes; }, {{"Fanatec Wheel", 1}, {"Fanatec Pedals", 3}}, base);
  ASSERT_EQ(m.devices.size(), 3u);
  EXPECT_EQ(m.devices[0], "Fanatec Wheel");
  EXPECT_EQ(m.devices[1], "Fanatec Pedals");
  EXPECT_EQ(m.devices[2], "Shifter");
  EXPECT_EQ(m.steering.device, 0);
  EXPECT_EQ(m.steering.axis, 0);
  EXPECT_EQ(m.throttle.device, 1);
  EXPECT_EQ(m.throttle.axis, 1);
  EXPECT_EQ(m.brake.device, 1);
  EXPECT_EQ(m.brake.axis, 2);
  EXPECT_EQ(m.brake.pressed, -31000);
  EXPECT_EQ(m.shift_up.device, 0);  // "Wheel" matches "Fanatec Wheel"
  EXPECT_EQ(m.shift_up.button, 4);
  EXPECT_EQ(m.h_gears[1].device, 2);  // the untouched shifter, kept by its pattern
  EXPECT_EQ(m.ffb_device, 0);
  // Unplugged after the left lock (its axes no longer read): a clear error, not a read past the end.
  int reads = 0;
  const auto unplugging = [&] { return ++reads <= 2 ? axes : std::vector<double>{}; };
  try {
    calibrate_wheel(driver, unplugging, {{"Fanatec Wheel", 1}, {"Fanatec Pedals", 3}}, base);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("disconnected"), std::string::npos) << e.what();
  }
}

TEST_F(SdlJoysticks, CalibrationFindsTheAxesAndRangesAndTheFileReadsBack) {
  SDL_Joystick* js = attach_wheel();
  ScriptedDriver driver(js);
  const auto read = [js] {
    SDL_JoystickUpdate();
    std::vector<double> a;
    for (int i = 0; i < SDL_JoystickNumAxes(js); ++i) a.push_back(SDL_JoystickGetAxis(js, i));
    return a;
  };
  const WheelMapping base = load_wheel_mapping(source_path("params/input/wheel.toml"));
  const WheelMapping m = calibrate_wheel(driver, read, {{"Virtual Wheel", 4}}, base);
  EXPECT_EQ(driver.prompts.size(), 6u);  // centre, left, right, throttle, brake, clutch
  EXPECT_EQ(m.steering.axis, 0);
  EXPECT_EQ(m.steering.center, 300);
  EXPECT_EQ(m.steering.left, -31000);
  EXPECT_EQ(m.steering.right, 30000);
  EXPECT_EQ(m.throttle.axis, 3);
  EXPECT_EQ(m.throttle.released, 32767);
  EXPECT_EQ(m.throttle.pressed, -32000);
  EXPECT_EQ(m.brake.axis, 1);
  EXPECT_FALSE(m.clutch.present);
  EXPECT_EQ(m.shift_up.button, base.shift_up.button);  // buttons and FFB kept
  EXPECT_EQ(m.ffb.gain, base.ffb.gain);
  // The calibrated rest reads centred, the locks +-1.
  EXPECT_EQ(steering_position(m.steering, 300), 0.0);
  EXPECT_EQ(steering_position(m.steering, -31000), 1.0);
  // Written and read back: the same mapping.
  const std::string path = test::temp_dir("calib") + "/wheel.toml";
  save_wheel_mapping(m, path);
  const WheelMapping r = load_wheel_mapping(path);
  EXPECT_EQ(r.devices, m.devices);
  EXPECT_EQ(r.steering.left, m.steering.left);
  EXPECT_NEAR(r.steering.rotation, m.steering.rotation, 1e-9);
  EXPECT_EQ(r.brake.pressed, m.brake.pressed);
  EXPECT_EQ(r.brake.gamma, m.brake.gamma);
  EXPECT_EQ(r.reset.button, m.reset.button);
  EXPECT_EQ(r.ffb.filter_hz, m.ffb.filter_hz);
  EXPECT_FALSE(r.clutch.present);
  // A wheel that does not move is a clear error, not a silent bad file.
  struct Idle final : CalibrationPrompter {
    bool confirm(const std::string&, bool) override { return true; }
  } idle;
  EXPECT_THROW(calibrate_wheel(idle, read, {{"Virtual Wheel", 4}}, base), InputError);
  SDL_JoystickClose(js);
}

TEST_F(SdlJoysticks, EveryShippedKeyNameIsAnSdlKey) {
  // The window resolves keyboard.toml's names with SDL_GetKeyFromName; every shipped one must exist.
  const KeyBindings b = load_key_bindings(source_path("params/input/keyboard.toml"));
  for (int a = 0; a < kNumKeyActions; ++a) {
    ASSERT_FALSE(b.keys[a].empty()) << kKeyActionNames[a];
    for (const std::string& k : b.keys[a]) EXPECT_NE(SDL_GetKeyFromName(k.c_str()), SDLK_UNKNOWN) << k;
  }
}

class FakeHaptic final : public HapticDevice {
 public:
  bool supported() const override { return true; }
  std::string describe() const override { return "fake"; }
  void set_constant(double f) override { last = f, ++updates; }
  void stop() override {}
  double last = 0.0;
  int updates = 0;
};

TEST(Haptic, TorqueIsSentAsAFractionOfFullScaleOnlyWhenItChanges) {
  FakeHaptic dev;
  FfbOutput out(dev, 2.5);
  EXPECT_NEAR(out.send(1.25), 0.5, 1e-12);
  EXPECT_NEAR(dev.last, 0.5, 1e-12);
  out.send(1.25);
  EXPECT_EQ(dev.updates, 1);  // unchanged: not resent
  EXPECT_NEAR(out.send(-10.0), -1.0, 1e-12);  // clamped to full scale
  EXPECT_EQ(dev.updates, 2);
}

TEST(WheelFile, BadFilesGetClearErrors) {
  const std::string dir = test::temp_dir("wheel");
  const std::string base = "[[device]]\nname = \"W\"\n[steering]\ndevice = 0\naxis = 0\nleft = -32768\ncenter = 0\n"
                           "right = 32767\nrotation_deg = 900\n[throttle]\ndevice = 0\naxis = 2\nreleased = 32767\n"
                           "pressed = -32768\n[brake]\ndevice = 0\naxis = 3\nreleased = 32767\npressed = -32768\n";
  const auto error_of = [&](const std::string& text) {
    test::write_file(dir + "/w.toml", text);
    try {
      load_wheel_mapping(dir + "/w.toml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(error_of(base), "(no error)");
  EXPECT_EQ(error_of(base + "deadzone = 0.1\n"), dir + "/w.toml:20: brake.deadzone: unknown key");
  EXPECT_EQ(error_of(base + "[clutch]\ndevice = 2\naxis = 1\nreleased = 0\npressed = 1\n"),
            dir + "/w.toml:21: clutch.device: must be the index of a [[device]] entry (0..0)");
  std::string rot = base;
  rot.replace(rot.find("rotation_deg = 900"), 18, "rotation_deg = 9000");
  EXPECT_EQ(error_of(rot), dir + "/w.toml:9: steering.rotation_deg: must be in [90, 3600]");
}

}  // namespace
}  // namespace apex
