#include "audio/synth.h"

#include <algorithm>
#include <cmath>

namespace apex::audio {
namespace {

std::vector<int16_t> normalise(const std::vector<double>& x, double peak) {
  double m = 1e-12;
  for (double v : x) m = std::max(m, std::fabs(v));
  std::vector<int16_t> out(x.size());
  for (size_t i = 0; i < x.size(); ++i) out[i] = static_cast<int16_t>(std::lround(x[i] / m * peak * 32767.0));
  return out;
}

}  // namespace

std::vector<int16_t> engine_loop(double rolloff) {
  std::vector<double> x(kSampleRate, 0.0);
  for (int k = 1; k <= 16; ++k) {
    const double a = std::pow(k, -rolloff);
    const double phase = 0.7 * k * k;  // fixed, spread phases: a less buzzy crest than all-zero phases
    for (int i = 0; i < kSampleRate; ++i) x[i] += a * std::sin(2.0 * M_PI * kEngineBaseHz * k * i / kSampleRate + phase);
  }
  return normalise(x, 0.8);
}

std::vector<int16_t> noise_loop(double centre_hz, double q, uint32_t seed) {
  // Two passes so the filter's start-up transient is gone and the end joins the start smoothly.
  const double w = 2.0 * M_PI * centre_hz / kSampleRate, r = std::exp(-w / (2.0 * q));
  const double a1 = 2.0 * r * std::cos(w), a2 = -r * r;
  std::vector<double> x(kSampleRate);
  uint32_t s = seed ? seed : 1u;
  double y1 = 0.0, y2 = 0.0;
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < kSampleRate; ++i) {
      s ^= s << 13, s ^= s >> 17, s ^= s << 5;  // xorshift32: deterministic white noise
      const double n = (s / 4294967295.0) * 2.0 - 1.0;
      const double y = (1.0 - r) * n + a1 * y1 + a2 * y2;
      y2 = y1, y1 = y;
      x[i] = y;
    }
  // Cross-fade the last 10 ms into the first so the loop point is seamless.
  const int f = kSampleRate / 100;
  std::vector<double> head(x.begin(), x.begin() + f);
  for (int i = 0; i < f; ++i) {
    const double t = static_cast<double>(i) / f;
    x[i] = t * head[i] + (1.0 - t) * x[kSampleRate - f + i];
  }
  x.resize(kSampleRate - f);
  return normalise(x, 0.7);
}

std::vector<int16_t> horn_loop(double tone1_hz, double tone2_hz) {
  std::vector<double> x(kSampleRate, 0.0);
  for (double f : {tone1_hz, tone2_hz})
    for (int k = 1; k <= 9; k += 2)
      for (int i = 0; i < kSampleRate; ++i) x[i] += std::sin(2.0 * M_PI * f * k * i / kSampleRate) / (k * k);
  return normalise(x, 0.8);
}

}  // namespace apex::audio
