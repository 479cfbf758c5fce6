#include "sim/race.h"

#include "sim/watchdog.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace apex {
namespace {

Vec2 xy(const Vec3& p) { return Vec2(p.x(), p.y()); }

// The gate's midpoint.
Vec2 gate_mid(const Gate& g) { return 0.5 * (xy(g.left) + xy(g.right)); }

// Height of the centreline at arc length s, from its 3D points (the path is their projection).
double centre_height(const LoopPath& path, const std::vector<double>& z, double s) {
  if (z.empty()) return 0.0;
  const size_t i = path.segment_of(s), n = z.size();
  const double s0 = path.s_at(i), s1 = path.s_at(i + 1);
  return lerp(z[i % n], z[(i + 1) % n], s1 > s0 ? clamp((path.wrap(s) - s0) / (s1 - s0), 0.0, 1.0) : 0.0);
}

// An AI car on the grid before its start: held on the brakes with the clutch pedal down in first gear, the revs
// held at the clutch's bite point (a proportional throttle), as a driver waits for the lights.
DriverInputs grid_hold(const CarParams& car, const SimSnapshot& s) {
  DriverInputs in;
  in.brake = 1.0;
  in.clutch = 1.0;
  in.gear = 1;
  const double target = car.clutch.launch_engage_start;  // [rad/s]
  in.throttle = target > 0.0 ? clamp((target - s.engine_speed) / (0.25 * target), 0.0, 1.0) : 0.0;
  return in;
}

}  // namespace

Corridor track_corridor(const Track& track) {
  Corridor c;
  if (!track.centerline.empty())
    for (const Vec3& p : track.centerline) c.centre.push_back(xy(p));
  else
    c.centre = track.ground.path;
  if (c.centre.size() < 3) throw InputError(Error{"", 0, "track", "it has no closed centreline to race on"});
  if (c.centre.size() >= 2 && (c.centre.front() - c.centre.back()).norm() < 1e-9) c.centre.pop_back();
  const double w = track.road_width > 0.0 ? track.road_width : 10.0;
  c.width.assign(c.centre.size(), w);
  if (track.centerline_widths.size() >= c.centre.size())
    std::copy_n(track.centerline_widths.begin(), c.centre.size(), c.width.begin());
  return c;
}

std::vector<SpawnPose> centreline_poses(const Track& track, const Gate& gate, const std::vector<Vec2>& spots) {
  const Corridor c = track_corridor(track);
  const LoopPath centre(c.centre);
  std::vector<double> z;
  for (const Vec3& p : track.centerline) z.push_back(p.z());
  const double gate_s = centre.locate(gate_mid(gate)).s;
  std::vector<SpawnPose> poses;
  for (const Vec2& spot : spots) {
    const double s = gate_s + spot.x();
    const Vec2 t = centre.tangent(s);
    const Vec2 p = centre.point(s) + spot.y() * Vec2(-t.y(), t.x());
    poses.push_back(SpawnPose{Vec3(p.x(), p.y(), centre_height(centre, z, s)), std::atan2(t.y(), t.x())});
  }
  return poses;
}

std::vector<SpawnPose> race_grid(const Track& track, const Gate& gate, int cars, const RaceSettings& set) {
  std::vector<Vec2> spots;
  for (int k = 0; k < cars; ++k) {
    const int row = k / 2, column = k % 2;
    // Pole 6 m behind the line (its nose clear of it), each row `grid_row` back, the second column half a row
    // behind the first.
    spots.emplace_back(-6.0 - set.grid_row * row - 0.5 * set.grid_row * column,
                       (column == 0 ? 1.0 : -1.0) * set.grid_offset);
  }
  return centreline_poses(track, gate, spots);
}

PathShape road_shape(const LoopPath& line, const GroundIndex& ground, const std::vector<double>& heights) {
  const size_t n = line.size();
  PathShape shape;
  shape.bank.assign(n, 0.0);
  shape.vertical_curvature.assign(n, 0.0);
  std::vector<double> z(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec2 p = line.points()[i], t = line.tangent(line.s_at(i));
    z[i] = i < heights.size() ? heights[i] : 0.0;
    if (const auto hit = ground.below(p.x(), p.y(), z[i] + 3.0)) {
      z[i] = hit->z;
      shape.bank[i] = std::asin(clamp(hit->normal.dot(Vec3(-t.y(), t.x(), 0.0)), -1.0, 1.0));
    }
  }
  // d2z/ds2 over the points about 10 m either side (a mesh's small steps would otherwise be curvature).
  const double spacing = line.length() / static_cast<double>(n);
  const size_t k = std::max<size_t>(1, static_cast<size_t>(std::lround(10.0 / std::max(spacing, 1e-3))));
  const double h = static_cast<double>(k) * spacing;
  for (size_t i = 0; i < n; ++i)
    shape.vertical_curvature[i] = (z[(i + k) % n] - 2.0 * z[i] + z[(i + n - k % n) % n]) / (h * h);
  return shape;
}

