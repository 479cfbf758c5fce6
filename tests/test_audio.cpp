// Sound, rendered through OpenAL Soft's loopback device (no sound card, faster than real time): the engine's
// fundamental follows the firing frequency, the skid is silent rolling straight and loud sliding, the horn plays
// while held, and a machine without audio runs silently.
#include <gtest/gtest.h>

#include <cmath>

#include "audio/car_audio.h"
#include "audio/synth.h"
#include "support.h"

namespace apex {
namespace {

constexpr int kRate = 48000;

double rms(const std::vector<int16_t>& x) {
  double s = 0.0;
  for (int16_t v : x) s += double(v) * v;
  return std::sqrt(s / std::max<size_t>(x.size(), 1));
}

// Fundamental [Hz] of the left channel by autocorrelation: the shortest lag whose correlation is within 10 % of
// the best lag's in 40-1000 Hz (a harmonic-rich tone correlates at every multiple of its period).
double fundamental(const std::vector<int16_t>& stereo) {
  std::vector<double> x;
  for (size_t i = 0; i < stereo.size(); i += 2) x.push_back(stereo[i]);
  const int lo = kRate / 1000, hi = kRate / 40;
  std::vector<double> r(hi + 1, 0.0);
  double best = 0.0;
  for (int lag = lo; lag <= hi; ++lag) {
    for (size_t i = 0; i + lag < x.size(); ++i) r[lag] += x[i] * x[i + lag];
    best = std::max(best, r[lag]);
  }
  for (int lag = lo + 1; lag < hi; ++lag)
    if (r[lag] >= 0.9 * best && r[lag] >= r[lag - 1] && r[lag] >= r[lag + 1]) {
      // Parabolic interpolation of the peak for sub-sample accuracy.
      const double d = 0.5 * (r[lag - 1] - r[lag + 1]) / (r[lag - 1] - 2 * r[lag] + r[lag + 1]);
      return kRate / (lag + d);
    }
  return 0.0;
}

SimSnapshot at_rest() {
  SimSnapshot s;
  for (WheelSnapshot& w : s.wheels) w.contact = true;
  return s;
}

struct Rig {
  std::unique_ptr<AudioDevice> dev = AudioDevice::open_loopback(kRate);
  CarAudioSettings set;
  CarParams car = test::c5();
  std::vector<int16_t> play(const SimSnapshot& s, bool horn, double seconds = 0.3) {
    CarAudio audio(*dev, set, car);
    audio.update(s, horn, s.chassis.position, Vec3::UnitX());
    dev->render(kRate / 20);  // let gains settle (OpenAL Soft ramps gain changes)
    return dev->render(static_cast<int>(seconds * kRate));
  }
};

TEST(Audio, EngineFundamentalFollowsTheFiringFrequency) {
  // A V8 four-stroke fires rpm / 60 * 4 times a second: 133.3 Hz at 2000 rpm, 266.7 Hz at 4000, 400 at 6000.
  Rig rig;
  ASSERT_FALSE(rig.dev->silent()) << rig.dev->warning();
  rig.set.skid_gain = rig.set.horn_gain = rig.set.wind_gain = 0.0;
  for (double rpm : {2000.0, 4000.0, 6000.0}) {
    SimSnapshot s = at_rest();
    s.engine_speed = units::rpm_to_rad_per_s(rpm);
    s.engine_throttle = 0.6;
    const double f = fundamental(rig.play(s, false));
    EXPECT_NEAR(f, audio::firing_frequency(rpm, 8), 0.02 * audio::firing_frequency(rpm, 8)) << rpm << " rpm";
  }
  // The cylinder count is the car's (engine.cylinders): a four-cylinder at 4000 rpm fires at 133.3 Hz.
  rig.car.engine.cylinders = 4;
  SimSnapshot s = at_rest();
  s.engine_speed = units::rpm_to_rad_per_s(4000.0);
  s.engine_throttle = 0.6;
  EXPECT_NEAR(fundamental(rig.play(s, false)), audio::firing_frequency(4000.0, 4), 0.02 * 133.3);
}

TEST(Audio, LoadChangesTheTimbreAndTheLimiterCutIsHeard) {
  // The same rpm on load (rich harmonics) and on the limiter's fuel cut (effective throttle 0: the dull overrun
  // loop) sound different: the cut removes upper harmonics, so the signal crosses zero far less often.
  Rig rig;
  rig.set.skid_gain = rig.set.horn_gain = rig.set.wind_gain = 0.0;
  SimSnapshot s = at_rest();
  s.engine_speed = units::rpm_to_rad_per_s(5900.0);
  s.engine_throttle = 1.0;
  const auto on = rig.play(s, false);
  s.engine_throttle = 0.0;
  const auto cut = rig.play(s, false);
  const auto crossings = [](const std::vector<int16_t>& x) {
    int n = 0;
    for (size_t i = 2; i < x.size(); i += 2) n += (x[i - 2] < 0) != (x[i] < 0);
    return n;
  };
  EXPECT_GT(rms(cut), 500.0);  // the overrun loop still sounds
  EXPECT_GT(crossings(on), 1.3 * crossings(cut));
}

TEST(Audio, SkidIsSilentRollingStraightAndLoudSliding) {
  Rig rig;
  rig.set.engine_gain = rig.set.horn_gain = rig.set.wind_gain = 0.0;
  SimSnapshot s = at_rest();
  for (WheelSnapshot& w : s.wheels) w.slip_ratio = 0.01, w.slip_angle = 0.005;  // rolling straight
  EXPECT_LT(rms(rig.play(s, false)), 1.0);
  for (WheelSnapshot& w : s.wheels) w.slip_ratio = -0.5;  // locked-up slide
  EXPECT_GT(rms(rig.play(s, false)), 1000.0);
  for (WheelSnapshot& w : s.wheels) w.contact = false;  // in the air: nothing to squeal on
  EXPECT_LT(rms(rig.play(s, false)), 1.0);
}

TEST(Audio, HornPlaysWhileHeld) {
  Rig rig;
  rig.set.engine_gain = rig.set.skid_gain = rig.set.wind_gain = 0.0;
  const SimSnapshot s = at_rest();
  EXPECT_LT(rms(rig.play(s, false)), 1.0);
  const auto on = rig.play(s, true);
  EXPECT_GT(rms(on), 1000.0);
  // A two-tone horn: strong at 440 and 554 Hz, little between them (Goertzel power at 500 Hz).
  const auto power = [&](double f) {
    const double w = 2.0 * M_PI * f / kRate, c = 2.0 * std::cos(w);
    double s1 = 0.0, s2 = 0.0;
    for (size_t i = 0; i < on.size(); i += 2) {
      const double s0 = on[i] + c * s1 - s2;
      s2 = s1, s1 = s0;
    }
    return s1 * s1 + s2 * s2 - c * s1 * s2;
  };
  EXPECT_GT(power(440.0), 100.0 * power(500.0));
  EXPECT_GT(power(554.0), 100.0 * power(500.0));
}

TEST(Audio, WindRisesWithSpeed) {
  Rig rig;
  rig.set.engine_gain = rig.set.skid_gain = rig.set.horn_gain = 0.0;
  SimSnapshot s = at_rest();
  s.speed = 10.0;
  const double slow = rms(rig.play(s, false));
  s.speed = 50.0;
  EXPECT_GT(rms(rig.play(s, false)), 5.0 * slow);
}

TEST(Audio, NoDeviceIsSilentNotAnError) {
  // A silent device (what open_default gives without a sound card): CarAudio accepts it and does nothing.
  std::unique_ptr<AudioDevice> dev = AudioDevice::open_default();
  CarAudio audio(*dev, CarAudioSettings{}, test::c5());
  audio.update(at_rest(), true, Vec3::Zero(), Vec3::UnitX());
  if (dev->silent()) {
    EXPECT_FALSE(dev->warning().empty());
  } else {
    EXPECT_TRUE(dev->warning().empty());
  }
}

}  // namespace
}  // namespace apex
