#pragma once
// The files `cellsim run` writes: timeseries.csv (one row per output interval), stages.csv (one row per
// stage end) and summary.json (final state, budget, effect costs).
#include <memory>
#include <string>
#include <vector>

#include "engine/core/diagnostics.hpp"
#include "engine/core/tissue_readout.hpp"
#include "engine/run/health.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/run/protocol.hpp"
#include "engine/step/simulation.hpp"

namespace cellsim {

class TimeseriesWriter {
public:
    // A tissue's file has the tissue's columns after the cell's (spread over the cells, inner against surface
    // cells, outline, intercellular space, bonds).
    explicit TimeseriesWriter(const std::string& path, bool tissue = false);
    void write(const Measurements& m, const TissueReadout* tissue = nullptr);
    void commit() { file_.commit(); }

private:
    AtomicFile file_;
    bool tissue_ = false;
};

// cells.csv of a tissue: one row per cell per output interval, each cell measured on its own (TISSUE §T4).
class CellsWriter {
public:
    explicit CellsWriter(const std::string& path);
    // X_over_X0 from each cell's fresh water (Protocol::freshCellWater; 1 before the fresh reference).
    void write(const World& world, const std::vector<double>& fresh_cell_water_kg);
    void commit() { file_.commit(); }

private:
    AtomicFile file_;
};

std::string stagesCsv(const std::vector<StageRecord>& records, double height_m);

struct RunInfo {
    double wall_time_s = 0;
    bool steady = false;
    std::string stop_reason;   // "until", "protocol complete", "unstable: ..."
};

std::string summaryJson(const Simulation& sim, const Protocol& protocol, const Measurements& m,
                        const HealthRecord& health, const RunInfo& info);

}  // namespace cellsim
