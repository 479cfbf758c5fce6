// A closed line around a track, located by arc length (LoopPath), and the racing line inside the track's corridor:
// the line of least curvature between the road edges (less a margin for the car), the classic minimum-curvature
// line of racing-line optimisers and of TORCS's K1999 robot (Coulom 2002).
#pragma once
#include <vector>

#include "core/math.h"

namespace apex {

/// Where a point lies relative to a LoopPath.
struct PathPosition {
  double s = 0.0;        ///< [m] arc length of the nearest point, in [0, length)
  double lateral = 0.0;  ///< [m] signed distance, positive to the left of the direction of travel
  size_t segment = 0;    ///< the nearest segment (a hint for the next search)
};

/// A closed polyline with arc length: points by s, tangents, normals, and the projection of a point found by a
/// search near a hint (cars move a few metres per step; a whole search only when the hint is far off).
class LoopPath {
 public:
  LoopPath() = default;
  explicit LoopPath(std::vector<Vec2> points);  ///< at least 3 distinct points, the last not repeating the first
  double length() const { return length_; }
  size_t size() const { return p_.size(); }
  const std::vector<Vec2>& points() const { return p_; }
  double s_at(size_t i) const { return s_[i]; }
  Vec2 point(double s) const;
  Vec2 tangent(double s) const;  ///< unit
  Vec2 normal(double s) const { const Vec2 t = tangent(s); return Vec2(-t.y(), t.x()); }  ///< unit, to the left
  /// Signed curvature [1/m] at s (positive turning left), from the points 10 m either side.
  double curvature(double s) const;
  /// The nearest point's s and the signed distance to it; `hint` (a previous PathPosition::segment) limits the
  /// search to the segments within 50 m of it unless the result lands on the window's edge.
  PathPosition locate(const Vec2& p, const size_t* hint = nullptr) const;
  /// s wrapped into [0, length).
  double wrap(double s) const;
  /// b - a along the loop, in (-length/2, length/2].
  double delta(double a, double b) const;
  /// The segment (from point i to i + 1) holding arc length s.
  size_t segment_of(double s) const;

 private:
  PathPosition project(const Vec2& p, size_t i) const;
  /// p minus its nearest point on segment i (from point i to i + 1), with the segment's vector, squared length
  /// and the nearest point's fraction t along it.
  Vec2 offset(const Vec2& p, size_t i, Vec2& ab, double& len2, double& t) const;
  std::vector<Vec2> p_;
  std::vector<double> s_;  // arc length at each point; s_[n] = length (closing segment)
  double length_ = 0.0;
};

/// The track's corridor: a closed centreline with the road's full width at each point.
struct Corridor {
  std::vector<Vec2> centre;    ///< [m] closed (last point not repeating the first)
  std::vector<double> width;   ///< [m] road width at each point (one per centre point)
};

struct RacingLine {
  LoopPath path;                  ///< the line itself
  std::vector<double> offset;     ///< [m] per line point, lateral offset from the centreline (positive left)
  std::vector<double> room_left;  ///< [m] per line point, how far the car may move left of the line and stay inside
  std::vector<double> room_right; ///< [m] ... and right (both >= 0)
  /// Room [m] to the left (side > 0) or right of the line at arc length s, interpolated.
  double room(double s, int side) const;
};

/// The minimum-curvature line: lateral offsets a_i from the centreline (resampled every `spacing` [m]) minimising
/// the sum of squared second differences of the line's points (its curvature times spacing squared), with every
/// point kept `margin` [m] inside the road edges (half the car's width and a safety gap). Solved by projected
/// Gauss-Seidel to a change below 0.1 mm per sweep. Throws InputError for a corridor it cannot use.
RacingLine minimum_curvature_line(const Corridor& corridor, double margin, double spacing = 5.0);

}  // namespace apex
