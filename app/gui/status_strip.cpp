#include "app/gui/status_strip.hpp"

#include <imgui.h>

#include <cstdio>
#include <string>

#include "app/gui/gui_style.hpp"
#include "engine/core/text_format.hpp"

namespace cellsim::app::gui {
namespace {

// One colour per step phase (Okabe-Ito, plus grey), in Phase order.
constexpr ImU32 kPhaseColours[kPhaseCount] = {IM_COL32(230, 159, 0, 255), IM_COL32(86, 180, 233, 255),
                                              IM_COL32(0, 158, 115, 255), IM_COL32(0, 114, 178, 255),
                                              IM_COL32(204, 121, 167, 255), IM_COL32(213, 94, 0, 255)};

// "4.94 ns", "12.3 µs": a time with the SI prefix that fits.
std::string seconds(double s) {
    char text[32];
    if (s >= 1e-3) std::snprintf(text, sizeof text, "%.3g ms", s * 1e3);
    else if (s >= 1e-6) std::snprintf(text, sizeof text, "%.3g µs", s * 1e6);
    else std::snprintf(text, sizeof text, "%.3g ns", s * 1e9);
    return text;
}

void tooltip(const std::string& text) { hoverTooltip(text.c_str(), 30.0f); }

// Continues the line with `text` if it fits in the strip, else starts a new line (a narrow or large-font
// window wraps instead of cutting the numbers off).
void flowText(const std::string& text, float gap) {
    const float right = ImGui::GetWindowContentRegionMax().x;
    ImGui::SameLine(0.0f, gap);
    if (ImGui::GetCursorPosX() + ImGui::CalcTextSize(text.c_str()).x > right) ImGui::NewLine();
    ImGui::TextUnformatted(text.c_str());
}

void healthLight(const EngineFrame& f) {
    const float r = 0.45f * ImGui::GetTextLineHeight();
    const ImVec2 p = ImGui::GetCursorScreenPos();
    ImGui::Dummy(ImVec2(2.4f * r, ImGui::GetTextLineHeight()));
    ImGui::GetWindowDrawList()->AddCircleFilled(ImVec2(p.x + r + 2.0f, p.y + 0.5f * ImGui::GetTextLineHeight()), r,
                                                f.healthy ? kHealthyColour : kFailedColour);
    ImGui::SameLine();
    if (f.healthy) {
        ImGui::TextUnformatted("healthy");
        tooltip("Every measurement checks: finite values, particle speed, density range, wall bond stretch, wall "
                "self-intersection, fluid outside the wall, water balance.");
    } else {
        ImGui::PushStyleColor(ImGuiCol_Text, kFailedColour);
        ImGui::Text("FAILED: %s. Paused; press R to reset.", f.failed_check.c_str());
        ImGui::PopStyleColor();
    }
}

void costBar(const EngineFrame& f) {
    double total_ms = 0;
    for (double ms : f.phase_ms_per_step) total_ms += ms;
    ImGui::AlignTextToFramePadding();
    ImGui::Text("Cost per step %.3f ms", total_ms);
    ImGui::SameLine();
    const float bar_width = ImGui::GetFontSize() * 14.0f;
    const float h = ImGui::GetFrameHeight() * 0.8f;
    const ImVec2 p = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("##cost", ImVec2(bar_width, ImGui::GetFrameHeight()));
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float y0 = p.y + 0.5f * (ImGui::GetFrameHeight() - h);
    float x = p.x;
    std::string detail = "Wall time per step of each phase (measured over the last interval):";
    for (int i = 0; i < kPhaseCount; ++i) {
        const double ms = f.phase_ms_per_step[i];
        const float w = total_ms > 0 ? static_cast<float>(ms / total_ms) * bar_width : 0.0f;
        dl->AddRectFilled(ImVec2(x, y0), ImVec2(x + w, y0 + h), kPhaseColours[i]);
        x += w;
        char line[64];
        std::snprintf(line, sizeof line, "\n  %-10s %.4f ms", phaseName(static_cast<Phase>(i)), ms);
        detail += line;
    }
    dl->AddRect(ImVec2(p.x, y0), ImVec2(p.x + bar_width, y0 + h), IM_COL32(90, 90, 90, 255));
    tooltip(detail);
}

// Legend of the cost bar, on one line of its own; left out (the bar's tooltip still names the phases) when
// it does not fit, as in large-font mode, where the cell needs the height more.
void costLegend(const EngineFrame& f) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float right = ImGui::GetWindowContentRegionMax().x;
    const float s = 0.7f * ImGui::GetTextLineHeight();
    float needed = 0;
    for (int i = 0; i < kPhaseCount; ++i)
        if (f.phase_ms_per_step[i] > 0.0)
            needed += s + 4.0f + ImGui::CalcTextSize(phaseName(static_cast<Phase>(i))).x + ImGui::GetFontSize();
    if (needed > right - ImGui::GetWindowContentRegionMin().x) return;
    bool first = true;
    for (int i = 0; i < kPhaseCount; ++i) {
        if (f.phase_ms_per_step[i] <= 0.0) continue;  // phases the scene does not use cost nothing
        const char* name = phaseName(static_cast<Phase>(i));
        const float w = s + 4.0f + ImGui::CalcTextSize(name).x;
        if (!first) {
            ImGui::SameLine(0.0f, ImGui::GetFontSize());
            if (ImGui::GetCursorPosX() + w > right) ImGui::NewLine();
        }
        first = false;
        const ImVec2 q = ImGui::GetCursorScreenPos();
        const float dy = 0.5f * (ImGui::GetTextLineHeight() - s);
        dl->AddRectFilled(ImVec2(q.x, q.y + dy), ImVec2(q.x + s, q.y + dy + s), kPhaseColours[i]);
        ImGui::Dummy(ImVec2(s, ImGui::GetTextLineHeight()));
        ImGui::SameLine(0.0f, 4.0f);
        ImGui::TextUnformatted(name);
    }
}

}  // namespace

