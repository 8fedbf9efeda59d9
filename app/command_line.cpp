// The command line: parses it and dispatches to the chosen subcommand (main.cpp, and the command-line fuzzer).
#include <CLI/CLI.hpp>
#include <functional>
#include <iostream>
#include <utility>
#include <vector>

#include "app/command_status.hpp"
#include "app/commands.hpp"
#ifdef CELLSIM_HAVE_GUI
#include "app/gui/gui_command.hpp"
#endif

namespace cellsim::app {

namespace {

int dispatch(int argc, char** argv) {
    CLI::App app{"cellsim: a plant cell (apple parenchyma) shrinking as it dries, particle by particle.\n"
                 "Coupled SPH (cell fluid) and DEM (cell wall) with osmotic water transport."};
    app.require_subcommand(0, 1);
    namespace a = cellsim::app;
    // Each entry registers one subcommand and returns what to run when it is chosen.
    std::vector<std::function<int()>> actions = {
        a::addRunCommand(app),
        a::addScenesCommand(app),
        a::addEffectsCommand(app),
        a::addSweepCommand(app),
        a::addSweepStateCommand(app),
        a::addBenchCommand(app),
        a::addValidateCommand(app),
        a::addCompressCommand(app),
#ifdef CELLSIM_HAVE_RENDER
        a::addRenderCommand(app),
        a::addFigure3Command(app),
#endif
    };
#ifdef CELLSIM_HAVE_GUI
    const std::function<int()> gui = a::addGuiCommand(app);  // registered last: its action is last too
    actions.push_back(gui);
#endif
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : a::kExitInput;  // bad command-line input is exit status 2, like bad scene input
    }
    const auto chosen = app.get_subcommands();
    if (!chosen.empty()) {
        const auto all = app.get_subcommands([](CLI::App*) { return true; });
        for (std::size_t i = 0; i < all.size() && i < actions.size(); ++i)
            if (all[i] == chosen.front()) return actions[i]();
    }
#ifdef CELLSIM_HAVE_GUI
    // No subcommand: open the classroom window on the default scene when there is a display.
    if (chosen.empty() && a::displayAvailable()) return gui();
#endif
#ifdef CELLSIM_HAVE_RENDER
    // No subcommand and no display: say so in one line and do the headless main job instead.
    std::cerr << "cellsim: no display found; running the headless main job (drying_cell -> ./cellsim-out/); "
                 "`cellsim --help` lists the commands\n";
    return a::runMainJob("drying_cell", "cellsim-out");
#else
    std::cout << app.help();
    return 0;
#endif
}

}  // namespace

// No exception escapes: each command's body maps its own (app/command_status.hpp), and this catches the rest
// (the parser, the main job) the same way.
int runCommandLine(int argc, char** argv) {
    return runCommand("", [&] { return dispatch(argc, argv); });
}

}  // namespace cellsim::app
