// apex telemetry FILE: summary statistics of every channel of a telemetry file (CSV or HDF5): samples, min, max,
// mean, RMS, first and last value. (Per-lap statistics need a lap channel, which the telemetry does not have yet.)
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "core/error.h"
#include "app/telemetry_file.h"

namespace apex {
namespace {

struct TelemetryOptions {
  std::string file;
  std::vector<std::string> channels;
};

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
  const TelemetryTable t = read_telemetry(o.file);
  const std::vector<std::string>& names = t.names;
  const std::vector<std::vector<double>>& cols = t.columns;
  const size_t n = t.rows();
  auto selected = [&](const std::string& c) {
    if (o.channels.empty()) return true;
    for (const std::string& p : o.channels)
      if (channel_matches(c, p)) return true;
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
