// apex replay FILE: what a recorded session (.apexreplay) holds (header, files, field, chunks, where it ends);
// with --verify, the session simulated again from a keyframe with the recorded inputs, every later keyframe
// compared bit for bit, the first divergence reported (time, car, quantity); with --out DIR, also every car's
// telemetry of the re-simulated session (DIR/NAME.csv, as apex race --out). Exit 0: no divergence; 1: diverged
// (or a telemetry file failed).
#include <CLI/CLI.hpp>

#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "app/commands.h"
#include "app/progress.h"
#include "app/replay_setup.h"
#include "core/error.h"
#include "core/units.h"
#include "io/atomic_file.h"
#include "io/replay_codec.h"
#include "io/telemetry_csv.h"

namespace apex {
namespace {

struct ReplayOptions {
  std::string file;
  bool verify = false;
  double from = 0.0;  ///< [s]
  std::string out;    ///< folder for one telemetry CSV per car of the re-simulation
};

std::string solver_name(const SolverSettings& s) {
  return s.solver == Solver::kQuickStep ? "quick:" + std::to_string(s.iterations) : "world";
}

void print_info(const std::string& file, const ReplayRead& r) {
  const ReplayHeader& h = r.data.header;
  const ReplayData& d = r.data;
  std::printf("%s: apex replay format %u, recorded by apex %s (apex %s) at %s\n", file.c_str(), r.scan.version,
              h.apex_version.c_str(), h.verb.c_str(), h.recorded_utc.c_str());
  std::printf("settings: %.6g Hz x %d substeps, solver %s; a keyframe every %u steps (%.3f s)\n", h.settings.rate_hz,
              h.settings.substeps, solver_name(h.settings.solver).c_str(), h.keyframe_steps,
              h.keyframe_steps / h.settings.rate_hz);
  for (const ReplayFileRef& f : h.files)
    std::printf("file: %-8s %s (%" PRIu64 " bytes, FNV-1a %016" PRIx64 ")\n", f.role.c_str(), f.path.c_str(), f.size,
                f.hash);
  std::printf("ground: FNV-1a %016" PRIx64 "%s%s%s\n", h.ground_hash, h.track_up.empty() ? "" : ", up ",
              h.track_up.c_str(), h.track_scale > 0 ? (", scale " + std::to_string(h.track_scale)).c_str() : "");
  std::printf("field: %zu car%s, seed %" PRIu64 ", %d lap%s\n", h.cars.size(), h.cars.size() == 1 ? "" : "s", h.seed,
              h.laps, h.laps == 1 ? "" : "s");
  for (size_t k = 0; k < h.cars.size(); ++k) {
    const ReplayCar& c = h.cars[k];
    const Vec3& p = c.spawn.position;
    std::printf("  car %zu %s: %s, %s", k, c.name.c_str(), c.car_file.c_str(), c.human ? "driven by a person" : "AI");
    if (!c.human) std::printf(" (grip %.3f, reaction %.3f s)", c.grip, c.reaction);
    std::printf(", built at (%.3f, %.3f, %.3f) m heading %.1f deg\n", p.x(), p.y(), p.z(),
                c.spawn.heading * 180.0 / units::kPi);
  }
  std::map<uint32_t, size_t> kinds;
  for (const ReplayChunk& c : r.scan.chunks) ++kinds[c.type];
  std::string list;
  for (const auto& [type, n] : kinds) list += (list.empty() ? "" : ", ") + std::to_string(n) + " " + chunk_type_text(type);
  size_t overrides = 0;
  for (const ReplayInputs& in : d.inputs) overrides += in.overrides.size();
  std::printf("chunks: %zu (%s), %" PRIu64 " bytes; %zu car state%s set by a reset\n", r.scan.chunks.size(),
              list.c_str(), r.scan.file_size, overrides, overrides == 1 ? "" : "s");
  if (d.keyframes.empty()) {
    std::printf("duration: none (no keyframe)\n");
  } else {
    std::printf("duration: %.3f s in keyframes (steps %" PRIu64 " to %" PRIu64 "), inputs to step %" PRIu64 "\n",
                d.duration(), d.keyframes.front().steps, d.keyframes.back().steps, d.last_step());
  }
  if (d.end) std::printf("ended: %s at %.3f s (step %" PRIu64 ")\n", d.end->reason.c_str(), d.end->time, d.end->steps);
  else if (r.stopped.empty()) std::printf("ended: no end chunk (the session did not close the file)\n");
  if (!r.stopped.empty()) std::printf("%s\n", r.stopped.c_str());
}

int replay(const ReplayOptions& o) {
  const ReplayRead r = read_replay(o.file);
  print_info(o.file, r);
  if (!o.verify && o.out.empty()) return 0;
  const ReplayData& d = r.data;
  if (d.keyframes.empty()) throw InputError(Error{o.file, 0, "--verify", "the file holds no keyframe to start from"});
  ReplayWorld rw = build_replay_world(d.header);
  for (const std::string& w : rw.warnings) std::printf("warning: %s\n", w.c_str());
  const size_t from = keyframe_at(d, o.from);
  std::printf("verify: from keyframe %zu (%.3f s), %d car%s with the recorded inputs\n", from, d.keyframes[from].time,
              rw.world->car_count(), rw.world->car_count() == 1 ? "" : "s");
  std::fflush(stdout);
  std::vector<std::unique_ptr<TelemetryWriter>> telemetry;
  if (!o.out.empty()) {
    if (const std::string why = make_folder(o.out); !why.empty())
      throw InputError(Error{"", 0, "--out", o.out + ": cannot make the folder: " + why});
    for (const ReplayCar& c : d.header.cars) telemetry.push_back(open_telemetry(o.out + "/" + c.name + ".csv"));
  }
  Progress progress("verify", static_cast<double>(d.keyframes.size() - 1 - from));
  const VerifyResult v = verify_replay(
      *rw.world, d, from,
      [&](size_t k) {
        progress.update(static_cast<double>(k - from),
                        "at " + std::to_string(static_cast<int>(d.keyframes[k].time)) + " s");
      },
      [&](const World& w) {
        for (size_t k = 0; k < telemetry.size(); ++k) telemetry[k]->write(w.car(static_cast<CarId>(k)).snapshot());
      });
  progress.clear();
  bool telemetry_failed = false;
  for (auto& t : telemetry) {
    t->close();
    if (t->failed()) {
      std::fprintf(stderr, "apex replay: telemetry: %s\n", t->error().c_str());
      telemetry_failed = true;
    }
  }
  if (!o.out.empty() && !telemetry_failed) std::printf("telemetry: %s/ (one CSV per car)\n", o.out.c_str());
  if (v.divergence) {
    const ReplayDivergence& x = *v.divergence;
    const std::string who = x.car < 0 ? "the world" : "car " + std::to_string(x.car) + " (" + x.car_name + ")";
    std::printf("verify: DIVERGED at %.3f s (step %" PRIu64 "): %s: %s recorded %s, replayed %s\n", x.time, x.step,
                who.c_str(), x.difference.field.c_str(), x.difference.a.c_str(), x.difference.b.c_str());
    if (v.keyframes_compared <= 1) std::printf("verify: it diverged before the first keyframe after the start\n");
    else
      std::printf("verify: the %zu keyframe%s before it matched bit for bit\n", v.keyframes_compared - 1,
                  v.keyframes_compared == 2 ? "" : "s");
    return 1;  // the telemetry written holds the session up to the divergence
  }
  std::printf("verify: no divergence: %zu keyframe%s bit-identical from %.3f s to %.3f s (%" PRIu64 " steps)\n",
              v.keyframes_compared, v.keyframes_compared == 1 ? "" : "s", v.from_time, v.to_time, v.steps);
  // A cut or damaged file: what could be read matched, but the recording is not whole; exit 1 so that a script
  // checking a replay tells it from a complete one.
  if (!r.stopped.empty()) {
    std::printf("verify: the file was cut or damaged: verified up to where it is readable, not the whole session\n");
    return 1;
  }
  return telemetry_failed ? 1 : 0;
}

}  // namespace

Command add_replay_command(CLI::App& app) {
  auto o = std::make_shared<ReplayOptions>();
  CLI::App* cmd = app.add_subcommand("replay", "what a recorded session (.apexreplay) holds; --verify re-simulates it");
  cmd->add_option("file", o->file, "replay file (apex race --record, apex drive --record)")->required();
  cmd->add_flag("--verify", o->verify,
                "simulate again from a keyframe with the recorded inputs; compare every keyframe bit for bit");
  cmd->add_option("--from", o->from, "start the verification at the last keyframe at or before this time [s]")
      ->check(CLI::Range(0.0, 1e9));
  cmd->add_option("--out", o->out, "also write every car's telemetry of the re-simulation here (NAME.csv; verifies)");
  return [cmd, o] {
    if (cmd->count("--from") > 0 && !o->verify && o->out.empty())
      throw InputError(Error{"", 0, "--from", "needs --verify or --out"});
    return replay(*o);
  };
}

}  // namespace apex
