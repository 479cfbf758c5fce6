// apex drive's race weekend sessions (app/cmd_drive.cpp): the race against the AI field (the driver at the back of
// the grid, the rules file's start and finish), drawn each frame with its start lights, JUMP START, the chequered
// flag and the results screen, its events printed; and the time trial's flying start.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "app/lap_recorder.h"
#include "app/session_options.h"
#include "assets/track_loader.h"
#include "sim/race.h"

namespace apex {

/// The race of `opponents` AI cars (make_field, seed 1) and the driver ("you", a human car, last on the grid:
/// CarId `opponents`) over `laps`, with the rules file's track limits (--session, default race) and its start and
/// finish. The opponents drive the `opponent_cars` in turn (each named after its file's stem), or `car` as "ai"
/// when there are none. `track.index` is moved into the race.
std::unique_ptr<Race> make_drive_race(const CarParams& car, const std::vector<FieldCar>& opponent_cars, int opponents,
                                      int laps, const SessionOptions& session, const std::string& track_file,
                                      LoadedTrack& track, std::shared_ptr<const GroundMesh> ground,
                                      const SimSettings& settings);

/// A time trial starts flying: the car is put 20 m past the start/finish gate on the centreline, so the out lap
/// (timed by nothing) is nearly a whole lap and lap 1 begins as the car crosses the line at speed. Only where the
/// track has a gate and a closed centreline and neither --spawn nor --area placed the car; returns whether it moved.
bool time_trial_spawn(Track& track);

/// The race's overlays and results screen, frame by frame, and its events on stdout ("apex drive: lights out",
/// "JUMP START", the flag, the driver's finish, the results as `P1 NAME TIME ...` lines).
class DriveRaceScreens {
 public:
  /// After the HUD, inside the frame's ImGui frame. Returns true when the driver chose Quit on the results. When
  /// the race is over its classification goes into the lap database (`db`, car id k's file the handle
  /// `car_of[k]`; null: none).
  bool frame(const Race& race, CarId me, float w, float h, LapRecorder* db = nullptr,
             const std::vector<int>& car_of = {});

 private:
  bool results_closed_ = false;
  bool said_out_ = false, said_jump_ = false, said_flag_ = false, said_finish_ = false, said_over_ = false;
};

}  // namespace apex
