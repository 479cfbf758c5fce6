// apex plot FILE --kind time|gg|wheel-load|understeer|tire [--channels ...] --out PLOT.png|svg: a telemetry file
// (CSV or HDF5) drawn by gnuplot (pngcairo or svg terminal): the data go to a temporary file, the script to
// gnuplot's standard input.
#include "app/plot.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <unistd.h>

#include "app/commands.h"
#include "app/paths.h"
#include "app/telemetry_file.h"
#include "core/error.h"
#include "core/frame.h"
#include "core/units.h"
#include "io/atomic_file.h"
#include "io/car_loader.h"
#include "vehicle/tire.h"

namespace apex {
namespace {

struct PlotOptions {
  std::string file, out, kind = "time", title, car, wheel = "fl";
  std::vector<std::string> channels;
};

struct Series {
  std::string title;
  std::vector<double> x, y;
  bool y2 = false;  ///< on the right-hand axis (a time plot's second unit)
};

/// "speed [m/s]" -> "m/s"; "" for a channel without a unit.
std::string unit_of(const std::string& label) {
  const size_t a = label.rfind(" ["), b = label.rfind(']');
  return a != std::string::npos && b == label.size() - 1 ? label.substr(a + 2, b - a - 2) : "";
}

bool ends_with(const std::string& s, const char* e) {
  const std::string t(e);
  return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

/// "speed_m_per_s" -> "speed [m/s]" for legends and axes.
std::string label(const std::string& name) {
  static const std::pair<const char*, const char*> units[] = {
      {"_m_per_s2", "m/s^2"}, {"_m_per_s", "m/s"}, {"_rad_per_s", "rad/s"}, {"_N_m", "N m"},
      {"_rad", "rad"},        {"_N", "N"},         {"_m", "m"},           {"_s", "s"}};
  for (const auto& [suffix, unit] : units)
    if (ends_with(name, suffix)) {
      std::string q = name.substr(0, name.size() - std::string(suffix).size());
      for (char& c : q) if (c == '_') c = ' ';
      return q + " [" + unit + "]";
    }
  std::string q = name;
  for (char& c : q) if (c == '_') c = ' ';
  return q;
}

std::string quote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

}  // namespace

void draw_plot(const std::string& telemetry, const std::string& kind, const std::vector<std::string>& channels,
               const std::string& out, const std::string& title, const TirePlot& tire) {
  const TelemetryTable t = read_telemetry(telemetry);
  const std::string origin = "--channels";
  const double g = units::kStandardGravity;
  std::vector<Series> series;
  std::string xlabel, ylabel, y2label, style = "lines lw 1.5";
  std::vector<std::string> styles;  // per series, when they differ
  bool square = false;
  if (kind == "time") {
    if (channels.empty()) throw InputError(Error{origin, 0, "", "--kind time needs --channels"});
    const auto& time = t.column("time_s", telemetry);
    for (const std::string& p : channels) {
      bool any = false;
      for (size_t i = 0; i < t.names.size(); ++i)
        if (t.names[i] != "time_s" && channel_matches(t.names[i], p)) {
          series.push_back({label(t.names[i]), time, t.columns[i]});
          any = true;
        }
      if (!any) throw InputError(Error{origin, 0, p, "no such channel in " + telemetry});
    }
    xlabel = "time [s]";
    ylabel = series.size() == 1 ? series[0].title : "value (units in the legend)";
    // Two units (speed and engine speed, say): the second on its own axis at the right, each axis labelled with
    // its channels; more than two share one axis, their units in the legend.
    std::vector<std::string> units;
    for (const Series& c : series)
      if (std::find(units.begin(), units.end(), unit_of(c.title)) == units.end()) units.push_back(unit_of(c.title));
    if (units.size() == 2) {
      std::string left, right;
      for (Series& c : series) {
        c.y2 = unit_of(c.title) == units[1];
        std::string& l = c.y2 ? right : left;
        l += (l.empty() ? "" : ", ") + c.title;
      }
      ylabel = left;
      y2label = right;
    }
  } else if (kind == "wheel-load") {
    const auto& time = t.column("time_s", telemetry);
    for (const char* w : {"fl", "fr", "rl", "rr"})
      series.push_back({std::string("load ") + w, time, t.column(std::string("fz_") + w + "_N", telemetry)});
    xlabel = "time [s]";
    ylabel = "tire load Fz [N]";
  } else if (kind == "gg") {
    Series s{"measured", {}, {}};
    for (double v : t.column("accel_y_m_per_s2", telemetry)) s.x.push_back(v / g);
    for (double v : t.column("accel_x_m_per_s2", telemetry)) s.y.push_back(v / g);
    series.push_back(s);
    xlabel = "lateral acceleration [g]";
    ylabel = "longitudinal acceleration [g]";
    style = "points pt 7 ps 0.3";
    square = true;
  } else if (kind == "understeer") {
    // Road-wheel steer (mean of the front wheels) against lateral acceleration: the ISO 4138 understeer curve.
    Series s{"mean front road-wheel steer", {}, {}};
    const auto &ay = t.column("accel_y_m_per_s2", telemetry), &sl = t.column("steer_fl_rad", telemetry),
               &sr = t.column("steer_fr_rad", telemetry), &v = t.column("speed_m_per_s", telemetry);
    for (size_t i = 0; i < ay.size(); ++i) {
      if (v[i] < 2.0) continue;  // standing start: no lateral acceleration to speak of
      s.x.push_back(ay[i] / g);
      s.y.push_back(units::rad_to_deg(0.5 * (sl[i] + sr[i])));
    }
    series.push_back(s);
    xlabel = "lateral acceleration [g]";
    ylabel = "road-wheel steer [deg]";
    style = "points pt 7 ps 0.3";
  } else if (kind == "tire") {
    // One wheel's operating points (slip angle, Fy) over the run, and its tire model's pure-slip curve at their mean load.
    if (!tire.car) throw InputError(Error{"--kind", 0, kind, "needs the car (--car)"});
    const std::string w = tire.wheel;
    int idx = -1;
    for (int i = 0; i < kNumWheels; ++i)
      if (w == kWheelSuffix[i]) idx = i;
    if (idx < 0) throw InputError(Error{"--wheel", 0, w, "must be fl, fr, rl or rr"});
    const auto &sa = t.column("slip_angle_" + w + "_rad", telemetry), &fy = t.column("fy_" + w + "_N", telemetry),
               &fz = t.column("fz_" + w + "_N", telemetry), &blend = t.column("tire_blend_" + w, telemetry);
    Series pts{"operating points " + w, {}, {}};
    double load = 0.0, a_max = 0.0;
    for (size_t i = 0; i < sa.size(); ++i) {
      if (blend[i] < 1.0 || fz[i] <= 0.0) continue;  // the standstill model has no slip angle to speak of
      pts.x.push_back(units::rad_to_deg(sa[i]));
      pts.y.push_back(fy[i]);
      load += fz[i];
      a_max = std::max(a_max, std::fabs(sa[i]));
    }
    if (pts.x.empty()) throw InputError(Error{telemetry, 0, "", "no rolling samples for wheel " + w});
    load /= pts.x.size();
    const auto model = make_tire_model(tire.car->tire(idx));
    const bool mf = tire.car->tire(idx).model == TireModelKind::kMagicFormula;
    Series curve{std::string(mf ? "Magic Formula" : "Pacejka '89") + " (pure slip) at the mean load " +
                     std::to_string(static_cast<int>(load)) + " N",
                 {}, {}};
    const double span = std::max(units::deg_to_rad(12.0), 1.2 * a_max);
    for (int k = -200; k <= 200; ++k) {
      const double a = span * k / 200.0;
      curve.x.push_back(units::rad_to_deg(a));
      curve.y.push_back(model->forces(load, 0.0, a, 0.0, idx % 2 == 1).fy);
    }
    series.push_back(curve);
    series.push_back(pts);
    xlabel = "slip angle [deg]";
    ylabel = "lateral force Fy [N]";
    styles = {"lines lw 2", "points pt 7 ps 0.3"};
  } else {
    throw InputError(Error{"--kind", 0, kind, "must be one of time, gg, wheel-load, understeer, tire"});
  }
  std::string term, lower = out;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ends_with(lower, ".png")) term = "pngcairo size 1200,700 enhanced font 'DejaVu Sans,11'";
  else if (ends_with(lower, ".svg")) term = "svg size 1200,700 enhanced font 'DejaVu Sans,11' background '#ffffff'";
  else throw InputError(Error{"--out", 0, out, "must end in .png or .svg"});
  // gnuplot, failing to open its output, draws to its stdout instead: a PNG's bytes on the terminal.
  if (const std::string why = file_unwritable(out); !why.empty())
    throw InputError(Error{"--out", 0, out, "cannot write it: " + why});

