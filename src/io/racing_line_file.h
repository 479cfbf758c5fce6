// The racing line cache: computed once per track (sim/racing_line.h) and kept next to the track's mesh as
// MESH_STEM.racing_line.csv, keyed by a hash of the corridor and the settings it was computed from (a changed
// centreline, width or margin computes it again).
#pragma once
#include <optional>
#include <string>

#include "sim/racing_line.h"

namespace apex {

/// 64-bit key of what a line is computed from.
uint64_t racing_line_key(const Corridor& corridor, double margin, double spacing);
/// The line in `path` if it exists and was computed for `key`; nullopt otherwise (missing, stale or unreadable:
/// the caller computes it again).
std::optional<RacingLine> read_racing_line(const std::string& path, uint64_t key);
/// Writes the line (temp file + rename); false when the folder is not writable.
bool write_racing_line(const std::string& path, uint64_t key, const RacingLine& line);

/// The track's racing line, from the cache next to `mesh_path` (or in $XDG_CACHE_HOME/apex, ~/.cache/apex, when
/// the track's folder is read-only), computed and cached when there is none for this corridor. `where` gets the
/// cache file used, or "" when none could be written.
RacingLine cached_racing_line(const std::string& mesh_path, const Corridor& corridor, double margin,
                              std::string* where = nullptr);

}  // namespace apex
