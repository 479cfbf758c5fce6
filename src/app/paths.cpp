#include "app/paths.h"

#include <filesystem>
#include <system_error>

namespace apex {
namespace {

namespace fs = std::filesystem;

// The folder the running binary is in (/proc/self/exe); empty if it cannot be read.
fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

}  // namespace

std::string data_path(const std::string& relative) {
  std::error_code ec;
  if (fs::exists(relative, ec)) return relative;
  // The tree the binary belongs to, never the tree it was built from: a copied or moved checkout uses its own
  // files. Up from the binary (build/headless/src/apex is three levels below the root), then an install's
  // PREFIX/share/apex next to PREFIX/bin/apex.
  const fs::path exe = executable_dir();
  if (!exe.empty()) {
    fs::path dir = exe;
    for (int up = 0; up < 5 && !dir.empty(); ++up, dir = dir.parent_path()) {
      const fs::path p = dir / relative;
      if (fs::exists(p, ec)) return p.string();
      if (dir == dir.root_path()) break;
    }
    const fs::path share = exe.parent_path() / "share" / "apex" / relative;
    if (fs::exists(share, ec)) return share.string();
  }
  return relative;  // not found: the caller's open names this path in its error
}

std::string default_car_path() { return data_path("params/cars/corvette_c5.toml"); }
std::string default_track_path() { return data_path("tracks/apex_park/apex_park.gltf"); }
std::string default_surfaces_path() { return data_path("params/surfaces.toml"); }

}  // namespace apex
