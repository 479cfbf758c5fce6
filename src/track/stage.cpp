#include "track/stage.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace apex {
namespace {

// A gate of width w [m] centred at `centre`, square to the horizontal direction of travel `dir` (unit).
Gate gate_across(const char* name, const Vec3& centre, const Vec2& dir, double w) {
  const Vec3 left(-dir.y() * 0.5 * w, dir.x() * 0.5 * w, 0.0);
  return Gate{name, centre + left, centre - left};
}

}  // namespace

void place_stage_gates(Track& track) {
  const std::vector<Vec3>& c = track.centerline;
  const size_t n = c.size();
  if (track.ground.path_closed || n < 3) return;
  const auto width = [&](size_t i) {
    if (i < track.centerline_widths.size()) return track.centerline_widths[i];
    return track.road_width > 0.0 ? track.road_width : 12.0;
  };
  // The direction of segment i -> i + 1 in plan view, or nothing for a segment of no horizontal length.
  const auto direction = [&](size_t i, Vec2& d) {
    d = (c[i + 1] - c[i]).head<2>();
    const double len = d.norm();
    if (!(len > 1e-9)) return false;
    d /= len;
    return true;
  };
  if (!track.has_start_finish) {
    // The segment nearest the spawn (in plan view) and the spawn's foot on it.
    const Vec2 sp = track.ground.spawn_position.head<2>();
    size_t best = 0;
    double best_d2 = std::numeric_limits<double>::infinity(), best_u = 0.0;
    for (size_t i = 0; i + 1 < n; ++i) {
      const Vec2 a = c[i].head<2>(), ab = c[i + 1].head<2>() - a;
      const double u = ab.squaredNorm() > 0.0 ? std::clamp((sp - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      const double d2 = (a + u * ab - sp).squaredNorm();
      if (d2 < best_d2) best_d2 = d2, best = i, best_u = u;
    }
    Vec2 d;
    if (direction(best, d)) {
      const Vec3 foot = c[best] + best_u * (c[best + 1] - c[best]);
      const Vec3 centre(foot.x() + kStageStartAhead * d.x(), foot.y() + kStageStartAhead * d.y(),
                        track.ground.spawn_position.z());
      track.start_finish = gate_across("start", centre, d, width(best));
      track.has_start_finish = true;
      track.start_placed = true;
    }
  }
  if (!track.finish) {
    // Back from the end along the line by kStageFinishBeforeEnd (none on a line shorter than that).
    double left = kStageFinishBeforeEnd;
    for (size_t j = n - 1; j > 0; --j) {
      const double len = (c[j] - c[j - 1]).head<2>().norm();
      if (len < left) {
        left -= len;
        continue;
      }
      Vec2 d;
      if (direction(j - 1, d)) {  // len >= left > 0: it has a direction
        track.finish = gate_across("finish", c[j] + (left / len) * (c[j - 1] - c[j]), d, width(j));
        track.finish_placed = true;
      }
      break;
    }
  }
}

}  // namespace apex
