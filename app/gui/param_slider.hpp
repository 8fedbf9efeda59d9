#pragma once
// A slider for one live engine parameter, driven by its ParamSpec (DESIGN lesson 4): the tooltip is the
// spec's help text with unit and valid range; the value shown is the engine's (from the frame); a change is
// sent as a command, and the engine clamps it and says so (the note appears under the controls).
// Disabled, with a tooltip saying why, when the scene does not list the parameter's effect.
#include <string>

#include "app/engine_thread/engine_frame.hpp"
#include "app/gui/gui_actions.hpp"

namespace cellsim::app::gui {

struct SliderScale {
    double display_per_si = 1.0;  // e.g. 1e-3 to show Pa as kPa
    double min_display = 0, max_display = 1;  // the slider's span (typing, Ctrl+click, may go beyond)
    const char* format = "%.3g";  // printf format with the display unit, e.g. "%.0f kPa"
    bool logarithmic = false;
};

// `label` is what the class reads ("Π  osmotic potential"); returns true when the user changed the value.
bool parameterSlider(const char* label, const EngineFrame& f, const std::string& table, const std::string& key,
                     const SliderScale& scale, GuiActions& actions);

// The engine's current value of table.key (from the frame), or the spec default when the scene lacks it.
double liveValue(const EngineFrame& f, const std::string& table, const std::string& key);

// Width of the label column of the controls, in pixels (scales with the font).
float labelColumnWidth();

}  // namespace cellsim::app::gui
