#include "sim/replay.h"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "sim/state_hash.h"

namespace apex {

uint64_t ReplayData::last_step() const {
  if (keyframes.empty()) return 0;
  uint64_t s = keyframes.front().steps;
  for (const ReplayInputs& in : inputs) {
    if (in.first_step != s) break;
    s += in.steps;
  }
  return s;
}

double ReplayData::duration() const { return keyframes.empty() ? 0.0 : keyframes.back().time; }

uint64_t content_hash(std::string_view bytes) {
  uint64_t h = 1469598103934665603ull;
  for (char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

uint64_t ground_hash(const GroundMesh& g) {
  StateHasher h;
  h.add(g.vertices);
  if (g.terrain) {  // a terrain is part of the ground: its heights, placement and surface
    h.add(g.terrain->heights);
    h.add(g.terrain->cell);
    h.add(g.terrain->x_min);
    h.add(g.terrain->y_max);
    h.add_word(static_cast<uint64_t>(g.terrain->columns));
    h.add_word(static_cast<uint64_t>(g.terrain->surface));
  }
  for (uint32_t i : g.indices) h.add_word(i);
  for (uint16_t s : g.triangle_surface) h.add_word(s);
  for (const Surface& s : g.surfaces) {
    h.add(s.friction);
    h.add(s.rolling_resistance);
    h.add_word(static_cast<uint64_t>(s.kind));
  }
  return h.value();
}

StateDifference first_difference(const SimCarState& a, const SimCarState& b) {
  // Both states' fields in visit_fields order, side by side, compared by their bits (NaN == NaN, -0 != +0).
  SimCarState x = a, y = b;
  struct Field {
    std::string name;
    uint64_t bits;
    std::string text;
  };
  std::vector<Field> fx;
  const auto collect = [](std::vector<Field>& out) {
    return [&out](const std::string& name, auto& v) {
      using T = std::remove_reference_t<decltype(v)>;
      char text[40];
      uint64_t bits = 0;
      if constexpr (std::is_same_v<T, double>) {
        std::memcpy(&bits, &v, sizeof bits);
        std::snprintf(text, sizeof text, "%.17g", v);
      } else if constexpr (std::is_same_v<T, bool>) {
        bits = v ? 1 : 0;
        std::snprintf(text, sizeof text, "%s", v ? "true" : "false");
      } else {
        bits = static_cast<uint64_t>(v);
        std::snprintf(text, sizeof text, "%" PRId64, static_cast<int64_t>(v));
      }
      out.push_back(Field{name, bits, text});
    };
  };
  std::vector<Field> fy;
  visit_fields(x, collect(fx));
  visit_fields(y, collect(fy));
  for (size_t i = 0; i < fx.size(); ++i)
    if (fx[i].bits != fy[i].bits) return StateDifference{fx[i].name, fx[i].text, fy[i].text};
  return {};
}

namespace {

std::optional<ReplayDivergence> compare(const WorldState& recorded, const WorldState& now, const ReplayData& data) {
  const auto world_difference = [&](const char* what, const std::string& a, const std::string& b) {
    ReplayDivergence d;
    d.step = recorded.steps;
    d.time = recorded.time;
    d.difference = StateDifference{what, a, b};
    return d;
  };
  if (recorded.steps != now.steps)
    return world_difference("steps", std::to_string(recorded.steps), std::to_string(now.steps));
  if (std::memcmp(&recorded.time, &now.time, sizeof now.time) != 0) {
    char a[40], b[40];
    std::snprintf(a, sizeof a, "%.17g", recorded.time);
    std::snprintf(b, sizeof b, "%.17g", now.time);
    return world_difference("time", a, b);
  }
  if (recorded.random_seed != now.random_seed)
    return world_difference("ode_random_seed", std::to_string(recorded.random_seed), std::to_string(now.random_seed));
  if (recorded.cars.size() != now.cars.size())
    return world_difference("cars", std::to_string(recorded.cars.size()), std::to_string(now.cars.size()));
  for (size_t k = 0; k < now.cars.size(); ++k) {
    StateDifference diff = first_difference(recorded.cars[k], now.cars[k]);
    if (diff.empty()) continue;
    ReplayDivergence d;
    d.step = recorded.steps;
    d.time = recorded.time;
    d.car = static_cast<CarId>(k);
    d.car_name = k < data.header.cars.size() ? data.header.cars[k].name : "";
    d.difference = std::move(diff);
    return d;
  }
  return std::nullopt;
}

}  // namespace

size_t keyframe_at(const ReplayData& data, double time) {
  size_t k = 0;
  for (size_t i = 0; i < data.keyframes.size(); ++i)
    if (data.keyframes[i].time <= time) k = i;
  return k;
}

ReplayPlayback::ReplayPlayback(World& world, const ReplayData& data, size_t from) : world_(world), data_(data) {
  if (from >= data.keyframes.size()) throw std::invalid_argument("ReplayPlayback: no keyframe " + std::to_string(from));
  world.restore_state(data.keyframes[from]);
  in_.resize(static_cast<size_t>(world.car_count()));
}

void ReplayPlayback::seek(double t) {
  world_.restore_state(data_.keyframes[keyframe_at(data_, t)]);
  chunk_ = 0;
  const double dt = world_.dt();
  while (world_.time() + dt <= t + 1e-3 * dt && step()) {
  }
}

bool ReplayPlayback::step() {
  const uint64_t now = world_.steps();
  while (chunk_ < data_.inputs.size() && data_.inputs[chunk_].first_step + data_.inputs[chunk_].steps <= now) ++chunk_;
  if (chunk_ >= data_.inputs.size() || data_.inputs[chunk_].first_step > now) return false;  // the end, or a gap
  const ReplayInputs& c = data_.inputs[chunk_];
  const size_t cars = in_.size();
  if (c.cars != cars) throw std::invalid_argument("ReplayPlayback: an inputs chunk for another field");
  std::copy_n(c.inputs.begin() + static_cast<std::ptrdiff_t>((now - c.first_step) * cars), cars, in_.begin());
  world_.step(in_);
  for (const ReplayOverride& o : c.overrides)
    if (o.step == world_.steps()) world_.car(o.car).restore_state(o.state);
  return true;
}

VerifyResult verify_replay(World& world, const ReplayData& data, size_t from,
                           const std::function<void(size_t)>& on_keyframe,
                           const std::function<void(const World&)>& on_step) {
  ReplayPlayback play(world, data, from);
  VerifyResult r;
  r.from_time = r.to_time = data.keyframes[from].time;
  size_t next_key = from + 1;
  while (play.step()) {
    ++r.steps;
    if (on_step) on_step(world);
    while (next_key < data.keyframes.size() && data.keyframes[next_key].steps < world.steps()) ++next_key;
    if (next_key < data.keyframes.size() && data.keyframes[next_key].steps == world.steps()) {
      r.divergence = compare(data.keyframes[next_key], world.save_state(), data);
      ++r.keyframes_compared;
      r.to_time = data.keyframes[next_key].time;
      if (on_keyframe) on_keyframe(next_key);
      ++next_key;
      if (r.divergence) return r;
    }
  }
  return r;
}

}  // namespace apex
