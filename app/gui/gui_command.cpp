#include "app/gui/gui_command.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/command_status.hpp"
#include "app/gui/gui_app.hpp"
#include "app/scene_paths.hpp"
#include "engine/scene/presets.hpp"

namespace cellsim::app {

bool displayAvailable() {
    const auto set = [](const char* name) {
        const char* v = std::getenv(name);
        return v && *v;
    };
    if (!set("DISPLAY") && !set("WAYLAND_DISPLAY")) return false;
    glfwSetErrorCallback(nullptr);  // a failure here is an answer, not an error to print
    if (glfwInit() != GLFW_TRUE) return false;
    glfwTerminate();
    return true;
}

std::function<int()> addGuiCommand(CLI::App& app) {
    auto options = std::make_shared<gui::GuiOptions>();
    auto scene = std::make_shared<std::string>("drying_cell");
    CLI::App* cmd = app.add_subcommand("gui", "open the classroom window: the cell, its controls and live plots "
                                              "(the default with no subcommand when there is a display)");
    cmd->add_option("--scene", *scene, "scene file, or a name such as fresh_cell (see `cellsim scenes`)")
        ->capture_default_str();
    auto* frames = cmd->add_option("--frames", options->frames,
                                   "draw this many frames once the scene is loaded, then exit (tests, documentation)")
                       ->check(CLI::PositiveNumber);
    cmd->add_option("--screenshot", options->screenshot_path, "with --frames: save the last frame, whole window, as PNG")
        ->needs(frames);
    cmd->add_option("--preset", options->accuracy_preset,
                    "start with this accuracy preset: classroom, balanced or publication (docs/accuracy.md)");
    auto compare = std::make_shared<std::string>();
    cmd->add_option("--compare", *compare,
                    "open a second cell (this scene) beside the first, at the same scale and simulated time, each "
                    "with its own sliders (key C toggles)");
    auto size = std::make_shared<std::string>("1280x800");
    cmd->add_option("--size", *size, "window size in pixels, WIDTHxHEIGHT")->capture_default_str();
    cmd->add_option("--probe", options->probe_path,
                    "write the window's state and where its controls are to this file every frame (input tests)");
    cmd->add_flag("--large-font", options->large_font, "start in large-font mode (toggle with L)");
    cmd->add_option("--max-fps", options->max_fps, "cap the window's frame rate, 0 for none [frames/s]")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_option("--record-fps", options->record_fps,
                    "playback rate of the videos F9 records [frames/s]; one video frame per window frame, so "
                    "with --max-fps equal to it the video plays in real time")
        ->check(CLI::Range(1, 120))
        ->capture_default_str();
    cmd->add_option("--msaa", options->msaa_samples,
                    "multisampling of the cell picture: 0 none ... 16; default 4 on a GPU, 0 on a software "
                    "rasteriser such as llvmpipe (where it would take CPU from the engine)")
        ->check(CLI::Range(0, 16));
    return [options, scene, size, compare]() -> int {
        if (!compare->empty()) {
            options->compare_scene_path = resolveScene(*compare);
            if (!std::filesystem::exists(options->compare_scene_path)) {
                std::cerr << "cellsim gui: error: --compare " << *compare
                          << ": no such scene; give a scene file or one of the names `cellsim scenes` lists\n";
                return 2;
            }
        }
        int w = 0, h = 0;
        char x = 0, rest = 0;
        if (std::sscanf(size->c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X') || w < 640 ||
            h < 480 || w > 8192 || h > 8192) {
            std::cerr << "cellsim gui: error: --size " << *size << ": expected WIDTHxHEIGHT in pixels, 640x480 to 8192x8192\n";
            return 2;
        }
        options->width_px = w;
        options->height_px = h;
        options->scene_path = resolveScene(*scene);
        if (!std::filesystem::exists(options->scene_path)) {
            std::cerr << "cellsim gui: error: no scene '" << *scene
                      << "': give a scene file or one of the names `cellsim scenes` lists\n";
            return 2;
        }
        if (!options->accuracy_preset.empty() && !findPreset(options->accuracy_preset)) {
            std::cerr << "cellsim gui: error: --preset " << options->accuracy_preset
                      << ": unknown accuracy preset; valid: " << presetNames() << "\n";
            return 2;
        }
        return runCommand("gui", [&] { return gui::runGui(*options); });
    };
}

}  // namespace cellsim::app
