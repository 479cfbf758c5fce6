#include "app/replay_setup.h"

#include <cinttypes>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>

#include "app/paths.h"
#include "core/error.h"
#include "io/car_loader.h"
#include "io/file_bytes.h"
#include "io/track_sidecar.h"

namespace apex {

ReplayFileRef replay_file_ref(const std::string& role, const std::string& path) {
  ReplayFileRef f{role, path, 0, 0};
  std::string bytes;
  if (!read_file_bytes(path, bytes)) return f;
  f.size = bytes.size();
  f.hash = content_hash(bytes);
  return f;
}

namespace {

// Absolute: a replay is often played back from another folder than the one it was recorded in.
std::string absolute(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::absolute(path, ec);
  return ec ? path : p.lexically_normal().string();
}

void add_file(std::vector<ReplayFileRef>& files, const std::string& role, const std::string& relative) {
  if (relative.empty()) return;
  const std::string path = absolute(relative);
  for (const ReplayFileRef& f : files)
    if (f.path == path) return;
  files.push_back(replay_file_ref(role, path));
}

std::string surfaces_of(const TrackOptions& t) { return t.surfaces.empty() ? default_surfaces_path() : t.surfaces; }

}  // namespace

ReplayHeader make_replay_header(const std::string& verb, const SimOptions& sim, const TrackOptions& track,
                                const CarParams& car, const World& world, const std::vector<RaceEntry>& field,
                                uint64_t seed, int laps) {
  ReplayHeader h;
  h.apex_version = APEX_VERSION;
  char utc[32];
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  std::strftime(utc, sizeof utc, "%Y-%m-%dT%H:%M:%SZ", &tm);
  h.recorded_utc = utc;
  h.verb = verb;
  h.settings = world.settings();
  const auto add_car = [&](const std::string& file, const CarParams& c) {
    add_file(h.files, "car", file);
    for (const TireParams* t : {&c.front_tire, &c.rear_tire}) {
      add_file(h.files, "tire", t->source_file);
      add_file(h.files, "tire", t->tir_file);
    }
  };
  add_car(sim.car, car);
  for (const RaceEntry& e : field)  // a field of several car files: each one's files
    if (!e.car.source_file.empty()) add_car(e.car.source_file, e.car);
  add_file(h.files, "track", track.file);
  const std::string side = sidecar_path(track.file);
  if (std::filesystem::is_regular_file(side)) add_file(h.files, "sidecar", side);
  add_file(h.files, "surfaces", surfaces_of(track));
  const std::string car_file = absolute(sim.car);
  h.track_up = track.up;
  h.track_scale = track.scale;
  h.ground_hash = ground_hash(world.ground());
  h.seed = seed;
  h.laps = laps;
  for (CarId k = 0; k < world.car_count(); ++k) {
    ReplayCar c;
    const size_t i = static_cast<size_t>(k);
    c.name = i < field.size() ? field[i].name : "car-" + std::to_string(k + 1);
    c.car_file = i < field.size() && !field[i].car.source_file.empty() ? absolute(field[i].car.source_file) : car_file;
    if (i < field.size()) {
      c.grip = field[i].skill.grip;
      c.reaction = field[i].skill.reaction;
      c.human = field[i].human;
    } else {
      c.human = true;
    }
    c.spawn = world.car(k).spawn_pose();
    h.cars.push_back(std::move(c));
  }
  return h;
}

std::string default_replay_path(const std::string& verb) {
  return new_data_file("replays", verb, "apexreplay", "--record");
}

ReplayWorld build_replay_world(const ReplayHeader& h) {
  ReplayWorld r;
  for (const ReplayFileRef& f : h.files) {
    const ReplayFileRef now = replay_file_ref(f.role, f.path);
    char b[160];
    if (now.size == 0 && now.hash == 0 && f.size != 0)
      std::snprintf(b, sizeof b, "cannot read it now");
    else if (now.hash != f.hash)
      std::snprintf(b, sizeof b, "its content changed since the recording (hash %016" PRIx64 ", recorded %016" PRIx64 ")",
                    now.hash, f.hash);
    else
      continue;
    r.warnings.push_back(f.role + " file " + f.path + ": " + b);
  }
  TrackOptions to = replay_track_options(h);
  LoadedTrack lt = to.load();
  r.ground = std::make_shared<const GroundMesh>(std::move(lt.track.ground));
  if (ground_hash(*r.ground) != h.ground_hash)
    r.warnings.push_back("the track's collision ground is not the one recorded (another mesh, scale or surfaces)");
  r.world = replay_world_on(h, r.ground, std::move(lt.index));
  return r;
}

TrackOptions replay_track_options(const ReplayHeader& h) {
  TrackOptions to;
  for (const ReplayFileRef& f : h.files) {
    if (f.role == "track") to.file = f.path;
    if (f.role == "surfaces") to.surfaces = f.path;
  }
  if (to.file.empty()) throw InputError(Error{"", 0, "replay", "its header names no track file"});
  to.up = h.track_up;
  to.scale = h.track_scale;
  return to;
}

std::unique_ptr<World> replay_world_on(const ReplayHeader& h, std::shared_ptr<const GroundMesh> ground,
                                       std::unique_ptr<GroundIndex> index) {
  auto world = std::make_unique<World>(std::move(ground), h.settings, std::move(index));
  std::map<std::string, CarParams> cars;
  for (const ReplayCar& c : h.cars) {
    auto it = cars.find(c.car_file);
    if (it == cars.end()) it = cars.emplace(c.car_file, load_car(c.car_file)).first;
    world->add_car(it->second, c.spawn);
  }
  return world;
}

std::unique_ptr<ReplayRecorder> open_drive_recorder(const std::string& file, SimOptions sim, const TrackOptions& track,
                                                    const CarParams& car, const World& world, const Race* race,
                                                    int laps) {
  std::vector<RaceEntry> entries;
  for (CarId k = 0; k < world.car_count(); ++k)
    entries.push_back(race ? race->entry(k) : RaceEntry{"you", car, AiSkill{}, true});
  if (sim.car.empty()) sim.car = default_car_path();
  return std::make_unique<ReplayRecorder>(file.empty() ? default_replay_path("drive") : file,
                                          make_replay_header("drive", sim, track, car, world, entries, 1, laps), world);
}

}  // namespace apex
