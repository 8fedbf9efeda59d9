#pragma once
// The one place where what a command throws becomes its exit status and its one message on stderr:
// 0 done, 2 bad input (InputError, or a path the file system refuses), 3 the run went unstable or failed.
#include <functional>
#include <stdexcept>
#include <string>

#include "engine/core/input_error.hpp"  // InputError, OutputError (exit 2), RunUnstable (exit 3)

namespace cellsim::app {

constexpr int kExitOk = 0;
constexpr int kExitInput = 2;     // bad input: nothing was started, or the outputs name what is missing
constexpr int kExitUnstable = 3;  // the run stopped with a diagnosis (health check, numerical fault)

// --check: every input and path checked as for a run, then nothing run and nothing written.
constexpr const char* kCheckHelp = "check every input and path, then exit (0: the command would start) without running or writing";
int checkedOnly(const std::string& command);  // says so on stdout, returns kExitOk

// Runs a command's body; every exception it throws is turned into one line "cellsim COMMAND: ..." on stderr and
// its status. Nothing escapes.
int runCommand(const std::string& command, const std::function<int()>& body);

}  // namespace cellsim::app
