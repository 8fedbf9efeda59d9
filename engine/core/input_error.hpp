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

}  // namespace cellsim
