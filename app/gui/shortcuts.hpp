#pragma once
// Keyboard shortcuts (DESIGN lesson 12: Space, S, R, [ ], F12, Tab, as users of such programs expect), and the
// table the menu and the shortcut window print, so what is shown is what works.
#include <vector>

#include "app/engine_thread/engine_frame.hpp"
#include "app/gui/gui_actions.hpp"

namespace cellsim::app::gui {

struct ShortcutInfo {
    const char* keys;
    const char* what;
};
const ShortcutInfo* shortcutTable(int& count);

// A key going down (or repeating), as GLFW reported it. Collected from GLFW's key callback rather than read
// from ImGui 1.86's io.KeysDown, which misses a press and release that both fall between two frames.
struct KeyPress {
    int key = 0;        // GLFW_KEY_...
    int mods = 0;       // GLFW_MOD_... bits
    bool repeat = false;
};

// Call once per frame between ImGui::NewFrame and ImGui::Render with the keys pressed since the last frame.
// Ignored while a text field has the keyboard (typing a value).
void handleShortcuts(const EngineFrame& f, GuiActions& actions, const std::vector<KeyPress>& presses);

}  // namespace cellsim::app::gui
