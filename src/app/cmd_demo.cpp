// apex demo: the headless demo. Launch to 100 km/h, brake to rest, one lap of the 50 m skidpad, and a lap of the
// default circuit (or --track) by the driver model.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "app/paths.h"
#include "app/sim_options.h"
#include "app/track_options.h"
#include "core/units.h"
#include "io/car_loader.h"
#include "sim/demo.h"
#include "sim/lap.h"

namespace apex {
namespace {

struct DemoOptions {
  SimOptions sim;
  TrackOptions track;
};

int run(const DemoOptions& d) {
  const SimOptions& o = d.sim;
  const CarParams car = load_car(o.car);
  const SimSettings s = o.settings();
  std::printf("apex headless demo: %s, %.0f Hz, %s\n", car.name.c_str(), s.rate_hz, o.solver.c_str());
  const LaunchResult l = run_launch_and_brake(car, s, units::kmh_to_m_per_s(100.0));
  if (!l.ok) { std::printf("launch/brake failed: %s\n", l.message.c_str()); return 1; }
  std::printf("launch: 0-100 km/h in %.2f s (%.1f m), shifts %d\n", l.accel_time, l.accel_distance, l.shifts);
  std::printf("brake: 100-0 km/h in %.2f s, %.1f m, peak decel %.2f g\n", l.brake_time, l.brake_distance,
              l.peak_decel / units::kStandardGravity);
  const SkidpadResult sk = run_skidpad_lap(car, s, 50.0, units::kmh_to_m_per_s(60.0));
  if (!sk.ok) { std::printf("skidpad failed: %s\n", sk.message.c_str()); return 1; }
  std::printf("skidpad R = 50 m at %.1f km/h: lap %.2f s, lateral %.2f g (peak %.2f g), max path error %.2f m\n",
              units::m_per_s_to_kmh(sk.speed), sk.lap_time, sk.mean_lateral_accel / units::kStandardGravity,
              sk.peak_lateral_accel / units::kStandardGravity, sk.max_path_error);
  TrackOptions to = d.track;
  if (to.file.empty()) to.file = default_track_path();
  LoadedTrack t = to.load();
  Simulation sim(car, std::make_shared<const GroundMesh>(std::move(t.track.ground)), s, std::move(t.index));
  const LapResult lap = run_lap(sim);
  if (!lap.completed) {
    std::printf("lap of %s failed: %s\n", t.track.name.c_str(), lap.message.c_str());
    return 1;
  }
  std::printf("lap of %s (%.0f m): %d:%06.3f, top speed %.0f km/h in gear %d, path deviation max %.2f m (rms %.2f)%s\n",
              t.track.name.c_str(), lap.distance, static_cast<int>(lap.lap_time / 60.0),
              std::fmod(lap.lap_time, 60.0), units::m_per_s_to_kmh(lap.max_speed), lap.max_gear, lap.max_deviation,
              lap.rms_deviation, lap.off_road_steps ? ", left the road" : ", all four tires on the road");
  return 0;
}

}  // namespace

Command add_demo_command(CLI::App& app) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "demo", "headless demo: 0-100 km/h launch, braking to rest, a skidpad lap, a lap of the default circuit");
  o->sim.add_to(*cmd);
  o->track.add_to(*cmd);
  return [o] { return run(*o); };
}

}  // namespace apex
