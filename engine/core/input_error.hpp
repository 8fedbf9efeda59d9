#pragma once
#include <stdexcept>
#include <string>

namespace cellsim {

// Bad input from a user (scene file, --param, state file): the message names the file, line, key, the
// expected type, unit and range. The command line turns it into exit status 2 with nothing written.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// An output file that cannot be written (a folder that is missing or read-only, a full disk): the message names
// the path. The command line turns it into exit status 2.
class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A run that went unstable or failed (a health check, a numerical fault; also a sweep's state run): the message
// carries the diagnosis. The command line turns it into exit status 3.
class RunUnstable : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace cellsim
