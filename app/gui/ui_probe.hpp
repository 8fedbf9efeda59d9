#pragma once
// The window's state as plain text, written each frame when `cellsim gui --probe FILE` asks for it: where the
// controls are on screen and what the engine holds. Tests drive the window with real X input (xdotool under
// Xvfb) and read back here what reached the engine, instead of trusting what a widget claims to have sent.
#include <string>

#include "app/engine_thread/engine_frame.hpp"
#include "app/gui/ui_state.hpp"

namespace cellsim::app::gui {

// The last ImGui item's rectangle, in window pixels.
ItemRect lastItemRect();

struct ProbeWindow {
    int x = 0, y = 0, width = 0, height = 0;  // the window on the screen [px]
    bool recording = false;
    int frame = 0;
    const EngineFrame* compare_frame = nullptr;  // compare mode: the second cell
    int selected_cell = 0;
};

// Writes the probe to `path` through a temporary file and a rename, so a reader never sees half a file.
void writeProbe(const std::string& path, const EngineFrame& f, const UiState& ui, const ProbeWindow& w);

}  // namespace cellsim::app::gui
