#pragma once
// Checks for the numeric command-line options, applied to the text before CLI11 converts it: a clear reason
// ("not a number", "must be finite", "must be above 0 s", "must be at most ...") instead of a range printed
// with 300 digits, and NaN and infinity refused everywhere.
#include <CLI/CLI.hpp>
#include <string>

namespace cellsim::app {

// A finite number of seconds in (0, max_s].
CLI::Validator positiveSeconds(double max_s);

// The largest simulated time a command accepts [s]: drying a cell to its driest state takes a few ms of
// simulated time; 100 s is 2e10 steps at the default 5e-9 s time step, weeks of wall time.
constexpr double kMaxSimulatedTime_s = 100.0;

}  // namespace cellsim::app

namespace cellsim::app {

// A file the command will read (--load-state, --reference): it exists, is a regular file and can be opened.
// Throws InputError naming the option.
void requireInputFile(const std::string& path, const std::string& option);
// A file the command will write at its end (--save-state, --emit-jobs): its folder exists and is writable and
// the path is not a folder. Checked before the run starts, so a long run never ends on an unwritable path.
void requireOutputFilePath(const std::string& path, const std::string& option);

}  // namespace cellsim::app

namespace cellsim::app {

// An output interval (--every, --vtk-every) of at least one time step: a shorter one would repeat the same
// state. 0 = the output is off. Throws InputError naming the option and the time step.
void requireAtLeastOneStep(double interval_s, double dt_s, const std::string& option);

}  // namespace cellsim::app
