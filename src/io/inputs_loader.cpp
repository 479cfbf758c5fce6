#include "io/inputs_loader.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "core/assert.h"
#include "core/units.h"
#include "io/toml_reader.h"

namespace apex {
namespace {

// Linear interpolation in a time-sorted, non-empty point list, held constant outside it.
template <typename P>
double interpolate(const std::vector<P>& p, double t) {
  if (t <= p.front().t) return p.front().v;
  if (t >= p.back().t) return p.back().v;
  const auto hi = std::upper_bound(p.begin(), p.end(), t, [](double x, const P& q) { return x < q.t; });
  const auto lo = hi - 1;
  const double s = (t - lo->t) / (hi->t - lo->t);
  return lo->v + s * (hi->v - lo->v);
}

// The last step at or before t, or `before` when t precedes every step.
template <typename T>
T step_value(const std::vector<std::pair<double, T>>& steps, double t, T before) {
  const auto it = std::upper_bound(steps.begin(), steps.end(), t,
                                   [](double x, const std::pair<double, T>& s) { return x < s.first; });
  return it == steps.begin() ? before : std::prev(it)->second;
}

int parse_gear(const std::string& g) {
  if (g == "R") return kGearReverse;
  if (g == "N") return kGearNeutral;
  return g[0] - '0';  // "1".."9", already checked by the reader
}

}  // namespace

InputSchedule InputSchedule::load(const std::string& path) {
  const TomlTable root = TomlTable::load(path);
  const std::vector<TomlTable> keys = root.table_array("keyframe", 1);
  const Range unit = Range::closed(0.0, 1.0);
  InputSchedule s;
  std::vector<double> times;
  for (const TomlTable& k : keys) {
    const double t = k.number("time_s", Range::at_least(0.0));
    times.push_back(t);
    auto add = [&](Channel c, std::string_view key, const Range& range, double scale) {
      if (const auto v = k.optional_number(key, range)) s.channels_[c].push_back({t, *v * scale});
    };
    add(kThrottle, "throttle", unit, 1.0);
    add(kBrake, "brake", unit, 1.0);
    add(kClutch, "clutch", unit, 1.0);
    add(kHandbrake, "handbrake", unit, 1.0);
    add(kSteer, "steer_deg", Range::any(), units::deg_to_rad(1.0));
    add(kSteeringWheel, "steering_wheel_deg", Range::any(), units::deg_to_rad(1.0));
    if (const auto g = k.optional_string_enum("gear", {"R", "N", "1", "2", "3", "4", "5", "6", "7", "8", "9"})) {
      s.gear_steps_.emplace_back(t, parse_gear(*g));
      s.gear_where_.push_back(Error{k.file(), k.line_of("gear"), k.key_path("gear"), ""});
    }
    if (const auto a = k.optional_boolean("automatic")) s.automatic_steps_.emplace_back(t, *a);
  }
  root.finish();
  // After finish(): a missing time_s is reported as missing, not as out of order.
  for (std::size_t i = 1; i < times.size(); ++i) {
    if (!(times[i] > times[i - 1])) keys[i].fail("time_s", "must be strictly ascending");
  }
  s.end_time_ = times.empty() ? 0.0 : times.back();
  return s;
}

void InputSchedule::check_gears(int forward_gears) const {
  for (std::size_t i = 0; i < gear_steps_.size(); ++i) {
    if (gear_steps_[i].second > forward_gears) {
      Error e = gear_where_[i];
      e.message = "gear " + std::to_string(gear_steps_[i].second) + ", but the car has " +
                  std::to_string(forward_gears) + " forward gears";
      throw InputError(e);
    }
  }
}

InputSchedule InputSchedule::constant(const DriverInputs& inputs) {
  InputSchedule s;
  s.base_ = inputs;
  s.base_.shift_up = false;
  s.base_.shift_down = false;
  return s;
}

DriverInputs InputSchedule::at(double t_s) const {
  APEX_ASSERT(std::isfinite(t_s));
  DriverInputs in = base_;
  double* const fields[kChannelCount] = {&in.throttle, &in.brake, &in.clutch, &in.handbrake, &in.steer_angle,
                                          &in.steering_wheel_angle};
  for (int c = 0; c < kChannelCount; ++c) {
    if (!channels_[c].empty()) *fields[c] = interpolate(channels_[c], t_s);
  }
  in.gear = step_value(gear_steps_, t_s, base_.gear);
  in.automatic = step_value(automatic_steps_, t_s, base_.automatic);
  in.shift_up = false;
  in.shift_down = false;
  return in;
}

}  // namespace apex
