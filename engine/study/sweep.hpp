#pragma once
// A drying sweep (figure 4 of the seed paper): one row per drying state, normalised by the fresh steady state
// (MODEL §4.1), straight-line fits against X/X0, and reference data sets to compare with.
#include <map>
#include <string>
#include <vector>

#include "engine/core/csv_table.hpp"

namespace cellsim {

// One state, as read from a stages.csv row (named columns) and normalised by the fresh row.
struct SweepRow {
    std::string label;
    std::map<std::string, double> values;  // figure4.csv columns (X_over_X0, A_over_A0, ...)
    double get(const std::string& column) const;
};

// Columns of figure4.csv, in order.
const std::vector<std::string>& sweepColumns();

// The sweep rows from stages.csv tables: rows whose `sweep_state` column is 1, normalised by the row whose
// `fresh_reference` column is 1 (looked up across all the tables: a per-case sweep has it in one of them).
// A cell of a used column that is not a number is an InputError naming the file, line and column.
std::vector<SweepRow> sweepRows(const std::vector<CsvTable>& stage_tables);

struct LineFit {
    double slope = 0, intercept = 0, r2 = 0;
    int n = 0;
};
// Least squares y = slope x + intercept over the pairs where both are finite; r2 = 1 - SS_res/SS_tot.
LineFit fitLine(const std::vector<double>& x, const std::vector<double>& y);

std::string figure4Csv(const std::vector<SweepRow>& rows);

struct ReferenceSet {
    std::string name;   // file stem
    CsvTable table;
};
// fits.csv: quantity, dataset, slope, intercept, r2, n, for the model and each reference that has the column.
std::string fitsCsv(const std::vector<SweepRow>& rows, const std::vector<ReferenceSet>& references);

}  // namespace cellsim
