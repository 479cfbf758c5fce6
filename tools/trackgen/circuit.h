// The circuit's cross-sections along the centreline and the meshes built from them: road, start line, curbs,
// run-off (grass, gravel), pit lane with its wall, and the barriers on both sides.
//
// Cross-section, per side, from the centreline outwards: road (6 m, in the banked plane), curb (0 .. 1.2 m, in
// the banked plane, raised up to 4 cm with sloped edges), run-off (horizontal outwards with a 1 % drainage fall),
// barrier (0.6 m thick, 0.8 m above the run-off edge). Pit lane: on the right of the main straight, inside the
// run-off.
#pragma once

#include <functional>
#include <vector>

#include "layout.h"
#include "mesh.h"

namespace trackgen {

constexpr double kRoadHalfWidth = 6.0;      // [m]
constexpr double kCurbWidth = 1.2;          // [m]
constexpr double kCurbHeight = 0.04;        // [m]
constexpr double kRunoffFall = 0.01;        // run-off drainage slope, falling away from the road
constexpr double kBarrierHeight = 0.8;      // [m] above the run-off edge
constexpr double kBarrierThickness = 0.6;   // [m]
constexpr double kPitWidth = 8.0;           // [m]
constexpr double kPitGap = 4.0;             // [m] grass between the road edge and the pit lane (holds the wall)

struct Station {
  double s = 0;   // [m] layout arc length (profiles)
  double sg = 0;  // [m] arc length from the start/finish gate, 0 .. lap length (texture v; last = lap length)
  V2 c;           // centreline, horizontal
  V2 n;           // unit left normal, horizontal
  double z = 0, bank = 0, kappa = 0;
  double curb = 0;           // [m] curb width, both sides
  double runoff[2] = {0, 0};  // [m] run-off width, [0] left, [1] right
  bool gravel[2] = {false, false};
  double pit_gap = 0, pit_width = 0;  // [m] right side only
};

struct Circuit {
  std::vector<Station> st;  // from the gate round the lap; the last is the first again with sg = lap length
  double gate_sg = 0;
  double pit_wall_s0 = 0, pit_wall_s1 = 0;  // [m] layout s where the pit wall starts and ends
};

Circuit build_circuit(const Layout& layout);

// Points on a cross-section. side: 0 left, 1 right; d: distance from the centreline (road and curb, in the banked
// plane), x: distance beyond the curb's outer edge (run-off, horizontal).
V3 road_point(const Station& st, int side, double d);
V3 runoff_point(const Station& st, int side, double x);

void add_circuit_surfaces(const Circuit& c, Scene& scene);
// Barriers and the pit wall; `ground(x, y)` is the terrain height, for the buried outer faces.
void add_circuit_walls(const Circuit& c, Scene& scene, const std::function<double(double, double)>& ground);

}  // namespace trackgen
