#include "app/gui/shortcuts.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <iterator>

namespace cellsim::app::gui {

const ShortcutInfo* shortcutTable(int& count) {
    static const ShortcutInfo table[] = {
        {"Space", "play / pause"},
        {"S", "single step (pauses)"},
        {"R", "reset the scene"},
        {"[  ]", "previous / next scene"},
        {"1 2 3 4", "colour by pressure / density / speed / mass"},
        {"5 6", "colour each cell by its water X/X0 / its turgor (a tissue; the cell's own for one cell)"},
        {"F12", "screenshot of the window (PNG, current folder)"},
        {"F9", "start / stop recording a video (MP4, current folder)"},
        {"Tab", "hide / show the controls"},
        {"L", "large font on / off"},
        {"C", "compare: a second cell beside the first, its own sliders (tabs (a) / (b))"},
        {"F1", "this list"},
        {"Ctrl+Q", "quit"},
    };
    count = static_cast<int>(std::size(table));
    return table;
}

void handleShortcuts(const EngineFrame& f, GuiActions& actions, const std::vector<KeyPress>& presses) {
    if (ImGui::GetIO().WantTextInput) return;  // typing a value (Ctrl+click on a slider): keys are text
    for (const KeyPress& p : presses) {
        const bool ctrl = (p.mods & GLFW_MOD_CONTROL) != 0;
        if (p.repeat && p.key != GLFW_KEY_S) continue;  // holding S keeps stepping; nothing else repeats
        switch (p.key) {
        case GLFW_KEY_SPACE: actions.togglePlay(f); break;
        case GLFW_KEY_S: actions.step(1); break;
        case GLFW_KEY_R: if (!ctrl) actions.reset(); break;
        case GLFW_KEY_LEFT_BRACKET: actions.neighbourScene(f, -1); break;
        case GLFW_KEY_RIGHT_BRACKET: actions.neighbourScene(f, +1); break;
        case GLFW_KEY_1: actions.setField(render::Field::Pressure); break;
        case GLFW_KEY_2: actions.setField(render::Field::Density); break;
        case GLFW_KEY_3: actions.setField(render::Field::Speed); break;
        case GLFW_KEY_4: actions.setField(render::Field::Mass); break;
        case GLFW_KEY_5: actions.setField(render::Field::CellWater); break;
        case GLFW_KEY_6: actions.setField(render::Field::CellTurgor); break;
        case GLFW_KEY_F12: actions.screenshot(); break;
        case GLFW_KEY_F9: actions.toggleRecording(); break;
        case GLFW_KEY_TAB: actions.toggleHideUi(); break;
        case GLFW_KEY_L: actions.toggleLargeFont(); break;
        case GLFW_KEY_C: if (!ctrl) actions.toggleCompare(); break;
        case GLFW_KEY_F1: actions.ui().show_shortcuts = !actions.ui().show_shortcuts; break;
        case GLFW_KEY_Q: if (ctrl) actions.quit(); break;
        default: break;
        }
    }
}

}  // namespace cellsim::app::gui
