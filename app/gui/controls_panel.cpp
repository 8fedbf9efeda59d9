#include "app/gui/controls_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <string>

#include "app/gui/accuracy_picker.hpp"
#include "app/gui/gui_style.hpp"
#include "app/gui/param_slider.hpp"
#include "app/gui/ui_probe.hpp"
#include "engine/core/water_potential.hpp"

namespace cellsim::app::gui {
namespace {

constexpr double kNoteSeconds = 12.0;  // how long a new clamp note stays on screen

void tooltip(const char* text) { hoverTooltip(text); }

// One line of text cut with "…" to the width left, the whole text in a tooltip: keeps the panel's rows fixed.
void textLine(const std::string& text) {
    const float width = ImGui::GetContentRegionAvail().x;
    if (ImGui::CalcTextSize(text.c_str()).x <= width) {
        ImGui::TextUnformatted(text.c_str());
        return;
    }
    std::string cut = text;
    while (!cut.empty() && ImGui::CalcTextSize((cut + "…").c_str()).x > width) cut.pop_back();
    while (!cut.empty() && (static_cast<unsigned char>(cut.back()) & 0xC0) == 0x80) cut.pop_back();  // whole UTF-8
    if (!cut.empty()) cut.pop_back();
    ImGui::TextUnformatted((cut + "…").c_str());
    tooltip(text.c_str());
}

void sectionTitle(const char* title) {
    ImGui::Spacing();
    ImGui::TextUnformatted(title);
    ImGui::Separator();
}

void label(const char* text) {
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted(text);
    ImGui::SameLine(labelColumnWidth());
    ImGui::SetNextItemWidth(-1.0f);
}

void scenePicker(const EngineFrame& f, GuiActions& actions) {
    const SceneCatalog& scenes = actions.scenes();
    label("Scene  [ ]");
    const std::string preview = f.scene_name.empty() ? f.scene_path : f.scene_name + "  (" + f.scene_category + ")";
    if (ImGui::BeginCombo("##scene", preview.c_str(), ImGuiComboFlags_HeightLarge)) {
        const int current = scenes.indexOf(f.scene_path);
        std::string category;
        for (std::size_t i = 0; i < scenes.entries().size(); ++i) {
            const SceneEntry& e = scenes.entries()[i];
            if (e.category != category) {  // one heading per category
                category = e.category;
                ImGui::TextDisabled("%s", category.c_str());
            }
            ImGui::Indent();
            if (ImGui::Selectable(e.name.c_str(), static_cast<int>(i) == current)) actions.loadScene(e.path);
            tooltip(e.description.c_str());
            ImGui::Unindent();
        }
        ImGui::EndCombo();
    }
    tooltip(("Pick a scene (grouped by category). [ and ] step to the previous / next scene.\n\n" + f.scene_name +
             ": " + f.scene_description).c_str());
    if (f.stage_count > 0) {
        char head[48];
        std::snprintf(head, sizeof head, "Stage %zu/%zu: ", std::min(f.stage_index + 1, f.stage_count), f.stage_count);
        textLine(f.stage_index < f.stage_count ? head + f.stage_label
                                               : "All stages done: running on with the last settings.");
    }
}

void runButtons(const EngineFrame& f, GuiActions& actions) {
    const float width = (ImGui::GetContentRegionAvail().x - 2 * ImGui::GetStyle().ItemSpacing.x) / 3.0f;
    if (ImGui::Button(f.running ? "Pause  (Space)" : "Play  (Space)", ImVec2(width, 0))) actions.togglePlay(f);
    actions.ui().item_rects["button.play"] = lastItemRect();
    tooltip("Run or pause the simulation. A failed health check pauses it by itself.");
    ImGui::SameLine();
    if (ImGui::Button("Step  (S)", ImVec2(width, 0))) actions.step(1);
    actions.ui().item_rects["button.step"] = lastItemRect();
    tooltip("Pause, then advance exactly one time step (a few nanoseconds of simulated time).");
    ImGui::SameLine();
    if (ImGui::Button("Reset  (R)", ImVec2(width, 0))) actions.reset();
    actions.ui().item_rects["button.reset"] = lastItemRect();
    tooltip("Reload the scene file and start again from its first stage (your parameter changes are dropped).");
}

void speedControls(GuiActions& actions) {
    Speed speed = actions.ui().speed;
    label("Speed");
    const char* modes[] = {"flat out", "real time ×", "steps per frame"};
    int mode = static_cast<int>(speed.mode);
    const float half = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) * 0.5f;
    ImGui::SetNextItemWidth(speed.mode == Speed::Mode::FlatOut ? -1.0f : half);
    bool changed = ImGui::Combo("##speed_mode", &mode, modes, 3);
    tooltip("flat out: as fast as the engine can.\nreal time ×: simulated microseconds per wall-clock second.\n"
            "steps per frame: a fixed number of time steps for every picture shown.");
    speed.mode = static_cast<Speed::Mode>(mode);
    if (speed.mode == Speed::Mode::RealTime) {
        ImGui::SameLine();
        ImGui::SetNextItemWidth(-1.0f);
        double us_per_s = speed.realtime_factor * 1e6;
        const double lo = 0.01, hi = 1000.0;
        if (ImGui::SliderScalar("##rt", ImGuiDataType_Double, &us_per_s, &lo, &hi, "%.3g µs/s",
                                ImGuiSliderFlags_Logarithmic)) {
            speed.realtime_factor = std::max(us_per_s, 1e-6) * 1e-6;
            changed = true;
        }
        actions.ui().item_rects["speed.realtime"] = lastItemRect();
        tooltip("Simulated time per second of wall-clock time. The cell lives on a microsecond scale: "
                "10 µs/s shows a fresh cell inflating in about 10 s.");
    } else if (speed.mode == Speed::Mode::StepsPerFrame) {
        ImGui::SameLine();
        ImGui::SetNextItemWidth(-1.0f);
        int steps = static_cast<int>(speed.steps_per_frame);
        if (ImGui::SliderInt("##spf", &steps, 1, 10000, "%d steps/frame", ImGuiSliderFlags_Logarithmic)) {
            speed.steps_per_frame = static_cast<std::uint64_t>(std::max(steps, 1));
            changed = true;
        }
        actions.ui().item_rects["speed.steps_per_frame"] = lastItemRect();
        tooltip("Time steps computed for every frame the window shows.");
    }
    if (changed) actions.setSpeed(speed);
}

void fieldPicker(const EngineFrame& f, GuiActions& actions) {
    UiState& ui = actions.ui();
    label("Colour by  1-6");
    const char* fields[] = {"pressure (kPa)", "density (kg/m³)", "speed", "particle mass", "cell water",
                            "cell turgor"};
    int field = static_cast<int>(ui.field);
    const float lock_w = ImGui::CalcTextSize("lock range").x + ImGui::GetFrameHeight() + ImGui::GetStyle().ItemSpacing.x * 2;
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - lock_w);
    if (ImGui::Combo("##field", &field, fields, static_cast<int>(std::size(fields))))
        actions.setField(static_cast<render::Field>(field));
    tooltip("The quantity the fluid particles are coloured by; the colour bar on the right of the cell gives "
            "its scale. Cell water and cell turgor paint each cell of a tissue in one colour: its X/X0 or its "
            "turgor. Keys 1-6 switch too.");
    ImGui::SameLine();
    bool locked = ui.colour_locked && ui.locked_field == ui.field;
    if (ImGui::Checkbox("lock range", &locked)) actions.lockColourRange(f, locked);
    ui.item_rects["lock_range"] = lastItemRect();
    tooltip("Keep the colour bar's present range, so colours stay comparable while the cell dries (unlock: the "
            "range follows the cell again, centred on the turgor for pressure).");
}

