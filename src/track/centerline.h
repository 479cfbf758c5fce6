// An automatic centreline for any mesh: the road followed from a point on it (the spawn), re-centred between the
// road's edges every step, with width, banking and curvature along it, closed where the road is a loop. Feeds the
// driver model, the lap timer's start/finish gate and `apex track info` when a track has no sidecar centreline.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/math.h"
#include "track/ground_query.h"

namespace apex {

struct Centerline {
  std::vector<Vec3> points;      ///< [m] world, about `step` apart
  std::vector<double> width;     ///< [m] road width (road-kind surfaces, curbs included) at each point
  std::vector<double> banking;   ///< [rad] cross slope, positive when the left edge is higher
  std::vector<double> curvature; ///< [1/m] of the horizontal path, positive turning left
  bool closed = false;           ///< the road is a loop and the line returned to its start
  double length() const;         ///< [m] along the points (through the closing segment when closed)
};

struct CenterlineSearch {
  double step = 2.0;              ///< [m] between points
  double max_length = 100000.0;   ///< [m] give up following after this
  double max_half_width = 40.0;   ///< [m] road measured at most this far each side
  /// First pass (the road's course and usual width): a cross-section wider than this times the running width is
  /// a junction (a pit-lane fork, a crossing, a paddock), gone through straight on without re-centring. The
  /// second pass judges junctions by which edge jumped (centerline.cpp, section()).
  double junction_ratio = 1.6;
};

/// Follows the road from `start` (on road-kind ground) along `heading` [rad]. Returns nothing when there is no
/// road at `start`. The line ends where the road does (an open road) or where it closes on its start.
std::optional<Centerline> extract_centerline(const GroundIndex& index, const Vec3& start, double heading,
                                             const CenterlineSearch& search = {});

}  // namespace apex
