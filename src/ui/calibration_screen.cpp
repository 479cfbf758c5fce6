#include "ui/calibration_screen.h"

#include <GL/glew.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "core/error.h"

namespace apex {
namespace {

constexpr int kSteps = 6;                 // centre, left, right, throttle, brake, clutch (input/calibrate.cpp)
constexpr double kHighlightTravel = 4096;  // raw units: the travel calibrate.cpp counts as "moved"

}  // namespace

WindowPrompter::WindowPrompter(Window& window, ImGuiLayer& ui, std::function<std::vector<double>()> read_axes,
                               std::vector<CalibrationDevice> devices)
    : window_(window), ui_(ui), read_axes_(std::move(read_axes)), devices_(std::move(devices)) {}

bool WindowPrompter::confirm(const std::string& instruction, bool optional) {
  enum class Act { kNone, kConfirm, kSkip, kCancel };
  const int step = ++step_;
  for (int frame = 0;; ++frame) {
    if (before_frame) before_frame(instruction, frame);
    Act act = Act::kNone;
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
      ui_.process(e);
      if (e.type == SDL_QUIT) act = Act::kCancel;
      if (e.type == SDL_JOYBUTTONDOWN && act == Act::kNone) act = Act::kConfirm;
      if (e.type == SDL_KEYDOWN && !e.key.repeat) {
        const SDL_Keycode k = e.key.keysym.sym;
        if (k == SDLK_RETURN || k == SDLK_KP_ENTER) act = Act::kConfirm;
        if (k == SDLK_s && optional) act = Act::kSkip;
        if (k == SDLK_ESCAPE) act = Act::kCancel;
      }
    }
    const std::vector<double> axes = read_axes_();
    highlighted_ = -1;
    double most = kHighlightTravel;
    for (size_t a = 0; a < axes.size() && a < rest_.size(); ++a)
      if (std::fabs(axes[a] - rest_[a]) > most) most = std::fabs(axes[a] - rest_[a]), highlighted_ = static_cast<int>(a);

    const int w = window_.width(), h = window_.height();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, w, h);
    glClearColor(0.07f, 0.08f, 0.10f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ui_.begin_frame();
    ImGui::SetNextWindowPos(ImVec2(0.5f * w, 0.5f * h), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(std::min(560.0f, 0.92f * w), 0.0f), ImGuiCond_Always);
    ImGui::Begin("Wheel calibration", nullptr, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoResize |
                                                   ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
    for (const CalibrationDevice& d : devices_) ImGui::Text("%s (%d %s)", d.name.c_str(), d.axes, d.axes == 1 ? "axis" : "axes");
    ImGui::TextDisabled("step %d of %d", step, kSteps);
    ImGui::Separator();
    ImGui::TextWrapped("%s", instruction.c_str());
    ImGui::Spacing();
    for (size_t a = 0, d = 0, first = 0; a < axes.size(); ++a) {
      while (d + 1 < devices_.size() && a >= first + static_cast<size_t>(devices_[d].axes)) first += devices_[d++].axes;
      char label[96];
      if (devices_.size() > 1) {
        std::snprintf(label, sizeof label, "%.24s axis %zu  %+6.0f", devices_[d].name.c_str(), a - first, axes[a]);
      } else {
        std::snprintf(label, sizeof label, "axis %zu  %+6.0f", a, axes[a]);
      }
      const bool hi = static_cast<int>(a) == highlighted_;
      if (hi) ImGui::PushStyleColor(ImGuiCol_PlotHistogram, IM_COL32(255, 140, 30, 255));
      ImGui::ProgressBar(static_cast<float>(std::clamp((axes[a] + 32768.0) / 65535.0, 0.0, 1.0)), ImVec2(-1, 0), label);
      if (hi) ImGui::PopStyleColor();
    }
    ImGui::Spacing();
    if (ImGui::Button("Confirm", ImVec2(120, 0))) act = Act::kConfirm;
    if (optional) {
      ImGui::SameLine();
      if (ImGui::Button("Skip", ImVec2(120, 0))) act = Act::kSkip;
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(120, 0))) act = Act::kCancel;
    ImGui::TextDisabled("A button on the wheel or Enter confirms%s; Esc cancels.", optional ? ", S skips" : "");
    ImGui::End();
    ui_.end_frame();
    if (after_draw) after_draw(instruction, frame);
    window_.swap();
    if (act == Act::kCancel) throw InputError(Error{"", 0, "calibrate", "calibration cancelled"});
    if (act != Act::kNone) {
      if (step == 1) rest_ = read_axes_();  // the centred rest: what the bars' highlight measures from
      return act == Act::kConfirm;
    }
    SDL_Delay(4);  // without vsync (offscreen) the panel need not spin a core
  }
}

}  // namespace apex
