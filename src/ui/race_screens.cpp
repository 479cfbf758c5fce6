#include "ui/race_screens.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ui/hud.h"

namespace apex {
namespace {

constexpr ImU32 kLampRed = IM_COL32(235, 20, 20, 255), kLampOff = IM_COL32(45, 45, 48, 255);
constexpr ImU32 kGantry = IM_COL32(12, 12, 14, 230), kBannerRed = IM_COL32(255, 50, 40, 255);
constexpr ImU32 kWhite = IM_COL32(255, 255, 255, 255), kBlack = IM_COL32(0, 0, 0, 255);

// Text centred on x at y, in a dark box, at size `size`.
void boxed_text(ImDrawList* dl, const std::string& text, float cx, float y, float size, ImU32 colour) {
  ImFont* font = ImGui::GetFont();
  const ImVec2 ts = font->CalcTextSizeA(size, 1e9f, 0.0f, text.c_str());
  const float pad = 0.35f * size;
  dl->AddRectFilled(ImVec2(cx - 0.5f * ts.x - pad, y - pad), ImVec2(cx + 0.5f * ts.x + pad, y + ts.y + pad), kGantry,
                    0.3f * size);
  dl->AddText(font, size, ImVec2(cx - 0.5f * ts.x, y), colour, text.c_str());
}

// The top of the race's overlays: below the rear-view mirror (6 px from the top, 0.1 of the width high: hud.cpp).
float overlay_top(float w, float h) { return std::max(6.0f + 0.1f * w + 14.0f, 0.24f * h); }

}  // namespace

std::vector<ResultRow> result_rows(const std::vector<RaceStanding>& st, bool over, CarId me) {
  std::vector<ResultRow> rows;
  char b[64];
  for (const RaceStanding& s : st) {
    ResultRow r;
    r.position = std::to_string(s.position);
    r.name = s.name;
    if (!s.finished) {
      r.time = over ? "DNF" : "racing";
    } else if (s.position == 1) {
      r.time = format_lap_time(s.total_time);
    } else if (s.laps_down > 0) {
      std::snprintf(b, sizeof b, "+%d lap%s", s.laps_down, s.laps_down == 1 ? "" : "s");
      r.time = b;
    } else {
      std::snprintf(b, sizeof b, "+%.3f", s.gap);
      r.time = b;
    }
    r.laps = std::to_string(s.laps);
    r.best = s.best_lap ? format_lap_time(*s.best_lap) : "-";
    if (s.jump_start) {
      std::snprintf(b, sizeof b, "+%.0f s jump start", s.penalty);
      r.penalty = b;
    }
    r.you = s.car == me;
    rows.push_back(r);
  }
  return rows;
}

void draw_start_lights(const RaceView& v, float w, float h) {
  if (!v.lights) return;
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  // Five lamps in a row, each in its own dark column as on a starting gantry, centred below the mirror.
  const float r = std::clamp(0.035f * h, 8.0f, 40.0f), gap = 0.9f * r;
  const float width = StartLights::kLights * 2.0f * r + (StartLights::kLights - 1) * gap;
  const float x0 = 0.5f * w - 0.5f * width, y = overlay_top(w, h) + r;
  dl->AddRectFilled(ImVec2(x0 - 0.6f * r, y - 1.6f * r), ImVec2(x0 + width + 0.6f * r, y + 1.6f * r), kGantry, 0.4f * r);
  for (int k = 0; k < StartLights::kLights; ++k) {
    const ImVec2 c(x0 + r + static_cast<float>(k) * (2.0f * r + gap), y);
    dl->AddCircleFilled(c, r, k < v.lights_lit ? kLampRed : kLampOff, 32);
    dl->AddCircle(c, r, IM_COL32(90, 90, 90, 255), 32, 1.5f);
  }
}

void draw_race_banners(const RaceView& v, float w, float h) {
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const float size = std::clamp(0.06f * h, 16.0f, 56.0f);
  float y = overlay_top(w, h) + (v.lights ? 3.6f * std::clamp(0.035f * h, 8.0f, 40.0f) : 0.0f);
  if (v.jump_start) {
    char b[64];
    std::snprintf(b, sizeof b, "JUMP START  +%.0f s", v.penalty);
    boxed_text(dl, b, 0.5f * w, y, size, kBannerRed);
    y += 1.8f * size;
  }
  if (!v.chequered) return;
  // The chequered flag: 8 x 5 squares, the top-left one black.
  const float sq = 0.45f * size, fw = 8 * sq, fh = 5 * sq, x0 = 0.5f * w - 0.5f * fw;
  dl->AddRectFilled(ImVec2(x0 - 3, y - 3), ImVec2(x0 + fw + 3, y + fh + 3), IM_COL32(90, 90, 90, 255));
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 8; ++i) {
      const ImVec2 a(x0 + static_cast<float>(i) * sq, y + static_cast<float>(j) * sq);
      dl->AddRectFilled(a, ImVec2(a.x + sq, a.y + sq), (i + j) % 2 == 0 ? kBlack : kWhite);
    }
  y += fh + 0.6f * size;
  if (v.finished) {
    boxed_text(dl, "FINISHED  P" + std::to_string(v.position), 0.5f * w, y, size, kWhite);
  } else {
    boxed_text(dl, "FINAL LAP", 0.5f * w, y, 0.8f * size, kWhite);
  }
}

ResultsChoice draw_results(const std::string& title, const std::vector<ResultRow>& rows, float w, float h) {
  ResultsChoice choice = ResultsChoice::kNone;
  ImGui::SetNextWindowPos(ImVec2(0.5f * w, 0.55f * h), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.92f);
  ImGui::Begin(title.c_str(), nullptr,
               ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
  constexpr ImGuiTableFlags kFlags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit;
  if (ImGui::BeginTable("results", 6, kFlags)) {
    for (const char* c : {"Pos", "Driver", "Time", "Laps", "Best lap", "Penalty"}) ImGui::TableSetupColumn(c);
    ImGui::TableHeadersRow();
    for (const ResultRow& r : rows) {
      ImGui::TableNextRow();
      const ImVec4 colour = r.you ? ImVec4(1.0f, 0.82f, 0.24f, 1.0f) : ImVec4(0.92f, 0.92f, 0.92f, 1.0f);
      const std::string* cells[] = {&r.position, &r.name, &r.time, &r.laps, &r.best, &r.penalty};
      for (int c = 0; c < 6; ++c) {
        ImGui::TableSetColumnIndex(c);
        if (c == 5 && !r.penalty.empty()) ImGui::TextColored(ImVec4(1.0f, 0.3f, 0.25f, 1.0f), "%s", cells[c]->c_str());
        else ImGui::TextColored(colour, "%s", cells[c]->c_str());
      }
    }
    ImGui::EndTable();
  }
  if (ImGui::Button("Keep driving", ImVec2(140, 0))) choice = ResultsChoice::kKeepDriving;
  ImGui::SameLine();
  if (ImGui::Button("Quit", ImVec2(140, 0))) choice = ResultsChoice::kQuit;
  ImGui::End();
  return choice;
}

}  // namespace apex
