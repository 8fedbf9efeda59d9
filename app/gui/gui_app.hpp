#pragma once
// The window: GLFW + ImGui on the main thread, the engine on its own thread (EngineThread).
#include <string>

namespace cellsim::app::gui {

struct GuiOptions {
    std::string scene_path;        // a scene file (resolved by the caller)
    std::string compare_scene_path;  // "": one cell; else a second cell from this scene file beside the first
    std::string accuracy_preset;   // engine/scene/presets.hpp name, "" = the scene file's own settings
    int frames = 0;                // > 0: draw this many frames once the scene is loaded, then exit
    std::string screenshot_path;   // with frames: save the last frame (whole window) here
    bool large_font = false;
    int record_fps = 30;           // F9 video: playback rate [frames/s] (one video frame per window frame)
    double max_fps = 60;           // frame-rate cap (0: none): leaves the CPU to the engine thread
    int msaa_samples = -1;         // the cell picture's multisampling; -1: 4 on a GPU, 0 on llvmpipe
    int width_px = 1280, height_px = 800;
    std::string probe_path;        // "": none; else the window's state and control positions, every frame (ui_probe.hpp)
};

// Exit status: 0 done, 1 a screenshot could not be written or GL failed, 2 no display or no usable window
// (a one-line message names the headless commands), or, with --frames, the scene failed to load.
int runGui(const GuiOptions& options);

// One line for stderr when there is no display.
void printNoDisplay();

}  // namespace cellsim::app::gui
