#include "app/gui/gui_command.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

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
    cmd->add_flag("--large-font", options->large_font, "start in large-font mode (toggle with L)");
    cmd->add_option("--max-fps", options->max_fps, "cap the window's frame rate, 0 for none [frames/s]")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_option("--msaa", options->msaa_samples,
                    "multisampling of the cell picture: 0 none ... 16; default 4 on a GPU, 0 on a software "
                    "rasteriser such as llvmpipe (where it would take CPU from the engine)")
        ->check(CLI::Range(0, 16));
    return [options, scene]() -> int {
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
