// The Apex Park centreline: exact straights and circular arcs (a turtle), closed exactly by solving two straight
// lengths, plus elevation and bank as smooth functions of arc length s. s is measured along the racing direction
// from the start of the main straight (the hairpin exit); it wraps at length().
#pragma once

#include <string>
#include <vector>

#include "geom.h"

namespace trackgen {

struct Segment {
  std::string name;            // "T1" ... for corners, "" for straights
  double length = 0;           // [m] along the centreline (solved for the two closing straights)
  double radius = 0;           // [m] arc radius, 0 for a straight
  double angle = 0;            // [rad] signed turn, + left (counter-clockwise)
  int solve = 0;               // 1, 2: the closing straights whose lengths are solved
  bool gravel_outside = false;  // slow corner at the end of a long straight: gravel trap on the outside
  double bank_deg = 0;         // banked corner: road tilted towards the inside by this much
  // Filled by the solve:
  V2 start;
  double heading = 0;  // [rad] at the start, counter-clockwise from +x
  double s0 = 0;       // [m] arc length at the start
};

class Layout {
 public:
  static Layout apex_park();

  double length() const { return length_; }
  const std::vector<Segment>& segments() const { return segs_; }
  double wrap(double s) const;  // into [0, length)
  const Segment& segment_at(double s) const;

  V2 point(double s) const;
  double heading(double s) const;    // [rad]
  double curvature(double s) const;  // [1/m], + left
  double elevation(double s) const;  // [m] centreline road height
  double grade(double s) const;      // dz/ds
  double bank(double s) const;       // [rad], + means the left side is lower

  // Stations every ~2 m (finer on tight arcs), at every segment boundary and at each forced station, sorted,
  // in [0, length).
  std::vector<double> stations(std::vector<double> forced) const;

  double gate_s() const { return gate_s_; }  // start/finish gate on the main straight
  std::vector<double> sector_s() const { return sector_s_; }

 private:
  std::vector<Segment> segs_;
  double length_ = 0;
  double gate_s_ = 0;
  std::vector<double> sector_s_;
  std::vector<std::pair<double, double>> elevation_keys_;  // (s, z), cyclic, zero slope at every key
};

}  // namespace trackgen
