#pragma once
// A tissue's drying sweep, cell by cell (TISSUE §T4): each cell's X/X0, A/A0, D/D0, P/P0, roundness and
// elongation at a drying state, normalised by that cell's own fresh values (MODEL §4.1), and their mean and
// standard deviation over the cells — the per-cell means with SD bars of a figure-4 chart, as SEM statistics
// of many cells are.
#include <string>
#include <vector>

#include "engine/core/diagnostics.hpp"

namespace cellsim {

// Columns of figure4_cells.csv after `label, cells`: NAME_mean and NAME_sd for each of these.
const std::vector<std::string>& tissueSweepQuantities();

struct CellSpread {
    double mean = 0, sd = 0, min = 0, max = 0;  // over the cells; sd the sample standard deviation (n - 1)
};

struct TissueSweepRow {
    std::string label;
    std::size_t cells = 0;
    std::vector<CellSpread> spread;  // one per tissueSweepQuantities() entry, in order
    const CellSpread& get(const std::string& quantity) const;
};

// One row per state: `states[s]` holds each cell's measurements at state s (measureCells), `fresh` each
// cell's at the fresh reference. Every state must have as many cells as the fresh one.
std::vector<TissueSweepRow> tissueSweepRows(const std::vector<Measurements>& fresh,
                                            const std::vector<std::vector<Measurements>>& states,
                                            const std::vector<std::string>& labels);

std::string tissueFigure4Csv(const std::vector<TissueSweepRow>& rows);

}  // namespace cellsim
