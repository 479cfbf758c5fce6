// Writes the scene as glTF 2.0 (JSON + one .bin buffer). glTF is y-up: vertices are written as
// (X, Y, Z) = (x_w, z_w, -y_w); a reader converts back with world = (X, -Z, Y).
#pragma once

#include <string>
#include <vector>

#include "mesh.h"

namespace trackgen {

struct MaterialDef {
  std::string name;
  std::string albedo;  // image file name under textures/
  std::string normal;  // "" for none
  double factor[4];
  double roughness;
};

// Writes dir/base.gltf and dir/base.bin; images are referenced as textures/<file>.
void write_gltf(const std::string& dir, const std::string& base, const Scene& scene,
                const std::vector<MaterialDef>& materials);

}  // namespace trackgen