std::vector<RaceEntry> make_field(const CarParams& car, const std::string& stem, int cars, uint64_t seed,
                                  GridOrder order) {
  return make_field(std::vector<FieldCar>(static_cast<size_t>(std::max(cars, 0)), FieldCar{car, stem}), seed, order);
}

std::vector<RaceEntry> make_field(const std::vector<FieldCar>& entries, uint64_t seed, GridOrder order) {
  const int cars = static_cast<int>(entries.size());
  std::vector<RaceEntry> field;
  uint64_t x = seed * 6364136223846793005ull + 1442695040888963407ull;
  auto uniform = [&x] {  // [0, 1): a 64-bit LCG's top bits (same on every platform)
    x = x * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(x >> 11) / 9007199254740992.0;
  };
  for (int k = 0; k < cars; ++k) {
    RaceEntry e;
    e.name = entries[static_cast<size_t>(k)].stem + "-" + std::to_string(k + 1);
    e.car = entries[static_cast<size_t>(k)].car;
    // Spread evenly over the range (so a small field is not all alike), then jittered.
    const double u = cars > 1 ? (k + 0.5 * uniform()) / cars : 0.5;
    e.skill.grip = 0.67 - 0.05 * u;
    e.skill.reaction = 0.15 * uniform();
    field.push_back(std::move(e));
  }
  std::stable_sort(field.begin(), field.end(), [order](const RaceEntry& a, const RaceEntry& b) {
    return order == GridOrder::kFastestFirst ? a.skill.grip > b.skill.grip : a.skill.grip < b.skill.grip;
  });
  return field;
}

Race::Race(std::shared_ptr<const GroundMesh> ground, std::unique_ptr<GroundIndex> index, const Track& track,
           std::shared_ptr<const RacingLine> line, const SimSettings& settings, std::vector<RaceEntry> entries,
           const RaceSettings& race)
    : world_(std::move(ground), settings, std::move(index)),
      entries_(std::move(entries)),
      line_(std::move(line)),
      centre_(track_corridor(track).centre),
      set_(race),
      lights_(StartLights::draw_hold(race.seed, race.procedure.lights_hold_min, race.procedure.lights_hold_max)) {
  if (entries_.empty()) throw InputError(Error{"", 0, "race", "no cars"});
  if (set_.laps < 1) throw InputError(Error{"", 0, "--laps", "must be at least 1"});
  if (set_.time_limit <= 0.0) set_.time_limit = 600.0 * set_.laps;
  for (const Vec3& p : track.centerline) centre_z_.push_back(p.z());
  if (world_.ground().path.size() < 3 || !world_.ground().path_closed)
    throw InputError(Error{"", 0, "track", "it has no closed centreline to race on"});
  const Gate gate = start_finish_gate(track, world_.ground());
  const std::vector<Gate> sectors = track.has_start_finish ? track.sectors : std::vector<Gate>{};
  gate_s_ = line_->path.locate(gate_mid(gate)).s;
  const std::vector<SpawnPose> grid = race_grid(track, gate, static_cast<int>(entries_.size()), set_);
  // The road under the racing line (bank, crests and dips) for the drivers' speed profiles.
  std::vector<double> heights;
  for (const Vec2& p : line_->path.points()) heights.push_back(centre_height(centre_, centre_z_, centre_.locate(p).s));
  const PathShape shape = road_shape(line_->path, world_.ground_index(), heights);
  for (size_t k = 0; k < entries_.size(); ++k) {
    world_.add_car(entries_[k].car, grid[k]);
    Car c{entries_[k].human ? nullptr : std::make_unique<AiDriver>(line_, entries_[k].car, entries_[k].skill, shape),
          LapSession(gate, sectors, set_.rules, world_.ground().path)};
    cars_.push_back(std::move(c));  // its session starts with the race, at the lights going out
  }
  inputs_.resize(entries_.size());
  traffic_.resize(entries_.size());
  located_.resize(entries_.size());
  for (size_t k = 0; k < cars_.size(); ++k) {  // on the grid: behind the line
    Car& c = cars_[k];
    const SimSnapshot& snap = world_.car(static_cast<CarId>(k)).snapshot();
    c.last_s = AiDriver::traffic_of(*line_, snap, c.driver ? &c.driver->position().segment : nullptr).s;
    c.covered = line_->path.delta(gate_s_, c.last_s);
    c.measured = true;
  }
}

