// The test area south of the pit straight: skidpad, drag strip, 5 % and 15 % hills (up, flat top, down). All
// asphalt, with concrete skirts down to the terrain round their edges.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "mesh.h"

namespace trackgen {

struct TestArea {
  std::string name;  // skidpad | dragstrip | slope5 | slope15
  V3 position;       // [m] where the car starts
  double heading_deg = 0;
  double length_m = 0, radius_m = 0, grade = 0;
};

// A rectangle of asphalt [x0, x1] x [y0, y1], z = z0 + grade * (x - x0); skirt[k]: edge -x, +x, -y, +y.
struct Pad {
  double x0, x1, y0, y1, z0, grade;
  bool skirt[4];
  int id;
};

std::vector<Pad> test_pads();
std::vector<TestArea> test_areas();
void add_test_area_surfaces(const std::vector<Pad>& pads, Scene& scene);
void add_test_area_walls(const std::vector<Pad>& pads, Scene& scene,
                         const std::function<double(double, double)>& ground);

}  // namespace trackgen
