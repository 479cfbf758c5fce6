// apex_cargen: writes models/apex_car/{apex_car,wheel}.gltf and their one texture (a white tile: colours are
// material factors). Deterministic; regenerate rather than edit:
//   apex_cargen --out models/apex_car
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <stb_image_write.h>

#include "car.h"
#include "gltf_writer.h"

int main(int argc, char** argv) {
  std::string out = "models/apex_car";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--out") && i + 1 < argc) {
      out = argv[++i];
    } else {
      std::fprintf(stderr, "usage: apex_cargen [--out DIR]\n");
      return 2;
    }
  }
  try {
    std::filesystem::create_directories(out + "/textures");
    std::vector<unsigned char> white(4 * 4 * 3, 255);
    if (!stbi_write_png((out + "/textures/white.png").c_str(), 4, 4, 3, white.data(), 12))
      throw std::runtime_error("cannot write " + out + "/textures/white.png");
    // Linear base colours; roughness drives the renderer's specular lobe and reflection blur.
    const std::vector<trackgen::MaterialDef> body_mats = {
        {"paint", "white.png", "", {0.62, 0.03, 0.02, 1}, 0.25},
        {"glass", "white.png", "", {0.02, 0.025, 0.03, 1}, 0.05},
        {"trim", "white.png", "", {0.03, 0.03, 0.03, 1}, 0.7},
        {"headlight", "white.png", "", {0.95, 0.95, 0.9, 1}, 0.1},
        {"taillight", "white.png", "", {0.7, 0.02, 0.01, 1}, 0.2}};
    const std::vector<trackgen::MaterialDef> wheel_mats = {
        {"rubber", "white.png", "", {0.025, 0.025, 0.025, 1}, 0.9},
        {"rim", "white.png", "", {0.75, 0.75, 0.78, 1}, 0.2},
        {"trim", "white.png", "", {0.03, 0.03, 0.03, 1}, 0.7}};
    trackgen::Scene body = cargen::make_body(), wheel = cargen::make_wheel();
    for (auto& m : body.meshes) m.finalize();
    for (auto& m : wheel.meshes) m.finalize();
    trackgen::write_gltf(out, "apex_car", body, body_mats);
    trackgen::write_gltf(out, "wheel", wheel, wheel_mats);
    std::size_t tb = 0, tw = 0;
    for (auto& m : body.meshes) tb += m.triangles();
    for (auto& m : wheel.meshes) tw += m.triangles();
    std::printf("apex_cargen: %s/apex_car.gltf (%zu triangles), %s/wheel.gltf (%zu triangles)\n", out.c_str(), tb,
                out.c_str(), tw);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "apex_cargen: %s\n", e.what());
    return 1;
  }
  return 0;
}