double Race::distance(CarId id) const { return cars_[static_cast<size_t>(id)].covered; }

void Race::relocated(CarId id) {
  const SimSnapshot& s = world_.car(id).snapshot();
  Car& c = cars_.at(static_cast<size_t>(id));
  c.session.relocate(s);
  c.measured = false;  // the jump is not race distance
}

bool Race::clear_behind(CarId id) const {
  // A car put back on the line must not land in front of one arriving at speed: no car on the road within 150 m
  // behind the spot (10 m behind where it stopped) or 20 m ahead of it.
  const double spot = traffic_[static_cast<size_t>(id)].s - 10.0;
  for (CarId j = 0; j < world_.car_count(); ++j) {
    if (j == id) continue;
    const Traffic& o = traffic_[static_cast<size_t>(j)];
    const double ds = line_->path.delta(spot, o.s);
    if (ds > -150.0 && ds < 20.0 && std::fabs(o.lateral) < 15.0) return false;
  }
  return true;
}

void Race::reset_car(CarId id) {
  // Back on the racing line 10 m behind where the driver last was, at rest, pointing along it.
  Car& c = cars_[static_cast<size_t>(id)];
  const double s = c.driver->position().s - 10.0;
  const Vec2 p = line_->path.point(s), t = line_->path.tangent(s);
  const double z = centre_height(centre_, centre_z_, centre_.locate(p).s);
  world_.car(id).reset(SpawnPose{Vec3(p.x(), p.y(), z), std::atan2(t.y(), t.x())});
  c.driver->was_reset();
  ++c.resets;
}

void Race::start_race() {
  // Lap 1 of every car is timed from now (a standing start behind the line); the AI drivers go once they have
  // seen the lights go out: a driver's visual reaction plus its own lag (kStartReaction).
  started_ = true;
  start_time_ = world_.time();
  for (CarId k = 0; k < world_.car_count(); ++k) {
    Car& c = cars_[static_cast<size_t>(k)];
    c.session.start_race(world_.car(k).snapshot(), c.covered);  // a car that jumped may be anywhere past the line
    c.release = world_.time() + (c.driver ? kStartReaction + entries_[static_cast<size_t>(k)].skill.reaction : 0.0);
  }
}

