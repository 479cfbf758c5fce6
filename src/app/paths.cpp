#include "app/paths.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <system_error>

#include "core/error.h"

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

std::string new_data_file(const std::string& folder, const std::string& verb, const std::string& ext,
                          const char* option) {
  const char* xdg = std::getenv("XDG_DATA_HOME");
  const char* home = std::getenv("HOME");
  fs::path dir;
  if (xdg && *xdg == '/') dir = fs::path(xdg);
  else if (home && *home) dir = fs::path(home) / ".local" / "share";
  else throw InputError(Error{"", 0, option, "no $XDG_DATA_HOME or $HOME to keep " + folder + " in: give a file"});
  dir /= fs::path("apex") / folder;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(Error{dir.string(), 0, option, "cannot create the " + folder + " folder: " + ec.message()});
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
  // Claimed by creating it (O_EXCL): two runs in the same second, one after the other or side by side, each get a
  // file of their own (VERB-STAMP-2.EXT, ...) instead of the later overwriting the earlier. The writer then
  // replaces the empty file.
  for (int n = 1; n < 1000; ++n) {
    const std::string name = verb + "-" + stamp + (n > 1 ? "-" + std::to_string(n) : "") + "." + ext;
    const std::string path = (dir / name).string();
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd >= 0) {
      ::close(fd);
      return path;
    }
    if (errno != EEXIST)
      throw InputError(Error{path, 0, option, std::string("cannot create it: ") + std::strerror(errno)});
  }
  throw InputError(Error{dir.string(), 0, option, "999 files of " + verb + " in one second: give a file"});
}

ClaimedFile::~ClaimedFile() {
  std::error_code ec;
  if (!path_.empty() && fs::is_regular_file(path_, ec) && fs::file_size(path_, ec) == 0 && !ec) fs::remove(path_, ec);
}

}  // namespace apex
