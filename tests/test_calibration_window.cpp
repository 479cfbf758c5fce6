// Wheel calibration inside the window (ui/calibration_screen.h), driven as a person would: a virtual wheel and a
// separate virtual pedal box (two SDL devices, read through input/joystick_set.h as apex drive does) are moved
// to each position the panel asks for and a button on the wheel confirms; the clutch step is skipped with S.
// Rendered offscreen (EGL + llvmpipe), the panel's live axis bars highlight the axis being moved; the mapping it
// produces is the same as the terminal's; Esc cancels with a clear error and nothing is written.
#include <gtest/gtest.h>
#include <SDL.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "core/error.h"
#include "input/joystick_set.h"
#include "io/wheel_loader.h"
#include "platform/window.h"
#include "support.h"
#include "ui/calibration_screen.h"
#include "ui/imgui_layer.h"

namespace apex {
namespace {

class CalibrationWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");  // the offscreen window never has focus
    ASSERT_EQ(SDL_Init(SDL_INIT_JOYSTICK | SDL_INIT_EVENTS), 0) << SDL_GetError();
    WindowOptions wo;
    wo.width = 480, wo.height = 320, wo.offscreen = true, wo.vsync = false;
    window_ = std::make_unique<Window>(wo);
    ui_ = std::make_unique<ImGuiLayer>(*window_);
    // A wheel (one axis, 12 buttons) and a pedal box (three axes, released at +32767) on their own.
    wheel_ = attach("Test Wheel", SDL_JOYSTICK_TYPE_WHEEL, 1, 12);
    pedals_ = attach("Test Pedals", SDL_JOYSTICK_TYPE_THROTTLE, 3, 0);
    set_rest();
    set_ = std::make_unique<JoystickSet>("Test ");
    ASSERT_EQ(set_->devices().size(), 2u);
  }
  void TearDown() override {
    set_.reset();
    ui_.reset();
    window_.reset();
    for (SDL_Joystick* j : {wheel_, pedals_})
      if (j) SDL_JoystickClose(j);
    SDL_Quit();
  }
  static SDL_Joystick* attach(const char* name, SDL_JoystickType type, int axes, int buttons) {
    SDL_VirtualJoystickDesc d;
    SDL_zero(d);
    d.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
    d.type = static_cast<Uint16>(type), d.naxes = static_cast<Uint16>(axes), d.nbuttons = static_cast<Uint16>(buttons);
    d.name = name;
    const int idx = SDL_JoystickAttachVirtualEx(&d);
    EXPECT_GE(idx, 0) << SDL_GetError();
    return SDL_JoystickOpen(idx);
  }
  // Axis k of the set: 0 is the wheel's, 1..3 the pedals' 0..2.
  void set(int axis, int v) {
    SDL_JoystickSetVirtualAxis(axis == 0 ? wheel_ : pedals_, axis == 0 ? 0 : axis - 1, static_cast<Sint16>(v));
  }
  void set_rest() { set(0, 300), set(1, 32767), set(2, 32767), set(3, 32767); }
  std::vector<double> read() const { return set_->read_axes(); }
  static void key(SDL_Keycode k) {
    SDL_Event e{};
    e.type = SDL_KEYDOWN;
    e.key.keysym.sym = k;
    e.key.state = SDL_PRESSED;
    SDL_PushEvent(&e);
  }
  // Orange pixels (the highlighted bar's colour, 255 140 30) in the frame being drawn.
  int orange_pixels() const {
    const std::vector<uint8_t> px = window_->read_back();
    int n = 0;
    for (size_t i = 0; i < px.size(); i += 4) n += px[i] > 220 && px[i + 1] > 110 && px[i + 1] < 170 && px[i + 2] < 70;
    return n;
  }

  std::unique_ptr<Window> window_;
  std::unique_ptr<ImGuiLayer> ui_;
  SDL_Joystick *wheel_ = nullptr, *pedals_ = nullptr;
  std::unique_ptr<JoystickSet> set_;
};

