// cellsim: the coupled SPH-DEM apple parenchyma cell. This file only dispatches subcommands.
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/commands.hpp"

int main(int argc, char** argv) {
    CLI::App app{"cellsim: a plant cell (apple parenchyma) shrinking as it dries, particle by particle.\n"
                 "Coupled SPH (cell fluid) and DEM (cell wall) with osmotic water transport."};
    app.require_subcommand(0, 1);
    const auto run = cellsim::app::addRunCommand(app);
    const auto scenes = cellsim::app::addScenesCommand(app);
    const auto effects = cellsim::app::addEffectsCommand(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;  // bad command-line input is exit status 2, like bad scene input
    }
    if (app.got_subcommand("run")) return run();
    if (app.got_subcommand("scenes")) return scenes();
    if (app.got_subcommand("effects")) return effects();
    std::cout << app.help();
    return 0;
}
