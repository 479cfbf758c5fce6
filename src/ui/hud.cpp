#include "ui/hud.h"

#include <imgui.h>

#include <algorithm>
#include <vector>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "core/units.h"

namespace apex {
namespace {

constexpr float kStart = 0.75f * 3.14159265f, kSweep = 1.5f * 3.14159265f;  // gauge arc: 135 deg to 405 deg

ImVec2 on_arc(ImVec2 c, float r, float f) {
  const float a = kStart + kSweep * f;
  return ImVec2(c.x + r * std::cos(a), c.y + r * std::sin(a));
}

// A round gauge: dial, ticks every `major` with labels, a red arc from `red` up, the needle at `value`.
void gauge(ImDrawList* dl, ImVec2 c, float r, double value, double max, double major, double red, const char* unit,
           double label_scale) {
  dl->AddCircleFilled(c, r, IM_COL32(10, 10, 14, 190), 48);
  dl->AddCircle(c, r, IM_COL32(230, 230, 230, 255), 48, 2.0f);
  if (red < max) {
    for (int i = 0; i < 24; ++i) {
      const float f0 = static_cast<float>(red / max + (1.0 - red / max) * i / 24.0);
      const float f1 = static_cast<float>(red / max + (1.0 - red / max) * (i + 1) / 24.0);
      dl->AddLine(on_arc(c, r * 0.86f, f0), on_arc(c, r * 0.86f, f1), IM_COL32(230, 40, 30, 255), 5.0f);
    }
  }
  for (double v = 0.0; v <= max + 1e-9; v += major) {
    const float f = static_cast<float>(v / max);
    dl->AddLine(on_arc(c, r * 0.78f, f), on_arc(c, r * 0.95f, f), IM_COL32(240, 240, 240, 255), 2.0f);
    char b[16];
    std::snprintf(b, sizeof b, "%.0f", v * label_scale);
    const ImVec2 p = on_arc(c, r * 0.64f, f), ts = ImGui::CalcTextSize(b);
    dl->AddText(ImVec2(p.x - 0.5f * ts.x, p.y - 0.5f * ts.y), IM_COL32(240, 240, 240, 255), b);
  }
  const float f = static_cast<float>(std::clamp(value / max, 0.0, 1.0));
  dl->AddLine(c, on_arc(c, r * 0.9f, f), IM_COL32(255, 120, 20, 255), 3.5f);
  dl->AddCircleFilled(c, r * 0.07f, IM_COL32(255, 120, 20, 255));
  const ImVec2 ts = ImGui::CalcTextSize(unit);
  dl->AddText(ImVec2(c.x - 0.5f * ts.x, c.y + r * 0.45f), IM_COL32(200, 200, 200, 255), unit);
}

}  // namespace

void draw_gauges(const SimSnapshot& s, const CarParams& car, const HudInfo& info, float w, float h) {
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const float r = std::clamp(0.13f * h, 45.0f, 150.0f);
  const ImVec2 tacho(w - 3.3f * r, h - 1.15f * r), speedo(w - 1.15f * r, h - 1.15f * r);
  const double redline = units::rad_per_s_to_rpm(car.engine.redline_speed);
  const double rpm_max = std::ceil((redline + 1000.0) / 1000.0) * 1000.0;
  gauge(dl, tacho, r, units::rad_per_s_to_rpm(s.engine_speed), rpm_max, 1000.0, redline, "x1000 rpm", 0.001);
  const double v = info.mph ? s.speed * 3.6 / 1.609344 : units::m_per_s_to_kmh(s.speed);
  gauge(dl, speedo, r, v, info.mph ? 200.0 : 320.0, info.mph ? 20.0 : 40.0, 1e9, info.mph ? "mph" : "km/h", 1.0);
  char g[8];
  std::snprintf(g, sizeof g, "%s", s.gear < 0 ? "R" : s.gear == 0 ? "N" : std::to_string(s.gear).c_str());
  ImFont* font = ImGui::GetFont();
  const float size = r * 0.55f;
  const ImVec2 gs = font->CalcTextSizeA(size, 1e9f, 0.0f, g);
  dl->AddText(font, size, ImVec2(tacho.x - 0.5f * gs.x, tacho.y - 0.5f * gs.y - r * 0.05f), IM_COL32(255, 255, 255, 255), g);
  char sp[16];
  std::snprintf(sp, sizeof sp, "%.0f", v);
  const ImVec2 ss = font->CalcTextSizeA(size * 0.8f, 1e9f, 0.0f, sp);
  dl->AddText(font, size * 0.8f, ImVec2(speedo.x - 0.5f * ss.x, speedo.y - 0.5f * ss.y - r * 0.05f),
              IM_COL32(255, 255, 255, 255), sp);
}

void draw_mirror(unsigned texture, float width_fraction, float w, float h) {
  if (!texture) return;
  ImDrawList* dl = ImGui::GetBackgroundDrawList();  // under the windows (overlay, pause menu)
  const float mw = width_fraction * w, mh = mw / 3.0f;
  const ImVec2 p0(0.5f * (w - mw), std::max(6.0f, 0.02f * h)), p1(p0.x + mw, p0.y + mh);
  dl->AddRectFilled(ImVec2(p0.x - 4, p0.y - 4), ImVec2(p1.x + 4, p1.y + 4), IM_COL32(12, 12, 14, 255), 8.0f);
  // GL textures start at the bottom row, so v runs 1 -> 0 down the screen.
  dl->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(texture)), p0, p1, ImVec2(0, 1), ImVec2(1, 0));
  dl->AddRect(ImVec2(p0.x - 1, p0.y - 1), ImVec2(p1.x + 1, p1.y + 1), IM_COL32(70, 70, 76, 255), 4.0f, 0, 2.0f);
}

