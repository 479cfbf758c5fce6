// Reading a telemetry file back (CSV or HDF5, told apart by the HDF5 signature) as named columns, for
// `apex telemetry` and `apex plot`.
#pragma once
#include <string>
#include <vector>

namespace apex {

struct TelemetryTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  ///< one per name, all the same length
  /// Column of that name; throws InputError naming `origin` and the channel if absent.
  const std::vector<double>& column(const std::string& name, const std::string& origin) const;
  size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
};

/// Throws InputError "FILE:LINE: channel: message" for unreadable files, bad numbers, short rows.
TelemetryTable read_telemetry(const std::string& path);

/// The names that equal `pattern` or start with it and an underscore (as --channels selects them).
bool channel_matches(const std::string& name, const std::string& pattern);

}  // namespace apex
