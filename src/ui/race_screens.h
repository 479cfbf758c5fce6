// The race's screens over the driving view (apex drive --opponents): the start lights (five red lights, drawn
// with ImGui's draw list like the gauges), the JUMP START banner with its penalty, the chequered flag, and the
// results screen at the end (an ImGui table; the driver keeps driving or quits). Drawn from plain values that
// app/drive_race.cpp fills from the Race.
#pragma once
#include <string>
#include <vector>

#include "sim/race.h"

namespace apex {

/// What the race's overlays show this frame.
struct RaceView {
  bool lights = false;     ///< the gantry is shown (before the start and a moment after the lights go out)
  int lights_lit = 0;      ///< red lights on, 0 to 5 (0 with `lights`: they are out, the race is on)
  bool jump_start = false; ///< the driver jumped the start: the banner shows
  double penalty = 0.0;    ///< [s] the penalty the banner names
  bool chequered = false;  ///< the chequered flag is out (the leader has finished)
  bool finished = false;   ///< the driver has taken the flag (the flag shows with FINISHED and the position)
  int position = 0;        ///< the driver's position
};

/// One row of the results table, as text.
struct ResultRow {
  std::string position;  ///< "1", ... ("DNF" rows keep their order's number)
  std::string name;
  std::string time;      ///< the winner's total "m:ss.mmm", the others' gap "+12.345" or "+1 lap", "DNF", "racing"
  std::string laps;
  std::string best;      ///< the best valid lap "m:ss.mmm", or "-"
  std::string penalty;   ///< "+10 s jump start", or ""
  bool you = false;      ///< the driver's own row (highlighted)
};

/// The results table's rows from the standings in order (Race::standings): `over` says whether the race is over
/// (a car not finished then is DNF; before, it is still racing); `me` is the driver's car.
std::vector<ResultRow> result_rows(const std::vector<RaceStanding>& standings, bool over, CarId me);

/// The start lights at the top centre of a w x h display, below the mirror: five lamps in a dark gantry, red when
/// lit; nothing when !view.lights.
void draw_start_lights(const RaceView& view, float w, float h);
/// JUMP START (red, with the penalty) and the chequered flag (a black-and-white chequer, FINISHED and the position
/// once the driver has crossed the line) at the top centre.
void draw_race_banners(const RaceView& view, float w, float h);

/// What the driver chose on the results screen.
enum class ResultsChoice { kNone, kKeepDriving, kQuit };
/// The results screen: a window centred on the display with the table (position, driver, time or gap, laps,
/// best lap, penalty) and two buttons. `title` heads it ("Results" or "Provisional results").
ResultsChoice draw_results(const std::string& title, const std::vector<ResultRow>& rows, float w, float h);

}  // namespace apex
