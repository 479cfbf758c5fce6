#include "sim/lap.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "sim/watchdog.h"

namespace apex {
namespace {

Vec2 xy(const SimSnapshot& s) { return Vec2(s.chassis.position.x(), s.chassis.position.y()); }

DriverModelSettings model_settings(const LapSettings& set) {
  DriverModelSettings ds;
  ds.lookahead_time = set.lookahead_time;
  return ds;
}

/// True when a tire touches a surface that is not a road kind (run-off, barrier); names the first in `first`.
bool off_road(const SimSnapshot& s, const GroundMesh& g, std::string* first) {
  for (const WheelSnapshot& w : s.wheels) {
    if (!w.contact) continue;
    const Surface& surf = g.surfaces[std::min<size_t>(w.surface, g.surfaces.size() - 1)];
    if (surf.kind == SurfaceKind::kRoad) continue;
    if (first) *first = surf.name;
    return true;
  }
  return false;
}

/// Why the session cannot be driven on the ground's path, or nothing: a closed path is lapped; an open one (a
/// point-to-point road) needs a session timed from a start line to a finish line.
const char* no_lap_path(const GroundMesh& g, const LapSession& session) {
  if (g.path.size() < 3) return "the track has no centreline to drive";
  if (!g.path_closed && !session.timer().point_to_point())
    return "the track's centreline is open and the session has no finish line to time a run to";
  return nullptr;
}

/// One step of the lap driver: false with `message` set when the watchdog stopped the car or the observer did.
bool drive_step(Simulation& sim, LapDriver& driver, const LapObserver& observe, std::string& message) {
  if (sim.step(driver.inputs(sim.snapshot(), sim.dt())) != kStepOk) {
    message = describe_status(sim.snapshot().status, sim.snapshot());
    return false;
  }
  if (observe && !observe(sim.snapshot())) {
    message = "interrupted";
    return false;
  }
  driver.advance(sim.snapshot());
  return true;
}

}  // namespace

LapDriver::LapDriver(const Simulation& sim, const LapSettings& set)
    : model_(sim.ground().path, sim.ground().path_closed, sim.car().wheelbase, model_settings(set)),
      profile_(sim.ground().path, sim.ground().path_closed, set.limits),
      progress_(model_) {
  progress_.update(xy(sim.snapshot()));
  start_ = model_.progress(xy(sim.snapshot()));
}

DriverInputs LapDriver::inputs(const SimSnapshot& s, double dt) {
  // Aim at the speed a little ahead so the controller's lag does not carry the car into a corner too fast.
  const double target = profile_.at(start_ + progress_.travelled() + std::max(s.speed, 0.0) * 0.5);
  DriverInputs in = model_.update(s, target, dt);
  if (s.gear == kGearNeutral) in.gear = 1;  // the automatic shifter takes it from first
  // A driver feels the rear step out and lifts: throttle is backed off as the rear tires' slip angle goes past
  // ~4 degrees (near their peak), fully by ~7 degrees. Without it, power oversteer out of slow corners spins the
  // car; the speed controller alone does not know about yaw.
  const double rear_slip =
      std::max(std::fabs(s.wheels[kRearLeft].slip_angle), std::fabs(s.wheels[kRearRight].slip_angle));
  in.throttle *= std::clamp(1.0 - (rear_slip - 0.07) / 0.05, 0.0, 1.0);
  return in;
}

double LapDriver::advance(const SimSnapshot& s) { return progress_.update(xy(s)); }

double LapDriver::lateral_deviation(const SimSnapshot& s) const { return model_.lateral_deviation(xy(s)); }

LapResult run_lap(Simulation& sim, const LapSettings& set, const LapObserver& observe) {
  LapResult r;
  const GroundMesh& g = sim.ground();
  if (g.path.size() < 3) {  // an open path (a hill climb) is driven from the car to its end
    r.message = "the track has no centreline to drive";
    return r;
  }
  LapDriver driver(sim, set);
  const double lap = g.path_closed ? driver.path_length() : driver.path_length() - driver.start() - kOpenPathEnd;
  if (lap <= 0.0) {  // spawned at (or past) the open path's end: nothing to drive, no time to report
    r.message = "the car starts at the end of the track's open centreline";
    return r;
  }
  const double t0 = sim.snapshot().time;
  double sum_sq = 0.0, travelled = 0.0;
  long n = 0;
  while (travelled < lap) {
    if (!drive_step(sim, driver, observe, r.message)) return r;
    const SimSnapshot& sn = sim.snapshot();
    travelled = driver.travelled();
    const double dev = std::fabs(driver.lateral_deviation(sn));
    r.max_deviation = std::max(r.max_deviation, dev);
    sum_sq += dev * dev;
    ++n;
    r.max_speed = std::max(r.max_speed, sn.speed);
    r.max_gear = std::max(r.max_gear, sn.gear);
    std::string surface;
    if (off_road(sn, g, &surface)) {
      if (r.off_road_steps == 0) {
        r.off_road_surface = surface;
        r.off_road_at = g.path_closed ? std::fmod(driver.start() + travelled + lap, lap) : driver.start() + travelled;
      }
      ++r.off_road_steps;
    }
    if (sn.time - t0 > set.time_limit) {
      r.message = "no lap in " + std::to_string(static_cast<int>(set.time_limit)) + " s";
      return r;
    }
  }
  r.completed = true;
  r.lap_time = sim.snapshot().time - t0;
  r.distance = travelled;
  r.rms_deviation = n ? std::sqrt(sum_sq / n) : 0.0;
  return r;
}

TimedLaps run_timed_laps(Simulation& sim, LapSession& session, int laps, const LapSettings& set,
                         const LapObserver& observe, const std::function<void(const LapTime&)>& on_lap) {
  TimedLaps r;
  const GroundMesh& g = sim.ground();
  if (const char* why = no_lap_path(g, session)) {
    r.message = why;
    return r;
  }
  std::optional<LapDriver> driver(std::in_place, sim, set);
  // A point-to-point road's runs each start where the first did: the car is put back there after each finish.
  const SpawnPose run_start{sim.snapshot().chassis.position, sim.snapshot().yaw};
  session.start(sim.snapshot());
  double since_lap = sim.snapshot().time;  // a lap (or the out-lap) must end within the time limit
  while (static_cast<int>(r.laps.size()) < laps) {
    if (!drive_step(sim, *driver, observe, r.message)) return r;
    const SimSnapshot& sn = sim.snapshot();
    r.max_deviation = std::max(r.max_deviation, std::fabs(driver->lateral_deviation(sn)));
    r.off_road_steps += off_road(sn, g, nullptr);
    if (const auto lap = session.update(sn)) {
      r.laps.push_back(*lap);
      since_lap = sn.time;
      if (on_lap) on_lap(*lap);
      if (!g.path_closed && static_cast<int>(r.laps.size()) < laps) {
        sim.reset_car(run_start);
        session.relocate(sim.snapshot());
        driver.emplace(sim, set);
      }
    }
    if (sn.time - since_lap > set.time_limit) {
      r.message = "no crossing of the start/finish gate in " + std::to_string(static_cast<int>(set.time_limit)) +
                  " s";
      return r;
    }
  }
  r.completed = true;
  return r;
}

}  // namespace apex