void waterControls(const EngineFrame& f, GuiActions& actions) {
    const std::string table = "osmotic_transport";
    parameterSlider("Π  osmotic potential", f, table, "osmotic_potential_Pa",
                    SliderScale{1e-3, -1000.0, 0.0, "%.0f kPa", false}, actions);
    parameterSlider("Lp  wall permeability", f, table, "permeability_m_Pa_s",
                    SliderScale{1.0, 1e-12, 1e-4, "%.1e m Pa⁻¹ s⁻¹", true}, actions);
    parameterSlider("Ψₑ  outside water", f, table, "external_potential_Pa",
                    SliderScale{1e-6, -1.5, 0.0, "%.3f MPa", false}, actions);

    // The same Psi_e, as the relative humidity of air that pulls water as hard (Kelvin relation).
    UiState& ui = actions.ui();
    const bool present = sceneHasEffect(f, table);
    const double psi_Pa = liveValue(f, table, "external_potential_Pa");
    const auto cached = ui.editing.find("air_rh");
    double rh_percent = cached != ui.editing.end() ? cached->second
                                                   : 100.0 * humidityFromWaterPotential(psi_Pa, ui.temperature_K);
    ImGui::BeginDisabled(!present);
    label("   as air humidity");
    ImGui::SetNextItemWidth(0.62f * ImGui::GetContentRegionAvail().x);
    const double lo = 95.0, hi = 100.0;
    const bool changed = ImGui::SliderScalar("##air_rh", ImGuiDataType_Double, &rh_percent, &lo, &hi, "%.2f %% RH");
    const bool active = ImGui::IsItemActive();
    ui.item_rects["air_rh"] = lastItemRect();
    ImGui::EndDisabled();
    tooltip(present ? "Air at this relative humidity has the water potential Ψₑ (Kelvin relation "
                      "Ψ = (RT/Vw) ln RH, Vw = 1.8e-5 m³/mol the molar volume of water): at 25 °C, 99.78 % pulls like −0.3 MPa, "
                      "99.46 % like −0.75 MPa. Moving it sets Ψₑ."
                    : "Not available: this scene has no water transport (osmotic_transport).");
    if (active) ui.editing["air_rh"] = rh_percent;
    else ui.editing.erase("air_rh");
    if (changed && present && rh_percent > 0.0)
        actions.setParameter(table, "external_potential_Pa",
                             std::min(0.0, waterPotentialFromHumidity_Pa(rh_percent / 100.0, ui.temperature_K)));

    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1.0f);
    float celsius = static_cast<float>(ui.temperature_K - 273.15);
    if (ImGui::DragFloat("##temperature", &celsius, 0.2f, 0.0f, 40.0f, "at %.0f °C", ImGuiSliderFlags_AlwaysClamp))
        ui.temperature_K = 273.15 + static_cast<double>(celsius);
    ui.item_rects["temperature"] = lastItemRect();
    tooltip("Temperature T of the Kelvin relation, 0-40 °C: drag sideways, or double-click to type. Only the "
            "humidity conversion uses it (default 25 °C).");
}

