# Build-time script: turns one file into a C++ source defining
#   const std::string_view cellsim::render::embedded::<SYMBOL>
# that holds the file's bytes (a terminating NUL follows them, for C APIs).
# Usage: cmake -DINPUT=<file> -DOUTPUT=<file.cpp> -DSYMBOL=<name> -P EmbedFile.cmake
#
# Why escaped string literals rather than a {0x12, ...} initialiser list: GCC compiles a
# 750 KB font as a string literal in well under a second, as an initialiser list it takes
# much longer and much more memory.
if(NOT INPUT OR NOT OUTPUT OR NOT SYMBOL)
  message(FATAL_ERROR "EmbedFile.cmake needs -DINPUT, -DOUTPUT and -DSYMBOL")
endif()

file(READ "${INPUT}" hex HEX)
string(LENGTH "${hex}" hex_length)
math(EXPR byte_count "${hex_length} / 2")
# Every byte becomes \xHH; a following \ always ends the previous escape, so no digits are swallowed.
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "\\\\x\\1" escaped "${hex}")
# Break into lines of 32 bytes (32 * 4 characters) so the file stays viewable.
string(REPEAT "." 128 line_pattern)
string(REGEX REPLACE "(${line_pattern})" "\\1\"\n    \"" escaped "${escaped}")

get_filename_component(input_name "${INPUT}" NAME)
file(WRITE "${OUTPUT}"
"// Generated at build time by render/cmake/EmbedFile.cmake from ${input_name}; do not edit.
#include <string_view>

namespace cellsim::render::embedded {
namespace {
constexpr char k_data[] =
    \"${escaped}\";
}  // namespace
extern const std::string_view ${SYMBOL};
const std::string_view ${SYMBOL}{k_data, ${byte_count}};
}  // namespace cellsim::render::embedded
")
