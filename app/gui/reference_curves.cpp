#include "app/gui/reference_curves.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/core/csv_table.hpp"
#include "engine/core/input_error.hpp"

namespace cellsim::app::gui {

ReferenceCurve parseReferenceCsv(const std::string& text, const std::string& label, const std::string& source) {
    ReferenceCurve curve;
    curve.label = label;
    const CsvTable t = parseCsv(text, source.empty() ? label : source);  // '#' comments say where the data come from
    const int x_col = t.column("X_over_X0"), a_col = t.column("A_over_A0");
    if (x_col < 0 || a_col < 0) return curve;
    for (std::size_t r = 0; r < t.text.size(); ++r) {
        const double x = t.number(r, x_col), a = t.number(r, a_col);
        if (std::isnan(x) || std::isnan(a)) continue;  // a point without its moisture or its area is not drawn
        curve.moisture_ratio.push_back(x);
        curve.area_ratio.push_back(a);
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
        std::ifstream in(file, std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        try {
            ReferenceCurve curve = parseReferenceCsv(text.str(), file.stem().string(), file.string());
            if (!curve.moisture_ratio.empty()) curves.push_back(std::move(curve));
        } catch (const InputError& e) {  // the window opens without this file's curve, and says why
            std::fprintf(stderr, "cellsim gui: reference curve not drawn: %s\n", e.what());
        }
    }
    return curves;
}

}  // namespace cellsim::app::gui
