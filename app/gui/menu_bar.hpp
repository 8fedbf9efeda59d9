#pragma once
// The main menu (every action with its shortcut) and the keyboard-shortcut window.
#include "app/engine_thread/engine_frame.hpp"
#include "app/gui/gui_actions.hpp"

namespace cellsim::app::gui {

// Returns the menu bar's height in pixels.
float drawMenuBar(const EngineFrame& f, GuiActions& actions, bool recording, bool compare);
void drawShortcutWindow(GuiActions& actions);

}  // namespace cellsim::app::gui
