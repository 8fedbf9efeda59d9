#include "app/gui/reference_curves.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace cellsim::app::gui {
namespace {

std::vector<std::string> splitCsvLine(const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ',')) {
        const auto first = cell.find_first_not_of(" \t\r\"");
        const auto last = cell.find_last_not_of(" \t\r\"");
        cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
    }
    return cells;
}

bool parseNumber(const std::string& text, double& value) {
    if (text.empty()) return false;
    char* end = nullptr;
    value = std::strtod(text.c_str(), &end);
    return end && *end == '\0';
}

}  // namespace

ReferenceCurve parseReferenceCsv(const std::string& text, const std::string& label) {
    ReferenceCurve curve;
    curve.label = label;
    std::istringstream in(text);
    std::string line;
    int x_col = -1, a_col = -1;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;  // comments say where the data come from
        const auto cells = splitCsvLine(line);
        if (x_col < 0) {  // the first other line is the header
            for (std::size_t i = 0; i < cells.size(); ++i) {
                if (cells[i] == "X_over_X0") x_col = static_cast<int>(i);
                if (cells[i] == "A_over_A0") a_col = static_cast<int>(i);
            }
            if (x_col < 0 || a_col < 0) return curve;
            continue;
        }
        double x = 0, a = 0;
        if (static_cast<int>(cells.size()) > std::max(x_col, a_col) && parseNumber(cells[x_col], x) &&
            parseNumber(cells[a_col], a)) {
            curve.moisture_ratio.push_back(x);
            curve.area_ratio.push_back(a);
        }
    }
    return curve;
}

std::vector<ReferenceCurve> loadReferenceCurves(const std::string& directory) {
    namespace fs = std::filesystem;
    std::vector<fs::path> files;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(directory, ec))
        if (entry.is_regular_file() && entry.path().extension() == ".csv") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    std::vector<ReferenceCurve> curves;
    for (const auto& file : files) {
        std::ifstream in(file);
        std::stringstream text;
        text << in.rdbuf();
        ReferenceCurve curve = parseReferenceCsv(text.str(), file.stem().string());
        if (!curve.moisture_ratio.empty()) curves.push_back(std::move(curve));
    }
    return curves;
}

}  // namespace cellsim::app::gui