void drawStatus(const EngineFrame& f, double ui_frames_per_second, bool recording, int recorded_frames) {
    const float gap = 1.5f * ImGui::GetFontSize();
    healthLight(f);
    const double margin = f.budget.margin();
    ImGui::PushStyleColor(ImGuiCol_Text, margin < 1.0 ? ImGui::GetColorU32(ImGuiCol_Text) : kFailedColour);
    flowText(formatted("dt %s · limit %s · margin %.2f", seconds(f.budget.dt_s).c_str(),
                     seconds(f.budget.limit_s).c_str(), margin),
             gap);
    ImGui::PopStyleColor();
    tooltip("Time step dt against the largest stable step (binding: " + f.budget.binding +
            "). The margin dt/limit must stay below 1; sliders that would push it past 1 are clamped.");
    flowText(formatted("water balance %.1e", f.water_balance_rel), gap);
    tooltip("|M − M(0) − ∫ flux dt| / M: water the transport lost or made up. Should stay near 1e-12.");
    if (!f.healthy) {
        ImGui::PushStyleColor(ImGuiCol_Text, kFailedColour);
        ImGui::TextWrapped("%s  (offending particles ringed in magenta)", f.health_message.c_str());
        ImGui::PopStyleColor();
    }

    costBar(f);
    flowText(formatted("%.0f steps/s · %.0f fps", f.steps_per_second, ui_frames_per_second), gap);
    tooltip("Engine time steps per wall-clock second (on its own thread), and pictures per second of this window.");
    if (recording) {
        ImGui::PushStyleColor(ImGuiCol_Text, kFailedColour);
        flowText(formatted("● REC %d frames", recorded_frames), gap);
        ImGui::PopStyleColor();
    }
    costLegend(f);
}

}  // namespace cellsim::app::gui
