#include "app/telemetry_file.h"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "io/file_bytes.h"
#include "io/telemetry_hdf5.h"

namespace apex {
namespace {

void read_csv(const std::string& path, std::vector<std::string>& names, std::vector<std::vector<double>>& cols) {
  std::ifstream f(path);
  if (!f || is_directory(path)) throw InputError(Error{path, 0, "", cannot_open_message(path)});
  std::string line;
  if (!std::getline(f, line)) throw InputError(Error{path, 1, "", "empty file: no header"});
  std::stringstream h(line);
  for (std::string n; std::getline(h, n, ',');) names.push_back(n);
  cols.assign(names.size(), {});
  int ln = 1;
  while (std::getline(f, line)) {
    ++ln;
    std::stringstream r(line);
    size_t i = 0;
    for (std::string v; std::getline(r, v, ','); ++i) {
      if (i >= names.size()) break;
      char* end = nullptr;
      const double x = std::strtod(v.c_str(), &end);
      if (end == v.c_str()) throw InputError(Error{path, ln, names[i], "not a number: \"" + v + "\""});
      cols[i].push_back(x);
    }
    if (i != names.size())
      throw InputError(Error{path, ln, "", "row has " + std::to_string(i) + " fields, header " + std::to_string(names.size())});
  }
}

bool is_hdf5(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  char sig[8] = {};
  f.read(sig, 8);
  return std::memcmp(sig, "\x89HDF\r\n\x1a\n", 8) == 0;
}

}  // namespace

bool channel_matches(const std::string& name, const std::string& p) { return name == p || name.rfind(p + "_", 0) == 0; }

const std::vector<double>& TelemetryTable::column(const std::string& name, const std::string& origin) const {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return columns[i];
  throw InputError(Error{origin, 0, name, "channel not in the file"});
}

TelemetryTable read_telemetry(const std::string& path) {
  TelemetryTable t;
  if (is_hdf5(path)) TelemetryHdf5::read(path, t.names, t.columns);
  else read_csv(path, t.names, t.columns);
  if (t.columns.empty() || t.columns[0].empty()) throw InputError(Error{path, 0, "", "no samples"});
  for (size_t i = 0; i < t.columns.size(); ++i)
    if (t.columns[i].size() != t.rows()) throw InputError(Error{path, 0, t.names[i], "channel lengths differ"});
  return t;
}

}  // namespace apex
