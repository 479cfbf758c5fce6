// The lap panel of the HUD (ui/hud.h): what a car's LapSession says, drawn as rows of text at the top left.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "ui/hud.h"

namespace apex {
namespace {

// Colours: the standard timing screen's (F1 and its games): green gained or a personal best, red lost, yellow a
// slower sector, purple the best lap.
constexpr ImU32 kWhite = IM_COL32(255, 255, 255, 255), kGrey = IM_COL32(210, 210, 210, 255);
constexpr ImU32 kDim = IM_COL32(130, 130, 130, 255), kPurple = IM_COL32(170, 90, 255, 255);
constexpr ImU32 kGreen = IM_COL32(40, 230, 80, 255), kRed = IM_COL32(255, 60, 50, 255);
constexpr ImU32 kYellow = IM_COL32(255, 210, 60, 255);

// A row of text pieces, each in its own colour, at `scale` of the panel's text size.
struct Row {
  std::vector<std::pair<std::string, ImU32>> parts;
  float scale = 1.0f;
  Row(std::string text, ImU32 c) { parts.emplace_back(std::move(text), c); }
  Row() = default;
};

ImU32 split_colour(SplitMark m) {
  switch (m) {
    case SplitMark::kPersonalBest: return kGreen;
    case SplitMark::kSlower: return kYellow;
    case SplitMark::kNotCounted:
    case SplitMark::kPending: break;
  }
  return kDim;
}

std::string seconds_text(double t) {
  if (t < 0.0) return "--.---";
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", t);
  return b;
}

}  // namespace

std::string format_lap_time(double t) {
  if (!(t >= 0.0)) return "-:--.---";
  const long ms = std::lround(t * 1000.0);
  char b[32];
  std::snprintf(b, sizeof b, "%ld:%02ld.%03ld", ms / 60000, (ms / 1000) % 60, ms % 1000);
  return b;
}

std::string format_delta(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "%+.3f", std::fabs(t) < 0.0005 ? 0.0 : t);
  return b;
}

std::string lap_row_text(const HudInfo& info) {
  if (info.lap > 0)
    return (info.point_to_point ? "RUN " : "LAP ") + std::to_string(info.lap) + "  " + format_lap_time(info.lap_time) +
           (info.lap_valid ? "" : "  INVALID");
  if (info.race_cars > 0) return "ON THE GRID";  // a race: before the lights
  if (info.point_to_point) return info.last_lap >= 0.0 ? "FINISHED" : "TO THE START";
  return "OUT LAP";
}

void fill_lap_info(const LapSession& session, double t, HudInfo& hi) {
  const LapTimer& timer = session.timer();
  hi.lap_timing = true;
  hi.lap = timer.lap_number();
  hi.point_to_point = timer.point_to_point();
  hi.lap_time = timer.current(t);
  hi.last_lap = timer.last().value_or(-1.0);
  hi.last_valid = timer.laps().empty() || timer.laps().back().valid;
  hi.best_lap = timer.best().value_or(-1.0);
  hi.lap_valid = !timer.timing() || timer.current_valid();
  hi.lap_invalid = lap_invalid_name(timer.current_invalid());
  hi.has_delta = session.delta().has_value();
  hi.delta = session.delta().value_or(0.0);
  hi.sectors = timer.sector_count() > 1 ? session.splits(t) : std::vector<SectorSplit>{};
}

void draw_lap_times(const HudInfo& info, float w, float h) {
  if (!info.lap_timing) return;
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  ImFont* font = ImGui::GetFont();
  const float size = std::clamp(0.045f * h, 14.0f, 40.0f), pad = 0.4f * size;
  std::vector<Row> rows;
  if (info.race_cars > 0) {
    char b[64];
    std::snprintf(b, sizeof b, "P%d/%d  LAP %d/%d%s", info.race_position, info.race_cars,
                  std::min(std::max(info.lap, 1), info.race_laps), info.race_laps, info.race_over ? "  FLAG" : "");
    rows.emplace_back(b, kYellow);
  }
  rows.emplace_back(lap_row_text(info), info.lap > 0 && !info.lap_valid ? kRed : kWhite);
  if (info.has_delta) rows.emplace_back("DELTA " + format_delta(info.delta), info.delta > 0.0 ? kRed : kGreen);
  if (info.sectors.size() > 1) {
    // Smaller, so that three sectors fit beside the mirror (it starts at 0.35 of the width) on a 16:9 display.
    Row r;
    r.scale = 0.8f;
    for (size_t i = 0; i < info.sectors.size(); ++i)
      r.parts.emplace_back((i ? " S" : "S") + std::to_string(i + 1) + " " + seconds_text(info.sectors[i].time),
                           split_colour(info.sectors[i].mark));
    rows.push_back(r);
  }
  rows.emplace_back("LAST " + format_lap_time(info.last_lap) + (info.last_valid ? "" : "  INVALID"),
                    info.last_valid ? kGrey : kRed);
  rows.emplace_back("BEST " + format_lap_time(info.best_lap), kPurple);
  if (info.race_cars > 0) {
    auto gap = [](const char* what, double g, char sign) {  // g < 0: no car there
      char t[32];
      if (g < 0.0) std::snprintf(t, sizeof t, "%s  -", what);
      else std::snprintf(t, sizeof t, "%s %c%.1f s", what, sign, g);
      return std::string(t);
    };
    rows.emplace_back(gap("AHEAD", info.gap_ahead, '+'), IM_COL32(255, 120, 120, 255));
    rows.emplace_back(gap("BEHIND", info.gap_behind, '-'), IM_COL32(120, 220, 120, 255));
  }
  float tw = 0.0f;
  for (const Row& r : rows) {
    float x = 0.0f;
    for (const auto& [text, c] : r.parts) x += font->CalcTextSizeA(size * r.scale, 1e9f, 0.0f, text.c_str()).x;
    tw = std::max(tw, x);
  }
  const ImVec2 p0(std::max(6.0f, 0.01f * w), std::max(6.0f, 0.02f * h));
  const float n = static_cast<float>(rows.size());
  dl->AddRectFilled(p0, ImVec2(p0.x + tw + 2 * pad, p0.y + n * size + 2 * pad), IM_COL32(10, 10, 14, 190), 6.0f);
  for (size_t i = 0; i < rows.size(); ++i) {
    float x = p0.x + pad;
    const float ts = size * rows[i].scale;
    const float y = p0.y + pad + static_cast<float>(i) * size + 0.5f * (size - ts);  // centred in the row
    for (const auto& [text, c] : rows[i].parts) {
      dl->AddText(font, ts, ImVec2(x, y), c, text.c_str());
      x += font->CalcTextSizeA(ts, 1e9f, 0.0f, text.c_str()).x;
    }
  }
}

}  // namespace apex
