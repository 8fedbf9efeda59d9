#include "app/gui/param_slider.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "app/gui/ui_probe.hpp"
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

// The value as the format prints it, read back: what the slider shows is then exactly what the engine gets.
double roundedToFormat(double value, const char* format) {
    char text[64];
    std::snprintf(text, sizeof text, format, value);
    const char* start = text;
    while (*start && !(*start == '-' || *start == '+' || *start == '.' || (*start >= '0' && *start <= '9'))) ++start;
    char* end = nullptr;
    const double parsed = std::strtod(start, &end);
    return end != start && std::isfinite(parsed) ? parsed : value;
}

// A logarithmic slider over [min, max] (both > 0) that slides linearly over log10 of the value. ImGui 1.86's
// own logarithmic slider takes its near-zero threshold from the format's decimals, and for an "e" format that
// threshold is 10, so a slider over 1e-12 ... 1e-4 jumps to its maximum on any drag. Here ImGui only sees the
// exponent, and the label is the value printed with the caller's format. Ctrl+click types the value itself.
bool logSlider(const char* id, double& value, double min, double max, const char* format, bool& typing) {
    if (typing) {
        ImGui::SetKeyboardFocusHere();
        double typed = value;
        const bool done = ImGui::InputDouble(id, &typed, 0.0, 0.0, "%.3e",
                                             ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_CharsScientific |
                                                 ImGuiInputTextFlags_AutoSelectAll);
        if (done || (!ImGui::IsItemActive() && ImGui::IsItemDeactivated())) typing = false;
        if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) typing = false;
        if (done && typed > 0 && std::isfinite(typed)) {
            value = typed;
            return true;
        }
        return false;
    }
    char shown[96], label[200];
    std::snprintf(shown, sizeof shown, format, value);
    std::size_t n = 0;  // the printed text as an ImGui format: every '%' doubled
    for (const char* c = shown; *c && n + 2 < sizeof label; ++c) {
        if (*c == '%') label[n++] = '%';
        label[n++] = *c;
    }
    label[n] = '\0';
    const double lo = std::log10(min), hi = std::log10(max);
    double exponent = std::clamp(std::log10(std::max(value, min)), lo, hi);
    const bool changed = ImGui::SliderScalar(id, ImGuiDataType_Double, &exponent, &lo, &hi, label,
                                             ImGuiSliderFlags_NoInput | ImGuiSliderFlags_AlwaysClamp);
    if (ImGui::IsItemClicked() && ImGui::GetIO().KeyCtrl) typing = true;
    if (changed) value = roundedToFormat(std::pow(10.0, exponent), format);
    return changed;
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
    if (!present) ImGui::BeginDisabled();
    bool typing = ui.typing == id;
    const bool changed =
        scale.logarithmic
            ? logSlider(("##" + id).c_str(), shown, scale.min_display, scale.max_display, scale.format, typing)
            : ImGui::SliderScalar(("##" + id).c_str(), ImGuiDataType_Double, &shown, &scale.min_display,
                                  &scale.max_display, scale.format);
    if (typing) ui.typing = id;
    else if (ui.typing == id) ui.typing.clear();
    if (!present) ImGui::EndDisabled();
    const bool active = ImGui::IsItemActive();
    ui.item_rects[id] = lastItemRect();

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
