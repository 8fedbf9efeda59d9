#include "app/gui/accuracy_picker.hpp"

#include <imgui.h>

#include <cstdio>
#include <string>

#include "app/gui/gui_style.hpp"
#include "app/gui/param_slider.hpp"
#include "engine/scene/presets.hpp"

namespace cellsim::app::gui {
namespace {

constexpr const char* kOwnLabel = "scene's own settings";

// "error up to 1.8 %, 0.20 s to steady": what the menu and the combo show next to a preset's name.
std::string shortExpectation(const Preset& p) {
    char text[96];
    std::snprintf(text, sizeof text, "error up to %.2g %%, %.2g s to steady", worstErrorPct(p), p.cost.wall_s_to_steady);
    return text;
}

std::string tooltipText(const Preset& p) {
    return p.summary + ".\n\nMeasured (docs/accuracy.md): " + presetExpectation(p) +
           ".\n\nPicking it restarts the scene at N_f = " + std::to_string(p.fluid_particles) +
           " fluid particles; scenes loaded later get it too.";
}

constexpr const char* kOwnTooltip =
    "Each scene file's own resolution and time step, as written (most scenes: N_f = 500, dt 5 ns). "
    "docs/accuracy.md gives their measured error too (N_f = 500: 0.7–1.6 %, depending on round-off).";

}  // namespace

void drawAccuracyMenu(const EngineFrame& f, GuiActions& actions) {
    if (!ImGui::BeginMenu("Accuracy")) return;
    if (ImGui::MenuItem(kOwnLabel, nullptr, f.accuracy_choice.empty())) actions.setAccuracyPreset("");
    hoverTooltip(kOwnTooltip);
    for (const Preset& p : presets()) {
        const std::string expectation = shortExpectation(p);
        if (ImGui::MenuItem(p.name.c_str(), expectation.c_str(), f.accuracy_choice == p.name))
            actions.setAccuracyPreset(p.name);
        hoverTooltip(tooltipText(p).c_str());
    }
    ImGui::EndMenu();
}

void drawAccuracyPicker(const EngineFrame& f, GuiActions& actions) {
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Accuracy");
    ImGui::SameLine(labelColumnWidth());
    ImGui::SetNextItemWidth(-1.0f);
    const Preset* chosen = findPreset(f.accuracy_choice);
    const std::string preview = chosen ? chosen->name : kOwnLabel;  // the line below gives its numbers
    if (ImGui::BeginCombo("##accuracy", preview.c_str())) {
        if (ImGui::Selectable(kOwnLabel, !chosen)) actions.setAccuracyPreset("");
        hoverTooltip(kOwnTooltip);
        for (const Preset& p : presets()) {
            const std::string item = p.name + "  (" + shortExpectation(p) + ")";
            if (ImGui::Selectable(item.c_str(), chosen == &p)) actions.setAccuracyPreset(p.name);
            hoverTooltip(tooltipText(p).c_str());
        }
        ImGui::EndCombo();
    }
    hoverTooltip(chosen ? tooltipText(*chosen).c_str() : kOwnTooltip);
    // The preset the running scene really has (a scene without fluid keeps its own settings: see the note).
    if (const Preset* running = findPreset(f.accuracy_preset)) {
        char line[160];
        std::snprintf(line, sizeof line, "N_f %zu · error up to %.2g %% · %.2g s to steady", f.snapshot.fluid_x_m.size(),
                      worstErrorPct(*running), running->cost.wall_s_to_steady);
        ImGui::TextDisabled("%s", line);
    } else if (f.has_scene) {
        ImGui::TextDisabled("N_f %zu · the scene's own resolution and time step", f.snapshot.fluid_x_m.size());
    }
}

}  // namespace cellsim::app::gui
