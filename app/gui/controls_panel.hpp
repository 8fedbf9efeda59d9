#pragma once
// The controls of the side panel: scene, accuracy preset, run, speed, colour field, the water-relations parameters (Π, Lp,
// Ψₑ and air humidity), the classroom presets, and the engine's clamp notes.
#include "app/engine_thread/engine_frame.hpp"
#include "app/gui/gui_actions.hpp"

namespace cellsim::app::gui {

void drawControls(const EngineFrame& f, GuiActions& actions);

}  // namespace cellsim::app::gui
