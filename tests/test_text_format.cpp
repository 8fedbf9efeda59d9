// formatted() (engine/core/text_format.hpp): printf's text in a std::string, whatever its length.
#include <doctest/doctest.h>

#include <string>

#include "engine/core/text_format.hpp"

TEST_CASE("formatted: printf's text, also beyond any fixed buffer") {
    CHECK(cellsim::formatted("%s = %.3f kPa (%d)", "P_T", 301.25, 7) == "P_T = 301.250 kPa (7)");
    CHECK(cellsim::formatted("%s", "").empty());
    const std::string long_text(3000, 'x');  // longer than the 256 and 512 byte buffers it replaces
    CHECK(cellsim::formatted("[%s]", long_text.c_str()) == "[" + long_text + "]");
}
