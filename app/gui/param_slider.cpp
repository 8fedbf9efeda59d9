#include "app/gui/param_slider.hpp"

#include <imgui.h>

#include <sstream>

#include "engine/effects/effect.hpp"

namespace cellsim::app::gui {
namespace {

const ParamSpec* findSpec(const std::string& table, const std::string& key) {
    const EffectInfo* info = findEffect(table);
    if (!info) return nullptr;
    for (const ParamSpec& s : info->params)
        if (s.key == key) return &s;
    return nullptr;
}

std::string tooltipText(const ParamSpec& spec, const std::string& table) {
    std::ostringstream o;
    o << spec.help << "\n\n" << table << "." << spec.key << "  [" << spec.unit << "]\nvalid range " << spec.min
      << " … " << spec.max << " " << spec.unit
      << "\nDrag, or Ctrl+click to type a value; values the engine cannot use are clamped, with a note.";
    return o.str();
}

}  // namespace

float labelColumnWidth() { return ImGui::GetFontSize() * 10.3f; }

double liveValue(const EngineFrame& f, const std::string& table, const std::string& key) {
    for (const LiveParameter& p : f.live_parameters)
        if (p.table == table && p.key == key) return p.value;
    const ParamSpec* spec = findSpec(table, key);
    return spec ? spec->default_value : 0.0;
}

bool parameterSlider(const char* label, const EngineFrame& f, const std::string& table, const std::string& key,
                     const SliderScale& scale, GuiActions& actions) {
    const ParamSpec* spec = findSpec(table, key);
    const bool present = spec && sceneHasEffect(f, table);
    const std::string id = table + "." + key;
    UiState& ui = actions.ui();

    ImGui::AlignTextToFramePadding();
    if (!present) ImGui::BeginDisabled();
    ImGui::TextUnformatted(label);
    if (!present) ImGui::EndDisabled();
    ImGui::SameLine(labelColumnWidth());
    ImGui::SetNextItemWidth(-1.0f);

    const auto cached = ui.editing.find(id);
    double shown = cached != ui.editing.end() ? cached->second : liveValue(f, table, key) * scale.display_per_si;
    ImGuiSliderFlags flags = scale.logarithmic ? ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_NoRoundToFormat : 0;
    if (!present) ImGui::BeginDisabled();
    const bool changed = ImGui::SliderScalar(("##" + id).c_str(), ImGuiDataType_Double, &shown, &scale.min_display,
                                             &scale.max_display, scale.format, flags);
    if (!present) ImGui::EndDisabled();
    const bool active = ImGui::IsItemActive();

    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
        ImGui::BeginTooltip();
        ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28.0f);
        if (!spec) {
            ImGui::TextUnformatted(("unknown parameter " + id).c_str());
        } else if (!present) {
            ImGui::TextUnformatted(("Not available: scene '" + f.scene_name + "' does not have the effect '" + table +
                                    "', so this control does nothing here.\n\n" + tooltipText(*spec, table))
                                       .c_str());
        } else {
            ImGui::TextUnformatted(tooltipText(*spec, table).c_str());
        }
        ImGui::PopTextWrapPos();
        ImGui::EndTooltip();
    }
    if (!present) return false;
    if (active) ui.editing[id] = shown;
    else ui.editing.erase(id);
    if (changed) actions.setParameter(table, key, shown / scale.display_per_si);
    return changed;
}

}  // namespace cellsim::app::gui
