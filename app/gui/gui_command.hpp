#pragma once
// `cellsim gui`: the classroom window. Registered by app/main.cpp when the build has GL (CELLSIM_HAVE_GUI).
#include <CLI/CLI.hpp>
#include <functional>

namespace cellsim::app {

// Registers subcommand `gui` (--scene FILE|NAME, --frames N, --screenshot FILE, --large-font, --max-fps) and
// returns the action to run when it was chosen (or, with no subcommand, when displayAvailable()).
std::function<int()> addGuiCommand(CLI::App& app);

// True when $DISPLAY or $WAYLAND_DISPLAY is set and GLFW can initialise (a window could then open).
// Never blocks waiting for a display.
bool displayAvailable();

}  // namespace cellsim::app
