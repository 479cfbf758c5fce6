// libFuzzer targets for every loader a user's file reaches (issue 13): the input becomes a file in a scratch
// folder laid out like params/ (cars/, tires/ with the shipped tyres, so a car file's tire references resolve),
// and the loader must either return or throw apex::InputError. Anything else (a crash, a sanitizer report, another
// exception, a hang past libFuzzer's -timeout) is a finding: its input goes into tests/corpus/TARGET/ as a
// regression case. One source, one executable per target: APEX_FUZZ_TARGET names it (scripts/fuzz.sh).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/telemetry_file.h"
#include "assets/terrain_loader.h"
#include "assets/track_loader.h"
#include "core/error.h"
#include "io/car_loader.h"
#include "io/inputs_loader.h"
#include "io/keyboard_loader.h"
#include "io/replay_codec.h"
#include "io/rules_loader.h"
#include "io/scenario_loader.h"
#include "io/surfaces_loader.h"
#include "io/tir_reader.h"
#include "io/tire_loader.h"
#include "io/track_sidecar.h"
#include "io/wheel_loader.h"
#include "net/live_telemetry.h"
#include "track/stage.h"

namespace fs = std::filesystem;

namespace {

// The scratch folder: /tmp/apex_fuzz_PID/{cars,tracks}, and tires/ linked to the shipped tyres.
const fs::path& scratch() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("apex_fuzz_" + std::to_string(::getpid()));
    fs::create_directories(d / "cars");
    fs::create_directories(d / "tracks");
    std::error_code ec;
    fs::create_directory_symlink(fs::path(APEX_SOURCE_DIR) / "params" / "tires", d / "tires", ec);
    return d;
  }();
  return dir;
}

std::string write(const uint8_t* data, size_t size, const std::string& rel) {
  const fs::path p = scratch() / rel;
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p.string();
}

// The mesh target picks its format from the first byte, so one corpus covers the four formats tracks come in.
std::string mesh_name(const uint8_t* data, size_t size) {
  static const char* kExt[] = {".obj", ".gltf", ".glb", ".ac"};
  return std::string("tracks/track") + kExt[size ? data[0] % 4 : 0];
}

void run(const uint8_t* data, size_t size) {
  const std::string t = APEX_FUZZ_TARGET;
  if (t == "car") apex::load_car(write(data, size, "cars/car.toml"));
  else if (t == "tire") apex::load_tire(write(data, size, "cars/tire.toml"));
  else if (t == "tir") apex::load_tir(write(data, size, "cars/tyre.tir"));
  else if (t == "inputs") apex::InputSchedule::load(write(data, size, "cars/inputs.toml"));
  else if (t == "scenario") apex::load_scenario(write(data, size, "cars/scenario.toml"));
  else if (t == "surfaces") apex::load_surfaces(write(data, size, "cars/surfaces.toml"));
  else if (t == "keyboard") apex::load_key_bindings(write(data, size, "cars/keyboard.toml"));
  else if (t == "wheel") apex::load_wheel_mapping(write(data, size, "cars/wheel.toml"));
  else if (t == "sidecar") {  // and a point-to-point line's start and finish placed from what it read
    const apex::TrackSidecar sc = apex::load_track_sidecar(write(data, size, "tracks/sidecar.toml"));
    apex::Track track;
    track.centerline = sc.centerline;
    track.centerline_widths = sc.centerline_widths;
    track.road_width = sc.road_width;
    track.ground.path_closed = sc.centerline_closed;
    track.ground.spawn_position = sc.spawn_position;
    track.has_start_finish = sc.has_start_finish;
    track.finish = sc.finish;
    apex::place_stage_gates(track);
  }
  else if (t == "rules") apex::load_rules(write(data, size, "cars/rules.toml"));
  else if (t == "replay") apex::read_replay(write(data, size, "cars/race.apexreplay"));
  else if (t == "udp") apex::load_udp_telemetry(write(data, size, "cars/udp.toml"));
  else if (t == "telemetry") apex::read_telemetry(write(data, size, "cars/telemetry.csv"));
  else if (t == "heightmap") {  // a terrain's PNG, as the [terrain] table names it
    apex::TerrainSpec spec;
    spec.file = (scratch() / "tracks/terrain.toml").string();
    spec.heightmap = write(data, size, "tracks/height.png");
    spec.cell_size = 1.0;
    spec.height_scale = 100.0;
    apex::load_terrain(spec, 0);
  } else if (t == "mesh") {
    apex::TrackLoadOptions o;
    o.surfaces_file = std::string(APEX_SOURCE_DIR) + "/params/surfaces.toml";
    apex::load_track(write(data + (size ? 1 : 0), size ? size - 1 : 0, mesh_name(data, size)), o);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    run(data, size);
  } catch (const apex::InputError&) {
    // the contract: a bad file is a clear error
  }
  return 0;
}
