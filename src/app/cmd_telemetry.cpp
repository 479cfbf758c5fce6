// apex telemetry FILE: summary statistics of every channel of a telemetry file (CSV or HDF5): samples, min, max,
// mean, RMS, first and last value; and per lap when the run came back to its start: laps are cut where the car
// passes the first sample's position again (closest approach within 15 m after being 50 m away), as a flying
// lap's out-lap and timed lap do. With --to X.ld: the file as a MoTeC i2 log instead (docs/analysis.md).
#include <CLI/CLI.hpp>
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>

#include "app/commands.h"
#include "core/error.h"
#include "app/telemetry_file.h"
#include "io/telemetry_motec.h"

namespace apex {
namespace {

struct TelemetryOptions {
  std::string file;
  std::vector<std::string> channels;
  std::string to;  ///< a MoTeC .ld file to write instead of the summary
  int rate_hz = 0;
  LdSession session;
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

std::string clip(const std::string& s, size_t n) { return s.substr(0, n); }

/// `--to X.ld`: every selected channel (time_s gives the rate) as a MoTeC log. Exit 0, or 1 when the write failed.
int to_motec(const TelemetryOptions& o, TelemetryTable& t) {
  std::vector<std::string> names;
  std::vector<std::vector<double>> cols;
  for (size_t i = 0; i < t.names.size(); ++i) {
    bool take = o.channels.empty() || t.names[i] == "time_s";
    for (const std::string& p : o.channels) take = take || channel_matches(t.names[i], p);
    if (take) { names.push_back(t.names[i]); cols.push_back(std::move(t.columns[i])); }
  }
  for (const std::string& p : o.channels) {
    bool any = false;
    for (const std::string& n : t.names) any = any || channel_matches(n, p);
    if (!any) throw InputError(Error{"--channels", 0, p, "no such channel in " + o.file});
  }
  const MotecLog log = motec_from_telemetry(names, cols, o.rate_hz, o.file);
  LdSession s = o.session;
  const std::string base = o.file.substr(o.file.find_last_of('/') + 1);
  if (s.session.empty()) s.session = clip(base.substr(0, base.find_last_of('.')), 63);
  if (s.short_comment.empty()) s.short_comment = clip(base, 63);
  char c[200];
  std::snprintf(c, sizeof c, "apex telemetry, time_s %.9g..%.9g s (i2 time 0 = time_s %.9g s)%s", log.start_s,
                log.end_s, log.start_s, o.rate_hz ? ", resampled" : "");
  if (s.long_comment.empty()) s.long_comment = c;
  // The run's date and time: when the telemetry file was last written, in local time.
  struct stat st {};
  const std::time_t when = ::stat(o.file.c_str(), &st) == 0 ? st.st_mtime : std::time(nullptr);
  std::tm tm {};
  localtime_r(&when, &tm);
  char d[16], h[16];
  std::strftime(d, sizeof d, "%d/%m/%Y", &tm);
  std::strftime(h, sizeof h, "%H:%M:%S", &tm);
  s.date = d;
  s.time = h;
  const std::string err = write_motec_ld(o.to, s, log.channels);
  if (!err.empty()) {
    std::fprintf(stderr, "%s\n", err.c_str());
    return 1;
  }
  if (o.to == "/dev/stdout") return 0;  // the log itself went there
  std::printf("%s: %zu channels, %zu samples at %d Hz (time_s %.9g..%.9g s%s)\n", o.to.c_str(), log.channels.size(),
              log.channels[0].samples.size(), log.rate_hz, log.start_s, log.end_s, o.rate_hz ? ", resampled" : "");
  return 0;
}

int telemetry(const TelemetryOptions& o) {
  TelemetryTable t = read_telemetry(o.file);
  if (!o.to.empty()) return to_motec(o, t);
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
  if (cuts.size() >= 2)  // no gate in a telemetry file: a lap here is from where it starts back to there
    std::printf("laps: from the file's first position back to it (a run's own lap lines are timed at the track's "
                "gate, which a standing start stands behind)\n");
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
  cmd->add_option("--channels", o->channels, "channels or prefixes to show or export (default all)")->delimiter(',');
  CLI::Option* to = cmd->add_option("--to", o->to, "write a MoTeC i2 log (.ld) of the channels instead of the summary");
  cmd->add_option("--rate", o->rate_hz, "resample at this rate [Hz] (default time_s's own, which must be even)")
      ->check(CLI::Range(1, 65535))->needs(to);
  o->session.driver = "apex";
  o->session.event = "apex";
  // The .ld's text fields hold 63 characters (and the terminating zero): said against the option's name.
  const auto fits = [](size_t width) {
    return CLI::Validator(
        [width](std::string& v) {
          return v.size() < width ? std::string() : "\"" + v + "\" is " + std::to_string(v.size()) +
                                                      " characters; the .ld field holds " + std::to_string(width - 1);
        },
        "");
  };
  cmd->add_option("--driver", o->session.driver, "the log's driver")->capture_default_str()->needs(to)->check(fits(64));
  cmd->add_option("--vehicle", o->session.vehicle, "the log's vehicle (the car, say corvette_c5)")->needs(to)
      ->check(fits(64));
  cmd->add_option("--venue", o->session.venue, "the log's venue (the track)")->needs(to)->check(fits(64));
  cmd->add_option("--event", o->session.event, "the log's event")->capture_default_str()->needs(to)->check(fits(64));
  cmd->add_option("--session", o->session.session, "the log's session (default the file's name)")->needs(to)
      ->check(fits(64));
  cmd->add_option("--comment", o->session.short_comment, "the log's short comment (default the file's name)")
      ->needs(to)->check(fits(64));
  return [o] { return telemetry(*o); };
}

}  // namespace apex