TEST_F(CalibrationWindow, VirtualWheelTurnedAndConfirmedWithItsButtonCalibratesTheMapping) {
  WindowPrompter p(*window_, *ui_, [this] { return read(); }, set_->devices());
  std::vector<std::string> steps;
  std::vector<int> highlighted, orange;
  // Frame 0: release the button; frame 1: move to the asked position; frame 3: confirm (a button on the wheel,
  // or S to skip the optional clutch).
  p.before_frame = [&](const std::string& text, int frame) {
    if (frame == 0) steps.push_back(text), SDL_JoystickSetVirtualButton(wheel_, 0, 0);
    if (frame == 1) {
      set_rest();
      if (text.find("LEFT") != std::string::npos) set(0, -31000);
      if (text.find("RIGHT") != std::string::npos) set(0, 30000);
      if (text.find("THROTTLE") != std::string::npos) set(3, -32000);
      if (text.find("BRAKE") != std::string::npos) set(1, -30000);
    }
    if (frame == 3) {
      if (text.find("CLUTCH") != std::string::npos) key(SDLK_s);
      else SDL_JoystickSetVirtualButton(wheel_, 0, 1);
    }
    ASSERT_LT(frame, 50) << "the step was not confirmed: " << text;
  };
  p.after_draw = [&](const std::string&, int frame) {
    if (frame != 2) return;
    highlighted.push_back(p.highlighted_axis()), orange.push_back(orange_pixels());
    if (const char* dir = std::getenv("APEX_RENDER_TEST_DUMP")) {  // look at what the assertions see
      std::string err;
      window_->save_png(std::string(dir) + "/calibration_step_" + std::to_string(highlighted.size()) + ".png", err);
    }
  };
  const WheelMapping base = load_wheel_mapping(test::source_path("params/input/wheel.toml"));
  const WheelMapping m = calibrate_wheel(p, [this] { return read(); }, set_->devices(), base);

  ASSERT_EQ(steps.size(), 6u);  // centre, left, right, throttle, brake, clutch
  EXPECT_EQ(p.steps_shown(), 6);
  // The live bars: nothing highlighted while centring (no rest yet) ...
  EXPECT_EQ(highlighted[0], -1);
  EXPECT_LT(orange[0], 20);
  // ... then the steering axis at both locks, the throttle (3) and brake (1) axes as they are pressed (the set's
  // axes: the wheel's 0, then the pedals' 0..2).
  EXPECT_EQ(highlighted[1], 0);
  EXPECT_EQ(highlighted[2], 0);
  EXPECT_EQ(highlighted[3], 3);
  EXPECT_EQ(highlighted[4], 1);
  // The highlighted bar is orange: at the right lock it is 96 % full, about 440 x 19 px (a near-empty one at the
  // left lock shows only its end).
  EXPECT_GT(orange[2], 3000) << "the highlighted bar is drawn orange";
  // The mapping, exactly what the positions were.
  ASSERT_EQ(m.devices.size(), 2u);
  EXPECT_EQ(m.devices[0], "Test Wheel");
  EXPECT_EQ(m.devices[1], "Test Pedals");
  EXPECT_EQ(m.steering.device, 0);
  EXPECT_EQ(m.steering.axis, 0);
  EXPECT_EQ(m.steering.center, 300);
  EXPECT_EQ(m.steering.left, -31000);
  EXPECT_EQ(m.steering.right, 30000);
  EXPECT_EQ(m.throttle.device, 1);
  EXPECT_EQ(m.throttle.axis, 2);
  EXPECT_EQ(m.throttle.pressed, -32000);
  EXPECT_EQ(m.brake.device, 1);
  EXPECT_EQ(m.brake.axis, 0);
  EXPECT_EQ(m.brake.pressed, -30000);
  EXPECT_FALSE(m.clutch.present) << "skipped with S";
  EXPECT_EQ(m.shift_up.button, base.shift_up.button);
}

TEST_F(CalibrationWindow, EscapeCancelsWithAClearError) {
  WindowPrompter p(*window_, *ui_, [this] { return read(); }, set_->devices());
  p.before_frame = [&](const std::string&, int frame) {
    if (frame == 2) key(SDLK_ESCAPE);
  };
  const WheelMapping base = load_wheel_mapping(test::source_path("params/input/wheel.toml"));
  try {
    calibrate_wheel(p, [this] { return read(); }, set_->devices(), base);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("calibration cancelled"), std::string::npos) << e.what();
  }
  EXPECT_EQ(p.steps_shown(), 1);
}

}  // namespace
}  // namespace apex
