#include "engine/core/csv_table.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "engine/core/input_error.hpp"

namespace cellsim {

namespace {

std::string where(const std::string& source, int line) { return source + ":" + std::to_string(line); }

// Surrounding spaces, tabs and a Windows line end's \r are not part of an unquoted field.
std::string trimmed(const std::string& s) {
    const auto first = s.find_first_not_of(" \t\r");
    if (first == std::string::npos) return "";
    return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

// One line's fields: commas inside quotes and doubled quotes ("") are kept; the quotes themselves are not.
std::vector<std::string> splitLine(const std::string& line, const std::string& source, int lineno) {
    std::vector<std::string> cells;
    std::string before, quoted, after;  // a field: text before its quotes, inside them, after them
    bool in_quotes = false, had_quotes = false;
    auto finish = [&] {
        cells.push_back(trimmed(before) + quoted + trimmed(after));
        before.clear(), quoted.clear(), after.clear();
        had_quotes = false;
    };
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (in_quotes) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') quoted += '"', ++i;
            else if (c == '"') in_quotes = false;
            else quoted += c;
        } else if (c == '"') {
            in_quotes = had_quotes = true;
        } else if (c == ',') {
            finish();
        } else {
            (had_quotes ? after : before) += c;
        }
    }
    if (in_quotes) throw InputError(where(source, lineno) + ": a quoted field is not closed on its line");
    finish();
    return cells;
}

// The cell as a number; false when it is not one (strtod's whole text, spaces around it allowed).
bool toNumber(const std::string& cell, double& value) {
    const std::string t = trimmed(cell);
    if (t.empty()) return false;
    char* end = nullptr;
    value = std::strtod(t.c_str(), &end);
    return end && *end == '\0';
}

}  // namespace

int CsvTable::column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return static_cast<int>(i);
    return -1;
}

double CsvTable::number(std::size_t r, int c) const {
    const std::string& cell = text.at(r).at(static_cast<std::size_t>(c));
    if (trimmed(cell).empty()) return NAN;
    double v = 0;
    if (!toNumber(cell, v))
        throw InputError(where(source, lines.at(r)) + ": column " + header[static_cast<std::size_t>(c)] + ": '" +
                         cell + "' is not a number (expected a decimal number, or an empty cell for none)");
    return v;
}

void CsvTable::requireNumbers(int c) const {
    for (std::size_t r = 0; r < text.size(); ++r) number(r, c);
}

CsvTable parseCsv(const std::string& input, const std::string& source) {
    CsvTable t;
    t.source = source;
    std::istringstream in(input);
    std::string line;
    int lineno = 0;
    while (std::getline(in, line)) {
        ++lineno;
        if (trimmed(line).empty() || line[0] == '#') continue;
        std::vector<std::string> cells = splitLine(line, source, lineno);
        if (t.header.empty()) {
            t.header = cells;
            continue;
        }
        if (cells.size() != t.header.size())
            throw InputError(where(source, lineno) + ": " + std::to_string(cells.size()) + " cells, the header has " +
                             std::to_string(t.header.size()));
        std::vector<double> row;
        for (const auto& c : cells) {
            double v = NAN;
            row.push_back(toNumber(c, v) ? v : NAN);
        }
        t.rows.push_back(std::move(row));
        t.text.push_back(std::move(cells));
        t.lines.push_back(lineno);
    }
    if (t.header.empty()) throw InputError(source + ": no header row");
    return t;
}

CsvTable readCsv(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw InputError(path + ": cannot be read");
    return parseCsv(text.str(), path);
}

}  // namespace cellsim