bool Race::step() {
  const int n = world_.car_count();
  if (!spotted_) {  // the grid spots where the cars stand before the first step (a test may have moved one)
    spotted_ = true;
    for (CarId k = 0; k < n; ++k) cars_[static_cast<size_t>(k)].grid_spot = xy(world_.car(k).snapshot().chassis.position);
  }
  // The lights go out at the first step that begins at or after their time: the race starts with that step.
  if (!started_ && lights_.out(world_.time())) start_race();
  const bool racing = started_;
  for (CarId k = 0; k < n; ++k) {  // each car located once a step: for the field's traffic and for its own driver
    const SimSnapshot& s = world_.car(k).snapshot();
    const Car& c = cars_[static_cast<size_t>(k)];
    PathPosition& p = located_[static_cast<size_t>(k)];
    p = line_->path.locate(xy(s.chassis.position), c.driver ? c.driver->locate_hint() : nullptr);
    traffic_[static_cast<size_t>(k)] = AiDriver::traffic_of(p, s);
  }
  // Race distance by integrating the position along the racing line step by step: a lap count read off a timer
  // and a position read off the line disagree for a step at the line (the car counted a lap ahead, or behind).
  for (CarId k = 0; k < n; ++k) {
    Car& c = cars_[static_cast<size_t>(k)];
    const double s = traffic_[static_cast<size_t>(k)].s;
    if (c.measured) c.covered += line_->path.delta(c.last_s, s);
    c.last_s = s;
    c.measured = true;
  }
  for (CarId k = 0; k < n; ++k) {
    Car& c = cars_[static_cast<size_t>(k)];
    others_.clear();
    for (CarId j = 0; j < n; ++j)
      if (j != k) others_.push_back(traffic_[static_cast<size_t>(j)]);
    if (!c.driver) continue;  // a human's inputs come from set_inputs
    if (!racing || world_.time() < c.release) {  // on the grid: held until its driver reacts to the lights
      inputs_[static_cast<size_t>(k)] = grid_hold(entries_[static_cast<size_t>(k)].car, world_.car(k).snapshot());
      continue;
    }
    const PathPosition& here = located_[static_cast<size_t>(k)];
    inputs_[static_cast<size_t>(k)] =
        c.finished ? DriverInputs{} : c.driver->update(world_.car(k).snapshot(), others_, world_.dt(), &here);
    if (c.finished) inputs_[static_cast<size_t>(k)].brake = 0.3;  // slows down after the flag
  }
  world_.step(inputs_);
  const double t = world_.time();
  for (CarId k = 0; k < n; ++k) {
    Car& c = cars_[static_cast<size_t>(k)];
    SimCar& car = world_.car(k);
    const SimSnapshot& s = car.snapshot();
    if (s.status != kStepOk && c.driver) {  // a human car's driver (the app) resets it
      status_ |= s.status;
      incidents_.push_back({k, t, describe_status(s.status, s)});
      reset_car(k);
      continue;
    }
    bool any_on_road = false;
    for (const WheelSnapshot& w : s.wheels) any_on_road = any_on_road || w.on_road;
    c.off = any_on_road ? 0.0 : c.off + world_.dt();
    c.longest_off = std::max(c.longest_off, c.off);
    if (c.driver && c.driver->mode() == AiMode::kWantsReset && clear_behind(k)) reset_car(k);
    if (!racing) {  // before the lights go out: a car that leaves its grid spot jumps the start
      c.grid_motion = std::max(c.grid_motion, (xy(s.chassis.position) - c.grid_spot).norm());
      c.jumped = c.jumped || c.grid_motion > set_.procedure.jump_start_distance;
      continue;
    }
    if (c.finished || over_) continue;
    if (const auto lap = c.session.update(s)) {
      if (static_cast<int>(c.session.timer().laps().size()) >= set_.laps || winner_time_ >= 0.0) {
        c.finished = true;
        c.finish_time = lap->end;
        if (winner_time_ < 0.0) winner_time_ = lap->end;
      }
    }
  }
  if (over_) return false;
  bool all = true;
  for (const Car& c : cars_) all = all && c.finished;
  if (all) {
    over_ = true;
    end_reason_ = "finished";
  } else if (winner_time_ >= 0.0 && t > winner_time_ + set_.procedure.finish_window) {
    over_ = true;
    end_reason_ = "finished (the rest classified where they were " +
                  std::to_string(static_cast<int>(set_.procedure.finish_window)) + " s after the winner)";
  } else if (t > lights_.out_time() + set_.time_limit) {
    over_ = true;
    end_reason_ = "stopped at the time limit of " + std::to_string(static_cast<int>(set_.time_limit)) + " s";
  }
  return !over_;
}

std::vector<RaceStanding> Race::standings() const {
  std::vector<RaceStanding> r;
  for (CarId k = 0; k < world_.car_count(); ++k) {
    const Car& c = cars_[static_cast<size_t>(k)];
    RaceStanding st;
    st.car = k;
    st.name = entries_[static_cast<size_t>(k)].name;
    st.laps = static_cast<int>(c.session.timer().laps().size());
    st.finished = c.finished;
    const double end = c.finished ? c.finish_time : (st.laps > 0 ? c.session.timer().laps().back().end : 0.0);
    st.jump_start = c.jumped;
    st.penalty = c.jumped ? set_.procedure.jump_start_penalty : 0.0;
    st.total_time = (end > 0.0 ? end - start_time() : 0.0) + st.penalty;
    st.best_lap = c.session.timer().best();
    st.distance = distance(k);
    st.resets = c.resets;
    st.longest_off = c.longest_off;
    r.push_back(st);
  }
  // Finished cars by laps, then by time with the penalties (a lapped car takes the flag at its next crossing of
  // the line, which can be before a car on the leader's lap gets there); then the others by laps and distance.
  std::stable_sort(r.begin(), r.end(), [](const RaceStanding& a, const RaceStanding& b) {
    if (a.finished != b.finished) return a.finished;
    if (a.laps != b.laps) return a.laps > b.laps;
    if (a.finished) return a.total_time < b.total_time;
    return a.distance > b.distance;
  });
  for (size_t i = 0; i < r.size(); ++i) {
    r[i].position = static_cast<int>(i) + 1;
    r[i].laps_down = r[0].laps - r[i].laps;
    r[i].gap = r[i].finished && r[0].finished ? r[i].total_time - r[0].total_time : 0.0;
  }
  return r;
}

}  // namespace apex
