// A whole file read into memory, with every failure a reason instead of an exception: reading a directory through
// std::istreambuf_iterator throws std::ios_failure from inside libstdc++'s filebuf (no stream flag catches it),
// which ended `apex replay DIR` with std::terminate.
#pragma once
#include <string>

namespace apex {

/// The file's bytes into `out`. False, with `why` set ("it is a directory", or strerror's text), when it cannot be
/// opened or read.
bool read_file_bytes(const std::string& path, std::string& out, std::string* why = nullptr);

/// A loader's message for a file it cannot open: "cannot open file" when there is none, with the reason added
/// when there is something else ("cannot open file: it is a directory", "...: Permission denied").
std::string cannot_open_message(const std::string& path);

/// Whether `path` is a directory (a loader that would open it as a file says so instead).
bool is_directory(const std::string& path);

}  // namespace apex
