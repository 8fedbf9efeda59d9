#include "app/gui/menu_bar.hpp"

#include <imgui.h>

#include "app/gui/accuracy_picker.hpp"
#include "app/gui/shortcuts.hpp"

namespace cellsim::app::gui {

float drawMenuBar(const EngineFrame& f, GuiActions& actions, bool recording, bool compare) {
    float height = 0;
    if (!ImGui::BeginMainMenuBar()) return height;
    height = ImGui::GetWindowSize().y;
    UiState& ui = actions.ui();
    if (ImGui::BeginMenu("File")) {
        if (ImGui::MenuItem("Screenshot", "F12")) actions.screenshot();
        if (ImGui::MenuItem(recording ? "Stop recording" : "Record video (MP4)", "F9")) actions.toggleRecording();
        ImGui::Separator();
        if (ImGui::MenuItem("Quit", "Ctrl+Q")) actions.quit();
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Simulation")) {
        if (ImGui::MenuItem(f.running ? "Pause" : "Play", "Space")) actions.togglePlay(f);
        if (ImGui::MenuItem("Single step", "S")) actions.step(1);
        if (ImGui::MenuItem("Reset", "R")) actions.reset();
        ImGui::Separator();
        if (ImGui::MenuItem("Previous scene", "[")) actions.neighbourScene(f, -1);
        if (ImGui::MenuItem("Next scene", "]")) actions.neighbourScene(f, +1);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Presets")) {
        int count = 0;
        const WaterPreset* list = waterPresets(count);
        const bool present = sceneHasEffect(f, "osmotic_transport");
        for (int i = 0; i < count; ++i) {
            if (ImGui::MenuItem(list[i].label, nullptr, false, present)) actions.applyWaterPreset(f, list[i]);
            if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
                ImGui::SetTooltip("%s", present ? list[i].explanation
                                                : "This scene has no water transport (osmotic_transport).");
        }
        ImGui::EndMenu();
    }
    drawAccuracyMenu(f, actions);
    if (ImGui::BeginMenu("View")) {
        if (ImGui::MenuItem("Hide controls", "Tab", ui.hide_ui)) actions.toggleHideUi();
        if (ImGui::MenuItem("Large font", "L", ui.large_font)) actions.toggleLargeFont();
        if (ImGui::MenuItem("Compare: a second cell beside it", "C", compare)) actions.toggleCompare();
        ImGui::Separator();
        const char* names[] = {"Colour by pressure",   "Colour by density",    "Colour by speed",
                               "Colour by mass",       "Colour by cell water", "Colour by cell turgor"};
        const char* keys[] = {"1", "2", "3", "4", "5", "6"};
        for (int i = 0; i < 6; ++i)
            if (ImGui::MenuItem(names[i], keys[i], static_cast<int>(ui.field) == i))
                actions.setField(static_cast<render::Field>(i));
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Help")) {
        if (ImGui::MenuItem("Keyboard shortcuts", "F1", ui.show_shortcuts)) ui.show_shortcuts = !ui.show_shortcuts;
        ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
    return height;
}

void drawShortcutWindow(GuiActions& actions) {
    UiState& ui = actions.ui();
    if (!ui.show_shortcuts) return;
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + vp->Size.x * 0.5f, vp->Pos.y + vp->Size.y * 0.5f), ImGuiCond_Appearing,
                            ImVec2(0.5f, 0.5f));
    if (ImGui::Begin("Keyboard shortcuts", &ui.show_shortcuts,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
        int count = 0;
        const ShortcutInfo* table = shortcutTable(count);
        if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
            for (int i = 0; i < count; ++i) {
                ImGui::TableNextRow();
                ImGui::TableSetColumnIndex(0);
                ImGui::TextUnformatted(table[i].keys);
                ImGui::TableSetColumnIndex(1);
                ImGui::TextUnformatted(table[i].what);
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

}  // namespace cellsim::app::gui
