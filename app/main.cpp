// cellsim: the coupled SPH-DEM apple parenchyma cell. The command line is app/command_line.cpp.
#include "app/commands.hpp"

int main(int argc, char** argv) { return cellsim::app::runCommandLine(argc, argv); }
