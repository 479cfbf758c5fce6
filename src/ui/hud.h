// The HUD drawn with Dear ImGui over the rendered frame: speedometer and tachometer gauges (redline marked), gear,
// km/h or mph; the rear-view mirror; and the F1 telemetry overlay: per-wheel load bars, slips, friction-circle use, a g-g diagram,
// force-feedback torque and clipping, physics rate and step cost.
#pragma once
#include <string>
#include <vector>

#include "sim/lap_session.h"
#include "sim/simulation.h"

namespace apex {

struct HudInfo {
  bool mph = false;
  double ffb_torque = 0.0;       ///< [N m] at the device
  double ffb_clipping = 0.0;     ///< [-] fraction of outputs the limiter bent
  double physics_hz = 0.0;       ///< [Hz]
  double step_us = 0.0;          ///< [us] mean cost of one physics step
  // Lap timing, when the track has a start/finish gate:
  bool lap_timing = false;       ///< a gate exists (the panel shows)
  int lap = 0;                   ///< the lap under way, 0 before the first crossing (out-lap)
  bool point_to_point = false;   ///< runs from a start line to a finish line (a hill climb): RUN, not LAP
  double lap_time = 0.0;         ///< [s] into the lap under way
  double last_lap = -1.0;        ///< [s] the last completed lap; < 0: none yet
  double best_lap = -1.0;        ///< [s] the best valid lap
  bool lap_valid = true;         ///< the lap under way still counts (drawn red with INVALID when not)
  std::string lap_invalid;       ///< why not ("track limits", "wall contact")
  bool last_valid = true;        ///< the last completed lap counted
  bool has_delta = false;        ///< a best lap to compare with exists and a lap is under way
  double delta = 0.0;            ///< [s] to the best lap at the same lap distance: positive slower (red), negative
                                 ///< faster (green)
  std::vector<SectorSplit> sectors;  ///< one per sector (a row when there are two or more): green personal best,
                                     ///< yellow slower, grey of an invalid lap or not reached
  // A race (apex drive --opponents), when race_cars > 0:
  int race_cars = 0;
  int race_position = 0;         ///< 1 = leading
  int race_laps = 0;             ///< the race distance
  double gap_ahead = -1.0;       ///< [s] to the car ahead; < 0: none (leading)
  double gap_behind = -1.0;      ///< [s] to the car behind; < 0: none (last)
  bool race_over = false;        ///< the leader has taken the flag
};

/// "m:ss.mmm" for a lap time [s] (or "-:--.---" for a negative one: none).
std::string format_lap_time(double seconds);
/// The lap panel's row for the lap under way: "LAP 3  1:01.200" ("RUN 1  ..." point to point; "  INVALID" added
/// once it no longer counts), or, with none under way, "ON THE GRID" (a race), "OUT LAP", and point to point
/// "TO THE START" before the first run and "FINISHED" after one.
std::string lap_row_text(const HudInfo& info);
/// "+0.123" / "-0.456" for a delta [s].
std::string format_delta(double seconds);
/// The lap fields of the HUD from a car's session at time t [s] (ui/lap_panel.cpp).
void fill_lap_info(const LapSession& session, double t, HudInfo& info);
/// The lap panel at the top left of a w x h display: the lap under way and its running time (red, INVALID, once it
/// no longer counts), the delta to the best lap, the sector splits, the last and best; in a race also the position,
/// the lap of the race distance and the gaps to the cars ahead and behind (ui/lap_panel.cpp).
void draw_lap_times(const HudInfo& info, float w, float h);

/// Speedometer and tachometer in the lower right corner of a w x h display.
void draw_gauges(const SimSnapshot& s, const CarParams& car, const HudInfo& info, float w, float h);
/// The rear-view mirror at the top centre of a w x h display, `width_fraction` of its width, 3:1: the GL texture
/// `texture` (Renderer::mirror_texture, already reversed left to right as a mirror shows it).
void draw_mirror(unsigned texture, float width_fraction, float w, float h);
/// The telemetry overlay window (F1).
void draw_telemetry_overlay(const SimSnapshot& s, const CarParams& car, const HudInfo& info);

}  // namespace apex
