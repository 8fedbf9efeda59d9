#pragma once
// The accuracy preset choice (engine/scene/presets.hpp, measured in docs/accuracy.md): a menu beside the water
// presets and a row in the side panel, each showing the preset's expected error and cost before it is picked.
#include "app/engine_thread/engine_frame.hpp"
#include "app/gui/gui_actions.hpp"

namespace cellsim::app::gui {

void drawAccuracyMenu(const EngineFrame& f, GuiActions& actions);  // inside the main menu bar
void drawAccuracyPicker(const EngineFrame& f, GuiActions& actions);  // a labelled combo and one line below it

}  // namespace cellsim::app::gui
