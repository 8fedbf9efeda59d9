#pragma once
// printf-style formatting into a std::string, for the lines of pages and status text.
#include <string>

namespace cellsim {

// The text printf would print for `format` and its arguments, whatever its length.
std::string formatted(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace cellsim
