#include "sim/ghost.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace apex {
namespace {

constexpr size_t kFloatsPerSample = 7 + 5 * kNumWheels;

GhostSample mix(const GhostSample& a, const GhostSample& b, float u) {
  GhostSample s;
  s.position = a.position + u * (b.position - a.position);
  s.orientation = a.orientation.slerp(u, b.orientation);
  for (int i = 0; i < kNumWheels; ++i) {
    const GhostWheel &p = a.wheels[i], &q = b.wheels[i];
    s.wheels[i].center = p.center + u * (q.center - p.center);
    s.wheels[i].steer = p.steer + u * (q.steer - p.steer);
    s.wheels[i].spin_angle = p.spin_angle + u * (q.spin_angle - p.spin_angle);
  }
  return s;
}

// The car between two snapshots at fraction u, its rolling angles between `spin_a` and `spin_b`.
GhostSample between(const SimSnapshot& a, const SimSnapshot& b, double u, const std::array<double, kNumWheels>& spin_a,
                    const std::array<double, kNumWheels>& spin_b) {
  GhostSample s;
  s.position = (a.chassis.position + u * (b.chassis.position - a.chassis.position)).cast<float>();
  s.orientation = a.chassis.orientation.slerp(u, b.chassis.orientation).cast<float>();
  for (int i = 0; i < kNumWheels; ++i) {
    const WheelSnapshot &p = a.wheels[i], &q = b.wheels[i];
    s.wheels[i].center = (p.center + u * (q.center - p.center)).cast<float>();
    s.wheels[i].steer = static_cast<float>(lerp(p.steer, q.steer, u));
    s.wheels[i].spin_angle = static_cast<float>(lerp(spin_a[i], spin_b[i], u));
  }
  return s;
}

template <class F>
void each_float(GhostSample& s, F&& f) {
  for (int k = 0; k < 3; ++k) f(s.position[k]);
  f(s.orientation.w()), f(s.orientation.x()), f(s.orientation.y()), f(s.orientation.z());
  for (GhostWheel& w : s.wheels) {
    for (int k = 0; k < 3; ++k) f(w.center[k]);
    f(w.steer), f(w.spin_angle);
  }
}

}  // namespace

std::optional<GhostSample> GhostLap::at(double t) const {
  if (samples.empty() || !(t >= 0.0) || t > lap_time) return std::nullopt;
  const double x = t * sample_hz;
  const size_t i = static_cast<size_t>(x);
  if (i + 1 >= samples.size()) return samples.back();
  // Samples are 1 / sample_hz apart except the last, the crossing at lap_time: the interval before it is shorter.
  const double ti = static_cast<double>(i) / sample_hz;
  const double next = i + 2 == samples.size() ? lap_time : static_cast<double>(i + 1) / sample_hz;
  const double u = next > ti ? std::clamp((t - ti) / (next - ti), 0.0, 1.0) : 1.0;
  return mix(samples[i], samples[i + 1], static_cast<float>(u));
}

std::string encode_ghost(const GhostLap& lap) {
  std::string out;
  out.reserve(lap.samples.size() * kFloatsPerSample * 4);
  for (GhostSample s : lap.samples)
    each_float(s, [&](float& v) {
      uint32_t bits;
      std::memcpy(&bits, &v, 4);
      for (int b = 0; b < 4; ++b) out.push_back(static_cast<char>((bits >> (8 * b)) & 0xff));
    });
  return out;
}

std::vector<GhostSample> decode_ghost(const std::string& bytes) {
  const size_t per = kFloatsPerSample * 4;
  if (bytes.empty() || bytes.size() % per != 0)
    throw std::invalid_argument("a ghost of " + std::to_string(bytes.size()) + " bytes is not whole samples of " +
                                std::to_string(per));
  std::vector<GhostSample> v(bytes.size() / per);
  size_t pos = 0;
  for (GhostSample& s : v)
    each_float(s, [&](float& f) {
      uint32_t bits = 0;
      for (int b = 0; b < 4; ++b) bits |= static_cast<uint32_t>(static_cast<unsigned char>(bytes[pos++])) << (8 * b);
      std::memcpy(&f, &bits, 4);
      if (!std::isfinite(f)) throw std::invalid_argument("a ghost sample holds a value that is not finite");
    });
  return v;
}

void GhostRecorder::rebase() {
  // Whole turns off the rolling angles at a lap's start: the angle drawn is the same, and a float keeps its bits.
  constexpr double kTurn = 6.283185307179586;
  for (int i = 0; i < kNumWheels; ++i) {
    const double whole = kTurn * std::floor(spin_prev_[i] / kTurn);
    spin_prev_[i] -= whole, spin_cur_[i] -= whole;
  }
}

void GhostRecorder::sample(const SimSnapshot& prev, const SimSnapshot& cur, double until) {
  const double span = cur.time - prev.time;
  for (;;) {
    const double ts = lap_start_ + static_cast<double>(samples_.size()) / hz_;
    if (ts > until || ts > cur.time) break;
    const double u = span > 0.0 ? clamp((ts - prev.time) / span, 0.0, 1.0) : 1.0;
    samples_.push_back(between(prev, cur, u, spin_prev_, spin_cur_));
  }
}

std::optional<GhostLap> GhostRecorder::update(const SimSnapshot& prev, const SimSnapshot& cur, const LapTimer& timer) {
  const double dt = cur.time - prev.time;
  spin_prev_ = spin_cur_;
  for (int i = 0; i < kNumWheels; ++i) spin_cur_[i] += 0.5 * (prev.wheels[i].spin + cur.wheels[i].spin) * dt;
  std::optional<GhostLap> done;
  if (timer.laps().size() > laps_seen_) {
    laps_seen_ = timer.laps().size();
    const LapTime& lap = timer.laps().back();
    if (recording_) {
      sample(prev, cur, lap.end);
      const double u = dt > 0.0 ? clamp((lap.end - prev.time) / dt, 0.0, 1.0) : 1.0;
      GhostLap g;
      g.lap_time = lap.time;
      g.sample_hz = hz_;
      g.valid = lap.valid;
      g.samples = std::move(samples_);
      g.samples.push_back(between(prev, cur, u, spin_prev_, spin_cur_));  // the crossing itself: the ghost's end
      done = std::move(g);
    }
    samples_.clear();
    recording_ = timer.timing();
    standing_ = false;
    lap_start_ = lap.end;
    rebase();
  } else if (!timer.timing()) {
    recording_ = standing_ = false;  // the out-lap, or a lap abandoned by a reset
    samples_.clear();
  } else if (!recording_ && !standing_ && timer.before_line()) {
    standing_ = true;  // a standing start's lap 1 (timed from the grid): from rest, not a lap to chase
  } else if (!recording_ && !standing_) {
    recording_ = true;  // the first crossing after an out-lap
    lap_start_ = cur.time - timer.current(cur.time);
    samples_.clear();
    rebase();
  }
  if (recording_) sample(prev, cur, cur.time);
  return done;
}

}  // namespace apex
