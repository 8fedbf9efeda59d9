#pragma once
// The files `cellsim run` writes: timeseries.csv (one row per output interval), stages.csv (one row per
// stage end) and summary.json (final state, budget, effect costs).
#include <memory>
#include <string>
#include <vector>

#include "engine/core/diagnostics.hpp"
#include "engine/run/health.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/run/protocol.hpp"
#include "engine/step/simulation.hpp"

namespace cellsim {

class TimeseriesWriter {
public:
    explicit TimeseriesWriter(const std::string& path);
    void write(const Measurements& m);
    void commit() { file_.commit(); }

private:
    AtomicFile file_;
};

// cells.csv of a tissue: one row per cell per output interval, each cell measured on its own (TISSUE §T4).
class CellsWriter {
public:
    explicit CellsWriter(const std::string& path);
    void write(const World& world);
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
