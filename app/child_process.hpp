#pragma once
// Other programs (gnuplot) started with an argument vector, never through a shell: a folder name with
// quotes, spaces or `$(...)` in it is only ever a name.
#include <filesystem>
#include <string>
#include <vector>

namespace cellsim::app {

// Runs argv[0] (looked up on PATH) with the arguments argv[1..] in the working folder `cwd`, its stdout and
// stderr into `log` (created or truncated); waits for it. Returns its exit status, or -1 when it could not be
// started or was killed by a signal.
int runProgram(const std::vector<std::string>& argv, const std::filesystem::path& cwd, const std::filesystem::path& log);

// gnuplot on `script` in `folder`, its output in folder/gnuplot.log: says "wrote folder/PNG" on stdout, or on
// stderr "COMMAND: gnuplot failed or is missing (see LOG); the CSV and script are written". Returns whether it
// drew.
bool plotWithGnuplot(const std::string& command, const std::filesystem::path& folder, const std::string& script,
                     const std::string& png);

}  // namespace cellsim::app
