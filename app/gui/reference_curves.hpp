#pragma once
// Measured or published A/A0 against X/X0 points to draw over the live plot (assets/reference/*.csv).
// A file is used when its header names the columns X_over_X0 and A_over_A0; others are skipped.
#include <string>
#include <vector>

namespace cellsim::app::gui {

struct ReferenceCurve {
    std::string label;                   // the file name without .csv
    std::vector<double> moisture_ratio;  // X/X0 [1]
    std::vector<double> area_ratio;      // A/A0 [1]
};

// Rows with an empty cell in either column are skipped; empty when the columns are absent. A cell that is not a
// number, or a malformed line, is an InputError naming `source` (the file; `label` when empty), line and column.
ReferenceCurve parseReferenceCsv(const std::string& text, const std::string& label, const std::string& source = "");
// Every usable *.csv in the directory, sorted by name; nothing (no error) when the directory is absent. A file
// with bad input is left out, with its error on stderr.
std::vector<ReferenceCurve> loadReferenceCurves(const std::string& directory);

}  // namespace cellsim::app::gui
