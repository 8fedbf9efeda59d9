#pragma once
// CSV tables (a run's stages.csv, the sweep's reference sets, the window's reference curves): a header row,
// then one row per line. Lines starting with '#' are comments; blank lines are skipped. A field may be quoted
// ("a, b" keeps its comma; "" inside quotes is one quote); spaces around a field are dropped. Cells are read as
// text and as numbers: a column of labels stays text, and number() refuses a cell of a number column that is
// not a number with the file, line and column.
#include <cstddef>
#include <string>
#include <vector>

namespace cellsim {

struct CsvTable {
    std::string source;                          // the file it was read from, for messages
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> text;  // each row's cells, unquoted
    std::vector<std::vector<double>> rows;       // the same cells as numbers: NaN where empty or not a number
    std::vector<int> lines;                      // each row's line in the file (from 1)
    int column(const std::string& name) const;   // -1 when absent
    // Row r's number in column c (NaN for an empty cell); a cell that is not a number throws InputError
    // "FILE:LINE: column NAME: 'CELL' is not a number".
    double number(std::size_t r, int c) const;
    // number() of every row in column c: the whole column is numbers or empty cells.
    void requireNumbers(int c) const;
};

// Throws InputError naming `source` and the line: a row with another cell count than the header, an
// unclosed quote, no header row.
CsvTable parseCsv(const std::string& text, const std::string& source);
// parseCsv of the file; InputError when it cannot be read.
CsvTable readCsv(const std::string& path);

}  // namespace cellsim
