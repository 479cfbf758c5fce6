// apex telemetry FILE: summary statistics of every channel of a telemetry file (CSV or HDF5): samples, min, max,
// mean, RMS, first and last value. (Per-lap statistics need a lap channel, which the telemetry does not have yet.)
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>

#include "app/commands.h"
#include "core/error.h"
#include "io/telemetry_hdf5.h"

namespace apex {
namespace {

struct TelemetryOptions {
  std::string file;
  std::vector<std::string> channels;
};

void read_csv(const std::string& path, std::vector<std::string>& names, std::vector<std::vector<double>>& cols) {
  std::ifstream f(path);
  if (!f) throw InputError(Error{path, 0, "", "cannot open file"});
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

void summary(const std::string& name, const std::vector<double>& v, size_t b, size_t e) {
  double mn = INFINITY, mx = -INFINITY, sum = 0, sq = 0;
  for (size_t i = b; i < e; ++i) {
    mn = std::min(mn, v[i]);
    mx = std::max(mx, v[i]);
    sum += v[i];
    sq += v[i] * v[i];
  }
  const double n = static_cast<double>(e - b);
  std::printf("  %-28s %8zu %12.5g %12.5g %12.5g %12.5g %12.5g %12.5g\n", name.c_str(), e - b, mn, mx, sum / n,
              std::sqrt(sq / n), v[b], v[e - 1]);
}

int telemetry(const TelemetryOptions& o) {
  std::vector<std::string> names;
  std::vector<std::vector<double>> cols;
  if (is_hdf5(o.file)) TelemetryHdf5::read(o.file, names, cols);
  else read_csv(o.file, names, cols);
  if (cols.empty() || cols[0].empty()) throw InputError(Error{o.file, 0, "", "no samples"});
  const size_t n = cols[0].size();
  for (size_t i = 0; i < cols.size(); ++i)
    if (cols[i].size() != n) throw InputError(Error{o.file, 0, names[i], "channel lengths differ"});
  auto selected = [&](const std::string& c) {
    if (o.channels.empty()) return true;
    for (const std::string& p : o.channels)
      if (c == p || c.rfind(p + "_", 0) == 0) return true;
    return false;
  };
  std::printf("%s: %zu channels, %zu samples", o.file.c_str(), names.size(), n);
  if (names[0] == "time_s") std::printf(", t = %.3f..%.3f s", cols[0].front(), cols[0].back());
  std::printf("\n  %-28s %8s %12s %12s %12s %12s %12s %12s\n", "channel", "samples", "min", "max", "mean", "rms",
              "first", "last");
  for (size_t i = 0; i < names.size(); ++i)
    if (selected(names[i])) summary(names[i], cols[i], 0, n);
  return 0;
}

}  // namespace

Command add_telemetry_command(CLI::App& app) {
  auto o = std::make_shared<TelemetryOptions>();
  CLI::App* cmd = app.add_subcommand("telemetry", "summary statistics per channel (and per lap) of a telemetry file");
  cmd->add_option("file", o->file, "telemetry file: CSV or HDF5")->required();
  cmd->add_option("--channels", o->channels, "channels or prefixes to show (default all)")->delimiter(',');
  return [o] { return telemetry(*o); };
}

}  // namespace apex