void draw_telemetry_overlay(const SimSnapshot& s, const CarParams& car, const HudInfo& info) {
  // At the top right, clear of the lap panel (top left, drawn over windows), the mirror (top centre) and the
  // gauges (bottom right) on a 16:9 display; placed where it appears each time F1 shows it (it can be dragged).
  ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x - 8.0f, 8.0f), ImGuiCond_Appearing, ImVec2(1.0f, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.6f);
  ImGui::Begin("telemetry (F1)", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoFocusOnAppearing);
  static const char* kName[kNumWheels] = {"FL", "FR", "RL", "RR"};
  const double static_load = 0.25 * car.chassis.total_mass * units::kStandardGravity;
  for (int i = 0; i < kNumWheels; ++i) {
    const WheelSnapshot& w = s.wheels[i];
    char label[64];
    std::snprintf(label, sizeof label, "%s %5.0f N", kName[i], w.fz);
    ImGui::ProgressBar(static_cast<float>(std::clamp(w.fz / (2.0 * static_load), 0.0, 1.0)), ImVec2(160, 0), label);
    ImGui::SameLine();
    // Friction-circle use: resultant tire force over the load (the tire's grip at its peak is about mu Fz).
    const double use = w.fz > 1.0 ? std::hypot(w.force.fx, w.force.fy) / w.fz : 0.0;
    ImGui::Text("slip %+5.2f  %+5.1f deg  circle %3.0f %%", w.slip_ratio, units::rad_to_deg(w.slip_angle), 100.0 * use);
  }
  // g-g diagram: lateral (x) and longitudinal (y) acceleration, rings at 0.5 and 1 g.
  const float R = 60.0f;
  const ImVec2 p = ImGui::GetCursorScreenPos(), c(p.x + R + 4, p.y + R + 4);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddCircle(c, R, IM_COL32(200, 200, 200, 200), 32);
  dl->AddCircle(c, 0.5f * R, IM_COL32(150, 150, 150, 160), 32);
  dl->AddLine(ImVec2(c.x - R, c.y), ImVec2(c.x + R, c.y), IM_COL32(120, 120, 120, 160));
  dl->AddLine(ImVec2(c.x, c.y - R), ImVec2(c.x, c.y + R), IM_COL32(120, 120, 120, 160));
  const float gx = static_cast<float>(s.accel_body.y() / units::kStandardGravity);
  const float gy = static_cast<float>(s.accel_body.x() / units::kStandardGravity);
  dl->AddCircleFilled(ImVec2(c.x - R * std::clamp(gx, -1.2f, 1.2f), c.y - R * std::clamp(gy, -1.2f, 1.2f)), 4.0f,
                      IM_COL32(255, 120, 20, 255));
  ImGui::Dummy(ImVec2(2 * R + 8, 2 * R + 8));
  ImGui::SameLine();
  ImGui::BeginGroup();
  ImGui::Text("ax %+5.2f g  ay %+5.2f g", gy, gx);
  ImGui::Text("FFB %+5.2f N m at the rim device", info.ffb_torque);
  ImGui::Text("FFB clipping %4.1f %%", 100.0 * info.ffb_clipping);
  ImGui::Text("rim torque %+6.2f N m (tires)", s.steering_wheel_torque);
  ImGui::Text("physics %.0f Hz, %.1f us per step", info.physics_hz, info.step_us);
  ImGui::EndGroup();
  ImGui::End();
}

}  // namespace apex
