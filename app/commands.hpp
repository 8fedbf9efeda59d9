#pragma once
// One function per subcommand; each returns the process exit status (0 ok, 1 a check failed, 2 bad input, 3 run unstable).
#include <CLI/CLI.hpp>
#include <functional>

namespace cellsim::app {

// The whole command line (argv[0] the program name): the exit status; no exception escapes.
int runCommandLine(int argc, char** argv);

// Each registers its subcommand on `app` and returns the action to run when it was chosen.
std::function<int()> addRunCommand(CLI::App& app);
std::function<int()> addScenesCommand(CLI::App& app);
std::function<int()> addEffectsCommand(CLI::App& app);
std::function<int()> addSweepCommand(CLI::App& app);       // cmd_sweep.cpp
std::function<int()> addSweepStateCommand(CLI::App& app);  // cmd_sweep.cpp
std::function<int()> addBenchCommand(CLI::App& app);       // cmd_bench.cpp
std::function<int()> addCompressCommand(CLI::App& app);    // cmd_compress.cpp
std::function<int()> addBenchAccuracyCommand(CLI::App& bench);  // cmd_bench_accuracy.cpp (a `bench` subcommand)
std::function<int()> addBenchRimCommand(CLI::App& bench, CLI::App*& command);  // cmd_bench_rim.cpp (a `bench` subcommand)
std::function<int()> addValidateCommand(CLI::App& app);    // cmd_validate.cpp
#ifdef CELLSIM_HAVE_RENDER
// `cellsim` with no arguments and no display (main_job.cpp): the default scene to ./cellsim-out/.
int runMainJob(const std::string& scene_name, const std::string& out_dir);
std::function<int()> addRenderCommand(CLI::App& app);   // cmd_render.cpp
std::function<int()> addFigure3Command(CLI::App& app);  // cmd_render.cpp
#endif

}  // namespace cellsim::app
