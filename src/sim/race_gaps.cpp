#include "sim/race_gaps.h"

#include <algorithm>

namespace apex {

namespace {
constexpr double kSpacing = 2.0;  // [m] between samples
}

void RaceGaps::update(double t, const std::vector<double>& distance) {
  now_ = t;
  if (history_.size() < distance.size()) history_.resize(distance.size());
  for (size_t k = 0; k < distance.size(); ++k) {
    std::vector<Sample>& h = history_[k];
    if (h.empty() || distance[k] >= h.back().d + kSpacing) h.push_back({distance[k], t});
  }
}

std::optional<double> RaceGaps::since(int from, double d) const {
  if (from < 0 || static_cast<size_t>(from) >= history_.size()) return std::nullopt;
  const std::vector<Sample>& h = history_[static_cast<size_t>(from)];
  if (h.empty() || d < h.front().d || d > h.back().d) return std::nullopt;
  // The first sample at or beyond d, and the time interpolated between it and the one before.
  const auto it = std::lower_bound(h.begin(), h.end(), d, [](const Sample& s, double x) { return s.d < x; });
  if (it == h.begin()) return now_ - it->t;
  const Sample& a = *(it - 1);
  const Sample& b = *it;
  const double u = b.d > a.d ? (d - a.d) / (b.d - a.d) : 1.0;
  return now_ - (a.t + u * (b.t - a.t));
}

}  // namespace apex