void presetButtons(const EngineFrame& f, GuiActions& actions) {
    const bool present = sceneHasEffect(f, "osmotic_transport");
    int count = 0;
    const WaterPreset* list = waterPresets(count);
    const float width = (ImGui::GetContentRegionAvail().x - (count - 1) * ImGui::GetStyle().ItemSpacing.x) / count;
    ImGui::BeginDisabled(!present);
    for (int i = 0; i < count; ++i) {
        if (i > 0) ImGui::SameLine();
        if (ImGui::Button(list[i].label, ImVec2(width, 0))) actions.applyWaterPreset(f, list[i]);
        actions.ui().item_rects[std::string("preset.") + list[i].id] = lastItemRect();
        tooltip(present ? list[i].explanation
                        : "Not available: this scene has no water transport (osmotic_transport), "
                          "so there is no outside water potential to set.");
    }
    ImGui::EndDisabled();
    if (!present && f.has_scene) {
        ImGui::PushStyleColor(ImGuiCol_Text, kNoteColour);
        ImGui::TextWrapped("Scene '%s' has no water transport: the water controls and presets are off.",
                           f.scene_name.c_str());
        ImGui::PopStyleColor();
    }
}

void heldAndNotes(const EngineFrame& f, GuiActions& actions) {
    if (!f.held.empty()) {
        // The symbols the sliders use, so the class can see which controls are meant.
        std::string names;
        for (const std::string& h : f.held) {
            const std::string key = h.substr(h.find('.') + 1);
            const std::string symbol = key == "osmotic_potential_Pa"    ? "Π"
                                       : key == "external_potential_Pa" ? "Ψₑ"
                                       : key == "permeability_m_Pa_s"   ? "Lp"
                                       : key == "osmotic_law"           ? "van 't Hoff law"
                                       : h == "smoothing_rescale.enabled" ? "h rescale"
                                                                        : key;
            names += (names.empty() ? "" : ", ") + symbol;
        }
        ImGui::AlignTextToFramePadding();
        ImGui::Text("Held against the scene's stages: %s", names.c_str());
        ImGui::SameLine();
        if (ImGui::SmallButton("release")) actions.releaseHeld();
        tooltip("The scene's protocol stages would change these parameters; your values stay until you release "
                "them (or reset).");
    }
    UiState& ui = actions.ui();
    const auto now = std::chrono::steady_clock::now();
    const std::string newest = f.notes.empty() ? "" : f.notes.back();
    if (newest != ui.last_note) {
        ui.last_note = newest;
        ui.last_note_since = now;
    }
    if (!newest.empty() && now - ui.last_note_since < std::chrono::duration<double>(kNoteSeconds)) {
        ImGui::PushStyleColor(ImGuiCol_Text, kNoteColour);
        ImGui::TextWrapped("%s", newest.c_str());
        ImGui::PopStyleColor();
    }
    if (!f.error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, kFailedColour);
        ImGui::TextWrapped("%s", f.error.c_str());
        ImGui::PopStyleColor();
    }
    if (!ui.notice.empty() && now < ui.notice_until) ImGui::TextWrapped("%s", ui.notice.c_str());
}

}  // namespace

void drawControls(const EngineFrame& f, GuiActions& actions) {
    scenePicker(f, actions);
    drawAccuracyPicker(f, actions);
    runButtons(f, actions);
    speedControls(actions);
    fieldPicker(f, actions);
    sectionTitle("Water relations");
    waterControls(f, actions);
    presetButtons(f, actions);
    heldAndNotes(f, actions);
}

}  // namespace cellsim::app::gui
