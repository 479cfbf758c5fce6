// Keyboard driving: the steering rate falls with speed, the wheel returns to centre, pedals ramp, shift and gearbox
// keys act on the press, the throttle pulls away in the automatic; the bindings file is strict.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "io/keyboard_loader.h"
#include "support.h"
#include "track_fixtures.h"

namespace apex {
namespace {

using test::source_path;

struct Keys {
  bool down[kNumKeyActions] = {};
};

TEST(Keyboard, SteeringRateFallsWithSpeedAndReturnsToCentre) {
  const KeyBindings b = load_key_bindings(source_path("params/input/keyboard.toml"));
  const double dt = 1.0 / 120.0;
  // Parking: full lock (480 deg) within a second at 540 deg/s.
  KeyboardDriver park(b.steering);
  Keys k;
  k.down[kActSteerLeft] = true;
  double t = 0.0;
  while (park.steering_wheel_angle() < b.steering.lock - 1e-9 && t < 5.0) park.update(k.down, 0.0, dt), t += dt;
  EXPECT_NEAR(t, b.steering.lock / b.steering.rate_standstill, dt + 1e-9);
  EXPECT_LT(t, 1.0);
  // At 40 m/s (144 km/h) the rate is a third: r0 / (1 + 40 / 20). Half a second of key gives that much angle.
  KeyboardDriver fast(b.steering);
  for (int i = 0; i < 60; ++i) fast.update(k.down, 40.0, dt);
  EXPECT_NEAR(fast.steering_wheel_angle(), 0.5 * b.steering.rate_standstill / 3.0, 1e-9);
  // Released: back to exactly centre, twice as fast as it turned.
  k.down[kActSteerLeft] = false;
  for (int i = 0; i < 29; ++i) fast.update(k.down, 40.0, dt);
  EXPECT_GT(fast.steering_wheel_angle(), 0.0);
  for (int i = 0; i < 2; ++i) fast.update(k.down, 40.0, dt);
  EXPECT_EQ(fast.steering_wheel_angle(), 0.0);
}

TEST(Keyboard, PedalsRampAndShiftKeysActOnThePress) {
  const KeyBindings b = load_key_bindings(source_path("params/input/keyboard.toml"));
  KeyboardDriver d(b.steering);
  Keys k;
  k.down[kActThrottle] = true;
  DriverInputs in = d.update(k.down, 0.0, 0.1);
  EXPECT_NEAR(in.throttle, 0.4, 1e-12);  // 4 per second
  for (int i = 0; i < 5; ++i) in = d.update(k.down, 0.0, 0.1);
  EXPECT_EQ(in.throttle, 1.0);
  k.down[kActShiftUp] = true;
  EXPECT_TRUE(d.update(k.down, 0.0, 0.01).shift_up);
  EXPECT_FALSE(d.update(k.down, 0.0, 0.01).shift_up);  // held: one request only
  k.down[kActToggleGearbox] = true;
  EXPECT_FALSE(d.update(k.down, 0.0, 0.01).automatic);
  EXPECT_FALSE(d.update(k.down, 0.0, 0.01).automatic);  // held: no second toggle
  k.down[kActToggleGearbox] = false;
  d.update(k.down, 0.0, 0.01);
  k.down[kActToggleGearbox] = true;
  EXPECT_TRUE(d.update(k.down, 0.0, 0.01).automatic);
}

// A person presses Up in the automatic: the car starts in neutral, the automatic selects first (as D does) and
// the car pulls away: over 8 m/s after 3 s (the C5 does 0-60 mph in about 5 s). In manual, neutral stays
// neutral until a shift key, and the engine only revs.
TEST(Keyboard, ThrottleInTheAutomaticPullsAwayFromNeutral) {
  const KeyBindings b = load_key_bindings(source_path("params/input/keyboard.toml"));
  for (bool automatic : {true, false}) {
    Simulation sim(test::c5(), make_ground("flat"), test::at_rate(120));
    ASSERT_EQ(sim.snapshot().gear, kGearNeutral);
    KeyboardDriver d(b.steering);
    Keys k;
    if (!automatic) {
      k.down[kActToggleGearbox] = true;
      d.update(k.down, 0.0, sim.dt());
      k.down[kActToggleGearbox] = false;
    }
    k.down[kActThrottle] = true;
    for (int i = 0; i < 360; ++i) {
      DriverInputs in = d.update(k.down, sim.snapshot().speed, sim.dt());
      engage_first_from_neutral(in, sim.snapshot().gear);
      sim.step(in);
    }
    if (automatic) {
      EXPECT_GT(sim.snapshot().speed, 8.0);
      EXPECT_GE(sim.snapshot().gear, 1);
    } else {
      EXPECT_LT(sim.snapshot().speed, 0.05);
      EXPECT_EQ(sim.snapshot().gear, kGearNeutral);
    }
  }
}

TEST(Keyboard, BindingsFileIsStrict) {
  const KeyBindings b = load_key_bindings(source_path("params/input/keyboard.toml"));
  ASSERT_EQ(b.keys[kActThrottle].size(), 1u);
  EXPECT_EQ(b.keys[kActThrottle][0], "Up");
  const std::string dir = test::temp_dir("keys");
  std::string text;
  {
    std::ifstream f(source_path("params/input/keyboard.toml"));
    text.assign(std::istreambuf_iterator<char>(f), {});
  }
  const auto error_of = [&](const std::string& t) {
    test::write_file(dir + "/k.toml", t);
    try {
      load_key_bindings(dir + "/k.toml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  std::string typo = text;
  typo.replace(typo.find("horn = "), 7, "horm = ");
  EXPECT_NE(error_of(typo).find("keys.horm: unknown key"), std::string::npos);
  std::string list = text;
  list.replace(list.find("throttle = \"Up\""), 15, "throttle = [\"Up\", \"W\"]");
  test::write_file(dir + "/k.toml", list);
  EXPECT_EQ(load_key_bindings(dir + "/k.toml").keys[kActThrottle].size(), 2u);
  // The optional actions (replay keys, restart) may be left out, as by a file written before them: they get their
  // defaults; the driving ones may not.
  EXPECT_EQ(b.keys[kActRestart], std::vector<std::string>{"Backspace"});
  std::string old_file = text;
  old_file.erase(old_file.find("restart = "), old_file.find('\n', old_file.find("restart = ")) - old_file.find("restart = ") + 1);
  test::write_file(dir + "/k.toml", old_file);
  EXPECT_EQ(load_key_bindings(dir + "/k.toml").keys[kActRestart], std::vector<std::string>{"Backspace"});
  std::string no_reset = text;
  no_reset.erase(no_reset.find("reset = "), no_reset.find('\n', no_reset.find("reset = ")) - no_reset.find("reset = ") + 1);
  EXPECT_NE(error_of(no_reset).find("keys.reset"), std::string::npos) << error_of(no_reset);
}

}  // namespace
}  // namespace apex
