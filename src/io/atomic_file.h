// Files written whole or not at all: the text goes to a temporary next to the target (named per process, so two
// runs never share one), is flushed and checked, and is renamed over the target. A full disk, a missing folder or
// an interrupted run leaves the old file (or none), never half of the new one.
#pragma once
#include <cstddef>
#include <string>

namespace apex {

/// Returns "" on success, else the reason (strerror's text); the temporary is removed either way.
std::string try_write_file_atomically(const std::string& path, const std::string& text);

/// write(2) until all of [p, p + n) is written (EINTR retried); false with errno set on failure (a write of zero
/// bytes reads as a full disk, ENOSPC). For writers that stream to a descriptor (io/motec_ld, io/replay_file).
bool write_all(int fd, const char* p, size_t n);

/// Before long work whose result goes to `path`: "" when it can be written there (a file or a device, in a folder
/// that exists and may be written), else the reason ("it is a directory", "its folder ... does not exist", ...).
/// Nothing is created.
std::string file_unwritable(const std::string& path);

/// Makes the folder `dir` and its parents: "" when it exists afterwards, else the reason ("Not a directory", ...).
/// Never throws (std::filesystem::create_directories does, and ended `apex race --out FILE/x` in terminate).
std::string make_folder(const std::string& dir);

/// Throws InputError{path, 0, key, "cannot write it: REASON"} when try_write_file_atomically fails.
void write_file_atomically(const std::string& path, const std::string& text, const std::string& key = "");

}  // namespace apex
