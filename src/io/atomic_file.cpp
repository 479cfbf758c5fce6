#include "io/atomic_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/error.h"

namespace apex {
namespace {

// Writes and closes f, checking every step; errno's text on failure.
std::string write_and_close(std::FILE* f, const std::string& text, bool sync) {
  bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  ok = std::fflush(f) == 0 && ok && !std::ferror(f);
  if (ok && sync) ok = ::fsync(fileno(f)) == 0 || errno == EINVAL;  // EINVAL: a device that cannot sync
  int err = ok ? 0 : errno;
  if (std::fclose(f) != 0 && ok) {
    ok = false;
    err = errno;
  }
  return ok ? "" : std::strerror(err ? err : EIO);
}

}  // namespace

std::string try_write_file_atomically(const std::string& path, const std::string& text) {
  // A device or a pipe (/dev/stdout, /dev/full) cannot be renamed over (and as root a rename would replace the
  // device node): written in place.
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    if (S_ISDIR(st.st_mode)) return "it is a directory";
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return std::strerror(errno);
    return write_and_close(f, text, false);
  }
  const std::string tmp = path + "." + std::to_string(::getpid()) + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) return std::strerror(errno);
  std::string why = write_and_close(f, text, true);
  if (why.empty() && std::rename(tmp.c_str(), path.c_str()) != 0) why = std::strerror(errno);
  if (!why.empty()) std::remove(tmp.c_str());
  return why;
}

std::string file_unwritable(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) return "it is a directory";
    if (!S_ISREG(st.st_mode)) return ::access(path.c_str(), W_OK) == 0 ? "" : std::strerror(errno);
  }
  const size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) return "its folder " + dir + " does not exist";
  if (::access(dir.c_str(), W_OK) != 0) return "its folder " + dir + ": " + std::strerror(errno);
  return "";
}

std::string make_folder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return ec.message();
  if (!std::filesystem::is_directory(dir, ec)) return "it is not a folder";
  return "";
}

bool write_all(int fd, const char* p, size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      if (w == 0) errno = ENOSPC;
      return false;
    }
    p += w, n -= static_cast<size_t>(w);
  }
  return true;
}

void write_file_atomically(const std::string& path, const std::string& text, const std::string& key) {
  const std::string why = try_write_file_atomically(path, text);
  if (!why.empty()) throw InputError(Error{path, 0, key, "cannot write it: " + why});
}

}  // namespace apex
