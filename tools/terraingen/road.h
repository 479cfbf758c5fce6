// The hill-climb road: a centreline spiralling 0.8 turns up the hill, its elevation profile (the natural ground
// smoothed, grades held to 12 %), the terrain cut and filled under and beside it, and its mesh (asphalt with a
// gravel shoulder each side that dips below the terrain).
#pragma once

#include <vector>

#include "geom.h"
#include "hill.h"
#include "mesh.h"

namespace terraingen {

struct Road {
  double half_width = 4.5;     // [m] asphalt, each side of the centreline
  double shoulder = 1.5;       // [m] gravel beyond the edge, falling shoulder_drop
  double shoulder_drop = 0.3;  // [m]
  double below = 0.15;         // [m] the terrain under the road lies this far below its surface
  std::vector<trackgen::V2> c; // centreline, one point a metre
  std::vector<double> z;       // [m] road surface height at each point
  double length() const { return static_cast<double>(c.size() - 1); }
  trackgen::V2 direction(std::size_t i) const;  // unit, along the direction of travel
};

Road plan_road();
// Smallest radius of curvature [m] over points 10 m apart, and the steepest grade [-].
double min_radius(const Road& r);
double max_grade(const Road& r);
// Smallest radius [m] of the profile's crests and dips (grade change over 10 m either side).
double vertical_radius(const Road& r);
// The terrain under the road and its shoulders `below` under the surface, blended into the natural ground over
// the next 16 m (cuttings and embankments).
void carve(const Road& r, Grid& g);
void add_road_mesh(const Road& r, trackgen::Scene& scene);

}  // namespace terraingen
