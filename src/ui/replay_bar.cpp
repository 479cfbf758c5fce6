#include "ui/replay_bar.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace apex {

std::string format_replay_time(double t) {
  char b[32];
  const double s = std::max(t, 0.0);
  std::snprintf(b, sizeof b, "%d:%04.1f", static_cast<int>(s / 60.0), std::fmod(s, 60.0));
  return b;
}

std::string format_replay_speed(double speed) {
  char b[16];
  if (speed < 1.0) std::snprintf(b, sizeof b, "1/%dx", static_cast<int>(std::lround(1.0 / speed)));
  else std::snprintf(b, sizeof b, "%dx", static_cast<int>(std::lround(speed)));
  return b;
}

std::string format_replay_lap(int lap, int laps, int race_laps) {
  if (lap <= 0) return "out-lap";
  if (race_laps > 0 && lap > race_laps) return "in-lap";
  return "lap " + std::to_string(lap) + "/" + std::to_string(race_laps > 0 ? race_laps : laps);
}

void draw_replay_bar(const ReplayBarInfo& info, float w, float h) {
  // Top left, where the lap panel is when driving (a replay has none): clear of the mirror (top centre), the
  // gauges (bottom right) and the info line (bottom left).
  (void)h;
  const float bw = std::min(std::max(0.35f * w - 16.0f, 160.0f), 380.0f);  // the mirror starts at 0.35 w
  ImGui::SetNextWindowPos(ImVec2(8.0f, 8.0f), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(bw, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.55f);
  ImGui::Begin("replay", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs |
                                      ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing);
  const std::string state = info.at_end ? "END" : info.paused ? "PAUSED" : format_replay_speed(info.speed);
  ImGui::Text("REPLAY %s / %s", format_replay_time(info.time).c_str(), format_replay_time(info.end).c_str());
  const double span = info.end - info.start;
  const float frac = span > 0.0 ? static_cast<float>((info.time - info.start) / span) : 1.0f;
  ImGui::PushStyleColor(ImGuiCol_PlotHistogram, ImVec4(0.95f, 0.25f, 0.2f, 1.0f));
  ImGui::ProgressBar(std::min(std::max(frac, 0.0f), 1.0f), ImVec2(-1.0f, 5.0f), "");
  ImGui::PopStyleColor();
  ImGui::Text("%s  %s", state.c_str(), format_replay_lap(info.lap, info.laps, info.race_laps).c_str());
  ImGui::Text("car %d/%d %s", info.car_index + 1, info.cars, info.car.c_str());
  ImGui::TextDisabled("%s camera", info.camera.c_str());
  ImGui::End();
}

}  // namespace apex
