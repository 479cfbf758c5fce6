// apex validate: the standard maneuvers on a car (the default C5) against the published figures
// (docs/corvette_c5.md) and against closed forms (load transfer, coast-down); prints the table and
// writes it as Markdown (docs/validation.md by default).
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <unistd.h>

#include "app/commands.h"
#include "app/interrupt.h"
#include "app/progress.h"
#include "app/scenario_run.h"
#include "app/plot.h"
#include "app/sim_options.h"
#include "core/error.h"
#include "core/units.h"
#include "io/atomic_file.h"
#include "io/car_loader.h"
#include "io/telemetry_csv.h"
#include "sim/maneuver.h"
#include "sim/weight_transfer.h"
#include "vehicle/tire.h"

namespace apex {
namespace {

struct ValidateOptions {
  SimOptions sim;
  std::string out;  ///< the Markdown file (and its plots beside it); empty: print only
  bool check = false;  ///< exit 1 when a row misses its target band
};

struct Job {
  ManeuverSpec spec;
  bool record_loads = false;
  std::string telemetry;  ///< CSV to write ("" = none), for the report's plots
  ManeuverResult result;
  WeightTransferRecorder::Window loads;
};

void run_job(const CarParams& car, const SimSettings& s, Job& job, const StopRequest& stop) {
  GroundMesh g = make_ground(default_ground_for(job.spec.kind));
  place_for_maneuver(job.spec.kind, g);
  Simulation sim(car, g, s);
  WeightTransferRecorder rec(car);
  std::unique_ptr<TelemetryWriter> tel;
  if (!job.telemetry.empty()) tel = open_telemetry(job.telemetry);
  const StepObserver obs = [&](const SimSnapshot& snap) {
    if (job.record_loads) rec.record(snap);
    if (tel) tel->write(snap);
  };
  job.result = run_maneuver(sim, job.spec, obs, stop);
  if (tel) {
    tel->close();
    if (tel->failed()) throw InputError(Error{"", 0, "", "telemetry for the plots: " + tel->error()});
  }
  if (job.record_loads) job.loads = rec.peak_window();
}

struct Row {
  std::string quantity, simulated, reference, diff, note;
};

std::string fmt(double v, const char* f = "%.2f") {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

/// The car file as a repository path when it lies in params/ (the default), else as given.
std::string car_label(const std::string& path) {
  const size_t p = path.rfind("params/");
  return p == std::string::npos ? path : path.substr(p);
}

std::string pct(double sim, double ref) { return fmt(100.0 * (sim - ref) / ref, "%+.1f %%"); }

// Difference [%] of a simulated value from a published range [lo, hi]: zero inside, else from the nearer end.
double range_diff(double sim, double lo, double hi) {
  if (sim < lo) return 100.0 * (sim - lo) / lo;
  if (sim > hi) return 100.0 * (sim - hi) / hi;
  return 0.0;
}

// A published figure: the simulated value, the published range, what the row is for the calibration.
struct Published {
  std::string quantity;
  double sim, lo, hi;
  const char* f;       // printf format of the values
  std::string role;    // "calibrated (LMUY)" or "prediction"
  std::string note;
};

int validate(const ValidateOptions& o) {
  const CarParams car = load_car(o.sim.car);
  const SimSettings settings = o.sim.settings();
  const double g = units::kStandardGravity;
  std::vector<Job> jobs(7);
  jobs[0].spec.kind = ManeuverKind::kAcceleration;
  jobs[1].spec.kind = ManeuverKind::kTopSpeed;
  jobs[2].spec.kind = ManeuverKind::kBraking;
  jobs[2].spec.initial_speed = 60 * 0.44704;
  jobs[3].spec.kind = ManeuverKind::kSteadyStateCircle;  // Car and Driver's 300 ft skidpad: R = 45.72 m
  jobs[3].spec.radius = 45.72;
  jobs[3].spec.initial_speed = 4.0;
  jobs[3].spec.speed_ramp = 0.3;
  jobs[3].record_loads = true;
  jobs[4].spec.kind = ManeuverKind::kBraking;
  jobs[4].spec.initial_speed = 100.0 / 3.6;
  jobs[4].record_loads = true;
  jobs[5].spec.kind = ManeuverKind::kCoastDown;
  jobs[5].spec.initial_speed = 120.0 / 3.6;
  jobs[5].spec.final_speed = 20.0 / 3.6;
  jobs[6].spec.kind = ManeuverKind::kStepSteer;
  jobs[6].spec.initial_speed = 80.0 / 3.6;
  // Plots next to the report, named after it (docs/validation.md: validation_acceleration.png ...; a 60 Hz report
  // beside it keeps its own): telemetry of three runs to temporary files, drawn after.
  struct PlotSpec { size_t job; const char* kind; std::vector<std::string> channels; const char* suffix; const char* caption; };
  const std::vector<PlotSpec> plots = {
      {0, "time", {"speed", "gear"}, "_acceleration.png", "Acceleration from rest: speed and gear"},
      {4, "wheel-load", {}, "_braking_loads.png", "Braking from 100 km/h: tire loads"},
      {3, "understeer", {}, "_understeer.png", "ISO 4138 understeer curve on the 45.7 m circle"}};
  // Where the report goes, known writable before the maneuvers run (the plots go beside it).
  if (!o.out.empty())
    if (const std::string why = file_unwritable(o.out); !why.empty())
      throw InputError(Error{"", 0, "--out", o.out + ": cannot write it: " + why});
  const std::string stem = o.out.empty() ? std::string() : std::filesystem::path(o.out).stem().string();
  const std::filesystem::path dir = o.out.empty() ? std::filesystem::path() : std::filesystem::path(o.out).parent_path();
  if (!o.out.empty())
    for (const PlotSpec& p : plots)
      jobs[p.job].telemetry = (std::filesystem::temp_directory_path() / ("apex_validate_" + std::to_string(::getpid()) +
                                                                        "_" + std::to_string(p.job) + ".csv")).string();
  // One after the other (about 3 s in all): ODE's QuickStep reorders constraints with a process-wide random
  // generator, so cases on threads would not be bit-identical to the same case run alone (apex sweep runs its
  // cases in processes for that reason).
  {
    Progress progress("validate", static_cast<double>(jobs.size()));
    const InterruptScope interrupt;
    for (size_t i = 0; i < jobs.size() && !InterruptScope::requested(); ++i) {
      const std::string what = maneuver_name(jobs[i].spec.kind);
      run_job(car, settings, jobs[i], [&] {
        progress.update(static_cast<double>(i), what);
        return InterruptScope::requested();
      });
    }
    progress.clear();
    if (InterruptScope::requested()) {  // the report needs every maneuver: the old one stays, the finished are shown
      for (const Job& j : jobs)
        if (!j.telemetry.empty()) std::remove(j.telemetry.c_str());
      std::printf("interrupted (%s): %s not written (it needs every maneuver); finished:\n",
                  InterruptScope::signal_name(), o.out.empty() ? "the report" : o.out.c_str());
      for (const Job& j : jobs)
        if (j.result.ok) {
          std::printf("%s\n", maneuver_name(j.spec.kind));
          print_metrics(stdout, j.result);
        }
      return InterruptScope::exit_code();
    }
  }
  for (const Job& j : jobs)
    if (!j.result.ok) {
      std::fprintf(stderr, "apex validate: %s: %s\n", maneuver_name(j.spec.kind), j.result.message.c_str());
      return 1;
    }
  const ManeuverResult &acc = jobs[0].result, &top = jobs[1].result, &brk = jobs[2].result, &pad = jobs[3].result;
  std::vector<Row> closed;
  const double t60 = acc.value("0-60 mph (1 ft rollout)"), tq = acc.value("quarter mile");
  const double vq = acc.value("quarter mile trap speed"), vtop = top.value("top speed");
  const double d60 = brk.value("stopping distance"), ay = pad.value("max lateral accel");
  // The target band (issue 12): +-5 % at 250 Hz and above, +-7 % at lower rates (60 Hz).
  const double band = settings.rate_hz >= 250.0 - 1e-9 ? 5.0 : 7.0;
  const std::vector<Published> pub = {
      {"0-60 mph (1 ft rollout) [s]", t60, 4.8, 4.8, "%.2f", "prediction",
       "without rollout " + fmt(acc.value("0-60 mph")) + " s"},
      {"quarter mile [s]", tq, 13.3, 13.3, "%.2f", "prediction", ""},
      {"quarter mile trap speed [mph]", vq, 108, 108, "%.1f", "prediction", ""},
      {"top speed [mph]", vtop / 1.609344, 172, 175, "%.1f", "prediction",
       "in gear " + fmt(top.value("gear"), "%.0f")},
      {"60-0 mph [m]", d60, 35.4, 35.4, "%.1f", "calibrated (LMUX)",
       "mean " + fmt(brk.value("mean deceleration")) + " g; ABS " + (car.abs.enabled ? "on" : "off")},
      {"skidpad (R = 45.7 m) [g]", ay, 0.90, 0.93, "%.2f", "calibrated (LMUY)",
       "understeer gradient " + fmt(pad.value("understeer gradient")) + " deg/g"},
  };
  int misses = 0;
  // Load transfer at the windows of peak steady acceleration.
  const auto& bl = jobs[4].loads;
  const auto& cl = jobs[3].loads;
  const double lon_sim = bl.simulated[kFrontLeft].longitudinal + bl.simulated[kFrontRight].longitudinal;
  const double lon_cf = bl.closed[kFrontLeft].longitudinal + bl.closed[kFrontRight].longitudinal;
  closed.push_back({"longitudinal transfer to the front axle, braking at " + fmt(-bl.ax / g) + " g [N]",
                    fmt(lon_sim, "%.0f"), fmt(lon_cf, "%.0f"), pct(lon_sim, lon_cf), "m a h / L, h = " + fmt(WeightTransfer(car).cg_height(), "%.3f") + " m (wheels included)"});
  for (int axle = 0; axle < 2; ++axle) {
    const int r = 2 * axle + 1;
    const double s = cl.simulated[r].lateral, c = cl.closed[r].lateral;
    closed.push_back({std::string(axle == 0 ? "front" : "rear") + " lateral transfer per wheel at " + fmt(cl.ay / g) +
                          " g [N]",
                      fmt(std::fabs(s), "%.0f"), fmt(std::fabs(c), "%.0f"), pct(s, c),
                      "roll stiffness (suspension in series with the tires) split of m a h and the wheels' own " + fmt(cl.wheel_roll_moment, "%.0f") +
                          " N m (tire Mx, gyroscopic), with the roll-gravity couple; ARB part " + fmt(std::fabs(cl.simulated[r].arb), "%.0f") +
                          " N (closed " + fmt(std::fabs(cl.closed[r].arb), "%.0f") + ")"});
  }
  const ManeuverResult& cd = jobs[5].result;
  closed.push_back({"coast-down 120-20 km/h [s]", fmt(cd.value("coast-down time"), "%.1f"),
                    fmt(cd.value("coast-down time, closed form"), "%.1f"),
                    pct(cd.value("coast-down time"), cd.value("coast-down time, closed form")),
                    "force balance: the tires' rolling resistance My(v) at static load + 0.5 rho Cd A v^2"});
  const ManeuverResult& st = jobs[6].result;

  // What the tires allow at the loads the car had: peak Fy of each tire at its simulated load at the skidpad
  // limit, per axle over that axle's share of the weight; peak Fx of all four at the braking loads over the weight.
  const auto front_tire = make_tire_model(car.front_tire), rear_tire = make_tire_model(car.rear_tire);
  auto tire = [&](int i) -> const TireModel& { return i < 2 ? *front_tire : *rear_tire; };
  double cap[2] = {0, 0}, fx_cap = 0;
  for (int i = 0; i < kNumWheels; ++i) {
    cap[i / 2] += tire(i).peak_fy(cl.simulated[i].total);
    fx_cap += tire(i).peak_fx(bl.simulated[i].total);
  }
  const double wf = car.chassis.front_weight_fraction, W = car.chassis.total_mass * g;
  const double ay_front = cap[0] / (wf * W), ay_rear = cap[1] / ((1 - wf) * W), ax_tires = fx_cap / W;
  const double mu_static = tire(kFrontLeft).peak_fy(0.25 * W) / (0.25 * W);
  closed.push_back({"tire-limited lateral g, front / rear axle (peak Fy at the simulated loads)",
                    fmt(ay) + " (car)", fmt(ay_front) + " / " + fmt(ay_rear), pct(ay, std::min(ay_front, ay_rear)),
                    "front tire peak mu " + fmt(mu_static) + " at a quarter of the weight"});
  closed.push_back({"tire-limited braking g (peak Fx at the simulated loads)", fmt(brk.value("mean deceleration")) + " (car, mean)",
                    fmt(ax_tires), pct(brk.value("mean deceleration"), ax_tires),
                    std::string(car.abs.enabled ? "ABS on" : "no ABS: the driver backs off at lock-up") +
                        "; the pedal takes 0.2 s to full travel"});

  std::ostringstream md;
  std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&now));
  md << "# Validation: " << car.name << " against published figures and closed forms\n\n";
  md << "Written by `apex validate` on " << date << " (" << fmt(settings.rate_hz, "%.0f") << " Hz, "
     << o.sim.solver << "; car `" << car_label(o.sim.car) << "`). "
     << "Published figures: `docs/corvette_c5.md`. Maneuvers: docs/scenarios.md.\n\n";
  md << "## Against the published C5\n\n";
  md << "Target: every row within +-" << fmt(band, "%.0f") << " % of the published figure (of the nearer end of a "
        "range) at this rate. The tires' two grip scales were calibrated on the rows so marked; the others are "
        "predictions (docs/tires.md, \"The C5's tyres\").\n\n";
  md << "| quantity | simulated | published | difference | target | role | note |\n"
        "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const Published& r : pub) {
    const double d = range_diff(r.sim, r.lo, r.hi);
    const bool ok = std::fabs(d) <= band;
    misses += ok ? 0 : 1;
    const std::string ref = r.lo == r.hi ? fmt(r.lo, r.f) : fmt(r.lo, r.f) + "-" + fmt(r.hi, r.f);
    md << "| " << r.quantity << " | " << fmt(r.sim, r.f) << " | " << ref << " | " << fmt(d, "%+.1f %%") << " | "
       << (ok ? "within" : "**missed**") << " | " << r.role << " | " << r.note << " |\n";
  }
  md << "\n";
  auto table = [&](const char* ref, const std::vector<Row>& rows) {
    md << "| quantity | simulated | " << ref << " | difference | note |\n| --- | --- | --- | --- | --- |\n";
    for (const Row& r : rows)
      md << "| " << r.quantity << " | " << r.simulated << " | " << r.reference << " | " << r.diff << " | " << r.note
         << " |\n";
    md << "\n";
  };
  md << "## Against closed forms\n\n";
  table("closed form", closed);
  md << "## Outside the target band\n\n";
  bool any = false;
  for (const Published& r : pub) {
    const double d = range_diff(r.sim, r.lo, r.hi);
    if (std::fabs(d) <= band) continue;
    any = true;
    md << "- **" << r.quantity << "** " << fmt(d, "%+.1f %%") << ": ";
    if (r.quantity.rfind("skidpad", 0) == 0)
      md << "the tires' lateral grip. At the car's limit the tires at their loads can give " << fmt(ay_front)
         << " g (front axle) and " << fmt(ay_rear) << " g (rear axle); the front tire's peak mu is " << fmt(mu_static)
         << " at a quarter of the car's weight and falls with load. The front tires work at "
         << fmt(pad.value("front slip angle at the limit"), "%.1f") << " deg of slip angle and carry "
         << fmt(100.0 * pad.value("front share of lateral force at the limit"), "%.0f")
         << " % of the lateral force. The lateral grip scale is the tire files' (`LMUY` in a .tir, `friction_scale` "
            "in a Pacejka '89 file).\n";
    else if (r.quantity.rfind("60-0", 0) == 0)
      md << "the tires (" << fmt(ax_tires) << " g available at the braking loads) and " 
         << (car.abs.enabled ? "the ABS cycling below the peak" : "no ABS: the driver backs off at lock-up")
         << "; the pedal takes 0.2 s to full travel. The longitudinal grip scale is the tire files' (`LMUX` in a "
            ".tir).\n";
    else
      md << "see the notes in the table.\n";
  }
  if (!any) md << "None.\n";
  md << "\n## Handling (no published figure)\n\n";
  md << "- ISO 4138 understeer gradient (R = 45.7 m, 0.1-0.4 g): " << fmt(pad.value("understeer gradient")) << " deg/g\n";
  md << "- ISO 7401 step steer at 80 km/h (" << fmt(st.value("steer step (road wheel)")) << " deg road wheel, "
     << fmt(st.value("steady lateral accel")) << " g): yaw-rate gain " << fmt(st.value("yaw-rate gain")) << " 1/s, response time "
     << fmt(st.value("yaw-rate response time (50 % steer to 90 %)"), "%.3f") << " s, overshoot "
     << fmt(st.value("yaw-rate overshoot"), "%.1f") << " %\n\n";
  if (!o.out.empty()) {
    md << "## Plots\n\n";
    for (const PlotSpec& p : plots) {
      const std::string file = stem + p.suffix;
      draw_plot(jobs[p.job].telemetry, p.kind, p.channels, (dir / file).string(), p.caption);
      std::remove(jobs[p.job].telemetry.c_str());
      md << "![" << p.caption << "](" << file << ")\n\n";
    }
  }
  const std::string text = md.str();
  std::fputs(text.c_str(), stdout);
  if (!o.out.empty()) {
    write_file_atomically(o.out, text, "--out");
    std::printf("written: %s\n", o.out.c_str());
  }
  if (o.check && misses > 0) {
    std::fprintf(stderr, "apex validate: %d published figure(s) outside +-%.0f %%\n", misses, band);
    return 1;
  }
  return 0;
}

}  // namespace

Command add_validate_command(CLI::App& app) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "validate", "standard maneuvers vs the published C5 figures and closed forms; writes a Markdown table");
  o->sim.add_to(*cmd);
  cmd->add_option("--out", o->out,
                  "Markdown file to write, its plots beside it (default: print only; the project's own is "
                  "docs/validation.md)");
  cmd->add_flag("--check", o->check, "exit 1 when a published figure is outside its target band (+-5 % at 250 Hz "
                                     "and above, +-7 % below)");
  return [o] { return validate(*o); };
}

}  // namespace apex
