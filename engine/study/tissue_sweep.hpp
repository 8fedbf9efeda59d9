#pragma once
// A tissue's drying sweep, cell by cell (TISSUE §T4): each cell's X/X0, A/A0, D/D0, P/P0, roundness and
// elongation at a drying state, normalised by that cell's own fresh values (MODEL §4.1), and their mean and
// standard deviation over the cells — the per-cell means with SD bars of a figure-4 chart, as SEM statistics
// of many cells are — with each cell's soundness metrics (MODEL §4.4) spread over the cells the same way.
#include <string>
#include <vector>

#include "engine/core/diagnostics.hpp"
#include "engine/core/shape_metrics.hpp"

namespace cellsim {

// Columns of figure4_cells.csv after `label, cells`: NAME_mean, NAME_sd, NAME_min, NAME_max for each of these:
// the ratios to the fresh cell, then the soundness metrics as they are (void_fraction, min_lobe_particles,
// fluid_pieces, area_balance: the worst cell is the max, min, max, and the farther of min and max from 1).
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

// One row per state: `states[s]` holds each cell's measurements at state s (measureCells), `shapes[s]` each
// cell's soundness metrics there (measureShape of cellWorld), `fresh` each cell's measurements at the fresh
// reference. Every state must have as many cells as the fresh one.
std::vector<TissueSweepRow> tissueSweepRows(const std::vector<Measurements>& fresh,
                                            const std::vector<std::vector<Measurements>>& states,
                                            const std::vector<std::vector<ShapeMetrics>>& shapes,
                                            const std::vector<std::string>& labels);

std::string tissueFigure4Csv(const std::vector<TissueSweepRow>& rows);

}  // namespace cellsim
