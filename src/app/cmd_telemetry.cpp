// apex telemetry FILE: summary statistics of every channel of a telemetry file (CSV or HDF5): samples, min, max,
// mean, RMS, first and last value; and per lap when the run came back to its start: laps are cut where the car
// passes the first sample's position again (closest approach within 15 m after being 50 m away), as a flying
// lap's out-lap and timed lap do.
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

/// Sample indices where laps start and end: the start, each return to the first position, the end.
std::vector<size_t> lap_cuts(const TelemetryTable& t) {
  std::vector<size_t> cuts;
  size_t ix = t.names.size(), iy = ix;
  for (size_t i = 0; i < t.names.size(); ++i) {
    if (t.names[i] == "pos_x_m") ix = i;
    if (t.names[i] == "pos_y_m") iy = i;
  }
  if (ix == t.names.size() || iy == t.names.size()) return cuts;
  const auto &x = t.columns[ix], &y = t.columns[iy];
  const size_t n = x.size();
  cuts.push_back(0);
  bool away = false;
  double best = 1e300;
  size_t best_i = 0;
  for (size_t i = 0; i < n; ++i) {
    const double d = std::hypot(x[i] - x[0], y[i] - y[0]);
    if (d > 50.0) away = true;
    if (!away) continue;
    if (d < 15.0 && d < best) { best = d; best_i = i; }
    if (best < 1e300 && d >= 15.0) {  // left the start area again: the closest sample was the line
      cuts.push_back(best_i);
      away = false;
      best = 1e300;
    }
  }
  if (best < 1e300) cuts.push_back(best_i);
  if (cuts.size() < 2) cuts.clear();
  return cuts;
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
  const std::vector<size_t> cuts = lap_cuts(t);
  for (size_t k = 0; k + 1 < cuts.size(); ++k) {
    const size_t b = cuts[k], e = std::max(cuts[k + 1], b + 1);
    const double t_end = cols[0][std::min(e, n - 1)];  // the next lap's first sample: its line crossing
    std::printf("lap %zu: %.3f s (t = %.3f..%.3f s)\n", k + 1, t_end - cols[0][b], cols[0][b], t_end);
    for (size_t i = 1; i < names.size(); ++i)
      if (o.channels.empty() ? names[i] == "speed_m_per_s" : selected(names[i])) summary(names[i], cols[i], b, e);
  }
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
