#pragma once
// The compression study (docs/compression.md): a scene whose stages press the cell between the rigid plates at
// several moisture levels. Every measurement taken with the plates engaged is one row; a level is one contact
// (from the plates' placement to their withdrawal), labelled by the stage that placed them and by the cell's
// X/X0 at that moment.
#include <functional>
#include <string>
#include <vector>

#include "engine/run/runner.hpp"

namespace cellsim {

struct CompressionRow {
    int level = 0;                  // 0, 1, ... in the order of contact
    double x_over_x0 = 1;           // moisture when the plates touched [1]
    bool loading = true;            // the stage that placed the plates (false: the release after it)
    double t_s = 0, gap_m = 0, strain = 0, plate_force_N = 0, turgor_Pa = 0, contact_length_m = 0, area_m2 = 0,
           perimeter_m = 0, wall_elastic_J = 0;
};

struct CompressionLevel {
    std::string label;              // the stage label up to its first ':' ("X/X0 = 0.6")
    double x_over_x0 = 1;
    double contact_gap_m = 0;       // the gap at first contact (strain 0) [m]
};

struct CompressionStudy {
    std::vector<CompressionLevel> levels;
    std::vector<CompressionRow> rows;
    std::vector<StageRecord> stages;
    bool healthy = true;
    std::string failure;            // the health report when it stopped early
};

// Runs the scene to its protocol end. `progress` (may be empty) gets the fraction of stages done and a note.
CompressionStudy runCompressionStudy(Scene scene, const std::function<void(double, const std::string&)>& progress = {});

// compression.csv: level, label, X_over_X0, loading, then t_s, gap_m, strain, plate_force_N, turgor_Pa,
// contact_length_m, area_m2, perimeter_m, wall_elastic_J (SI units).
std::string compressionCsv(const CompressionStudy& study);

}  // namespace cellsim
