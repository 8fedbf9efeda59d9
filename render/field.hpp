#pragma once
// Per-particle values of the chosen Field, and the unit they are shown in.
#include <string>
#include <vector>

#include "engine/snapshot.hpp"
#include "render/render_options.hpp"

namespace cellsim::render {

// One value per fluid particle, in the field's SI unit (Pa, kg/m³, m/s, kg).
// Missing entries (a short array in the snapshot) read as 0.
std::vector<double> fieldValues(const Snapshot& snapshot, Field field);

struct FieldUnit {
    std::string quantity;   // "pressure"
    std::string unit;       // "kPa"
    double si_per_unit = 1; // shown value = SI value / si_per_unit
};

// Pressure is always kPa (like the turgor readout) and density kg/m³; speed and mass get the SI
// prefix that puts max_abs_si in [1, 1000) so tick labels stay short.
FieldUnit fieldUnit(Field field, double max_abs_si);

}  // namespace cellsim::render
