#include "app/paths.h"

#include <filesystem>

namespace apex {

std::string data_path(const std::string& relative) {
  namespace fs = std::filesystem;
  if (fs::exists(relative)) return relative;
  const fs::path p = fs::path(APEX_SOURCE_DIR) / relative;
  return fs::exists(p) ? p.string() : relative;
}

std::string default_car_path() { return data_path("params/cars/corvette_c5.toml"); }
std::string default_track_path() { return data_path("tracks/apex_park/apex_park.gltf"); }
std::string default_surfaces_path() { return data_path("params/surfaces.toml"); }

}  // namespace apex
