// The one CSV reader (engine/core/csv_table.hpp): quoted fields, comments, Windows line ends, and errors that
// name the file, line and column.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "engine/core/csv_table.hpp"
#include "engine/core/input_error.hpp"
#include "test_support.hpp"

using namespace cellsim;

namespace {

// The message of the InputError `f` throws ("" when it throws none).
template <class F>
std::string errorOf(F f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("csv: quoted fields keep their commas and doubled quotes, and comments, blank lines and CRLF are skipped") {
    const CsvTable t = parseCsv("# source: a comment\n"
                                "label, X_over_X0 ,A_over_A0\r\n"
                                "\n"
                                "\"dried, 57 C\",0.25,0.4\r\n"
                                "\"say \"\"fresh\"\"\",1, 1 \n"
                                "level,,0.6\n",
                                "refs.csv");
    REQUIRE(t.header.size() == 3);
    CHECK(t.header[1] == "X_over_X0");  // spaces around a field are not part of it
    CHECK(t.column("A_over_A0") == 2);
    CHECK(t.column("absent") == -1);
    REQUIRE(t.text.size() == 3);
    CHECK(t.text[0][0] == "dried, 57 C");
    CHECK(t.text[1][0] == "say \"fresh\"");
    CHECK(t.number(0, 1) == 0.25);
    CHECK(t.number(1, 2) == 1.0);
    CHECK(std::isnan(t.number(2, 1)));  // an empty cell is no value, not an error
    CHECK(std::isnan(t.rows[0][0]));    // a label read as a number
    CHECK(t.rows[0][2] == 0.4);
    CHECK(t.lines == std::vector<int>{4, 5, 6});
}

TEST_CASE("csv: a cell that is not a number names the file, line and column, a short row and an open quote their line") {
    const CsvTable t = parseCsv("X_over_X0,A_over_A0\n1,1\n\n0.5,O.62\n", "my_refs.csv");
    CHECK(t.number(0, 1) == 1.0);
    const std::string bad = errorOf([&] { t.requireNumbers(1); });
    CHECK(bad.find("my_refs.csv:4") == 0);
    CHECK(bad.find("column A_over_A0") != std::string::npos);
    CHECK(bad.find("'O.62'") != std::string::npos);
    CHECK(errorOf([&] { t.requireNumbers(0); }).empty());
    CHECK(errorOf([] { parseCsv("a,b\n1,2\n# note\n3\n", "short.csv"); }).find("short.csv:4: 1 cells, the header has 2") == 0);
    CHECK(errorOf([] { parseCsv("a,b\n\"1,2\n", "open.csv"); }).find("open.csv:2") == 0);
    CHECK(errorOf([] { parseCsv("# only a comment\n", "empty.csv"); }).find("empty.csv: no header row") == 0);
}

TEST_CASE("csv: readCsv reads a file and names it in its errors") {
    const auto path = test::scratchPath("csv_table_test.csv");
    {
        std::ofstream out(path);
        out << "step,label\n1,\"a\"\n2,x\n";
    }
    const CsvTable t = readCsv(path.string());
    CHECK(t.source == path.string());
    CHECK(t.number(1, 0) == 2.0);
    CHECK(errorOf([&] { t.number(1, 1); }).find(path.string() + ":3: column label") == 0);
    std::filesystem::remove(path);
    CHECK(errorOf([&] { readCsv(path.string()); }) == path.string() + ": cannot open");
}
