#include "app/drive_race.h"

#include <algorithm>
#include <cstdio>

#include "core/error.h"
#include "io/racing_line_file.h"
#include "ui/hud.h"
#include "ui/race_screens.h"

namespace apex {

std::unique_ptr<Race> make_drive_race(const CarParams& car, const std::vector<FieldCar>& opponent_cars, int opponents,
                                      int laps, const SessionOptions& session, const std::string& track_file,
                                      LoadedTrack& track, std::shared_ptr<const GroundMesh> ground,
                                      const SimSettings& settings) {
  std::vector<FieldCar> cars;
  double margin = racing_line_margin(car);  // the racing line keeps the widest car's margin from the edges
  for (int k = 0; k < opponents; ++k) {
    cars.push_back(opponent_cars.empty() ? FieldCar{car, "ai"} : opponent_cars[k % opponent_cars.size()]);
    margin = std::max(margin, racing_line_margin(cars.back().car));
  }
  std::vector<RaceEntry> field = make_field(cars, 1, GridOrder::kFastestFirst);
  field.push_back(RaceEntry{"you", car, AiSkill{}, true});
  auto line = std::make_shared<const RacingLine>(cached_racing_line(track_file, track_corridor(track.track), margin));
  const RulesBook rules = session.book();
  RaceSettings rs;
  rs.laps = laps;
  rs.rules = rules.of(session.type(SessionType::kRace));
  rs.procedure = rules.race_procedure;
  rs.seed = 1;  // the field's
  return std::make_unique<Race>(std::move(ground), std::move(track.index), track.track, line, settings, field, rs);
}

bool time_trial_spawn(Track& track) {
  if (!track.has_start_finish || !track.ground.path_closed || track.ground.path.size() < 3) return false;
  const SpawnPose pose = flying_start_pose(track, track.start_finish);
  track.ground.spawn_position = pose.position;
  track.ground.spawn_heading = pose.heading;
  track.ground.spawn_at_height = false;
  return true;
}

bool DriveRaceScreens::frame(const Race& race, CarId me, float w, float h, LapRecorder* db,
                             const std::vector<int>& car_of) {
  const double t = race.race_time();
  const std::vector<RaceStanding> st = race.standings();
  RaceView v;
  // The gantry from the first light until a second and a half after they went out.
  v.lights = race.lights().lit(race.time()) > 0 || (race.started() && t < 1.5);
  v.lights_lit = race.lights().lit(race.time());
  v.jump_start = race.jumped_start(me) && t < 10.0;
  for (const RaceStanding& s : st)
    if (s.car == me) v.penalty = s.penalty, v.position = s.position;
  v.chequered = race.chequered();
  v.finished = race.finished(me);
  const bool results = !results_closed_ && (race.over() || v.finished);
  draw_start_lights(v, w, h);
  if (!results) draw_race_banners(v, w, h);  // the results screen takes their place
  if (race.started() && !said_out_) {
    said_out_ = true;
    std::printf("apex drive: lights out at %.3f s\n", race.lights().out_time());
  }
  if (race.jumped_start(me) && !said_jump_) {
    said_jump_ = true;
    std::printf("apex drive: JUMP START: you left the grid before the lights went out: +%.0f s\n", v.penalty);
  }
  if (v.chequered && !said_flag_) {
    said_flag_ = true;
    std::printf("apex drive: chequered flag: %s wins\n", st.front().name.c_str());
  }
  if (v.finished && !said_finish_) {
    said_finish_ = true;
    std::printf("apex drive: you finished P%d\n", v.position);
  }
  if (race.over() && !said_over_) {
    said_over_ = true;
    std::printf("apex drive: %s\n", race.end_reason().c_str());
    for (const ResultRow& r : result_rows(st, true, me))
      std::printf("P%s %s %s %s %s%s%s\n", r.position.c_str(), r.name.c_str(), r.time.c_str(), r.laps.c_str(),
                  r.best.c_str(), r.penalty.empty() ? "" : " ", r.penalty.c_str());
    std::fflush(stdout);
    if (db) db->results(car_of, st);
  }
  if (!results) return false;
  const ResultsChoice c =
      draw_results(race.over() ? "Results" : "Provisional results", result_rows(st, race.over(), me), w, h);
  if (c == ResultsChoice::kKeepDriving) results_closed_ = true;
  return c == ResultsChoice::kQuit;
}

}  // namespace apex