  char data[] = "/tmp/apex_plot_XXXXXX";
  const int fd = mkstemp(data);
  if (fd < 0) throw InputError(Error{"/tmp", 0, "", "cannot create a temporary file"});
  ::close(fd);
  {
    std::ofstream d(data);
    d.precision(9);
    for (const Series& s : series) {  // one gnuplot data block per series, separated by two blank lines
      for (size_t i = 0; i < s.x.size(); ++i) d << s.x[i] << " " << s.y[i] << "\n";
      d << "\n\n";
    }
  }
  std::string script = "set terminal " + term + "\nset output " + quote(out) + "\n";
  script += "set title " + quote(title.empty() ? telemetry : title) + " noenhanced\n";
  script += "set xlabel " + quote(xlabel) + " noenhanced\nset ylabel " + quote(ylabel) + " noenhanced\n";
  if (!y2label.empty()) script += "set y2label " + quote(y2label) + " noenhanced\nset y2tics\nset ytics nomirror\n";
  script += "set grid\nset key outside right top noenhanced\n";
  if (square) script += "set size ratio -1\nset xzeroaxis\nset yzeroaxis\n";
  script += "plot ";
  for (size_t i = 0; i < series.size(); ++i)
    script += (i ? ", " : "") + quote(data) + " index " + std::to_string(i) + " using 1:2 with " +
              (i < styles.size() ? styles[i] : style) + (series[i].y2 ? " axes x1y2" : "") +
              " title " + quote(series[i].title);
  script += "\nset output\n";
  std::FILE* gp = popen("gnuplot > /dev/null", "w");  // its output is the file; errors stay on stderr
  if (!gp) {
    std::remove(data);
    throw InputError(Error{"gnuplot", 0, "", "cannot run gnuplot (install gnuplot-nox: scripts/deps.sh)"});
  }
  std::fputs(script.c_str(), gp);
  const int rc = pclose(gp);
  std::remove(data);
  if (rc != 0) throw InputError(Error{"gnuplot", 0, "", "failed drawing " + out});
}

namespace {

int plot(const PlotOptions& o) {
  TirePlot tire;
  std::unique_ptr<CarParams> car;
  if (o.kind == "tire") {
    car = std::make_unique<CarParams>(load_car(o.car.empty() ? default_car_path() : o.car));
    tire.car = car.get();
    tire.wheel = o.wheel;
  }
  draw_plot(o.file, o.kind, o.channels, o.out, o.title, tire);
  std::printf("plot: %s\n", o.out.c_str());
  return 0;
}

}  // namespace

Command add_plot_command(CLI::App& app) {
  auto o = std::make_shared<PlotOptions>();
  CLI::App* cmd = app.add_subcommand("plot", "draw a telemetry file with gnuplot: time plots, g-g diagram, "
                                             "per-wheel load, understeer curve (PNG or SVG)");
  cmd->add_option("file", o->file, "telemetry file: CSV or HDF5")->required();
  cmd->add_option("--kind", o->kind, "time, gg, wheel-load, understeer or tire")
      ->check(CLI::IsMember({"time", "gg", "wheel-load", "understeer", "tire"}))
      ->capture_default_str();
  cmd->add_option("--channels", o->channels, "channels or prefixes for --kind time (speed, fz, yaw_rate ...)")
      ->delimiter(',');
  cmd->add_option("--out", o->out, "PLOT.png or PLOT.svg")->required();
  cmd->add_option("--title", o->title, "plot title (default: the file name)");
  cmd->add_option("--wheel", o->wheel, "--kind tire: fl, fr, rl or rr")->capture_default_str();
  cmd->add_option("--car", o->car, "--kind tire: the car the telemetry was recorded with (default car)");
  return [o] { return plot(*o); };
}

}  // namespace apex
