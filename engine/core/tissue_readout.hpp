#pragma once
// A tissue read cell by cell and as a whole (TISSUE §T4): each cell's measurements, its water over its own
// fresh water, and the tissue's spread of them over its cells, inner against surface cells, its outline and
// intercellular space, and its lamella bonds intact and broken.
#include <cstddef>
#include <vector>

#include "engine/core/diagnostics.hpp"
#include "engine/core/world.hpp"

namespace cellsim {

struct CellReading {
    Measurements m;               // the cell measured as a cell of its own (MODEL §6 metrics)
    double moisture_ratio = 1;    // X_i/X0_i: water over the cell's fresh water (1 without a fresh reference)
    double osmotic_Pa = 0;        // Pi_i [Pa]
    double centre_x_m = 0, centre_y_m = 0;  // centroid of the wall polygon [m]
    bool surface = false;         // the cell has an exposed wall
};

// Every cell of the world (one entry for a single cell); fresh_water_kg holds each cell's water at the fresh
// reference (empty: none yet).
std::vector<CellReading> readCells(const World& world, const std::vector<double>& fresh_water_kg);
// Each cell's water [kg], in cell order: what a fresh reference records.
std::vector<double> cellWater(const World& world);

// Mean, sample standard deviation (n - 1; 0 for one value), least and largest of one quantity over cells.
struct Spread {
    double mean = 0, sd = 0, min = 0, max = 0;
};

struct TissueReadout {
    std::size_t cells = 0, surface_cells = 0, inner_cells = 0;
    Spread moisture_ratio, turgor_Pa, area_m2;  // over every cell [1], [Pa], [m^2]
    // Means over the inner and over the surface cells (0 when there are none of the kind).
    double inner_moisture_ratio = 0, surface_moisture_ratio = 0;
    double inner_turgor_Pa = 0, surface_turgor_Pa = 0;
    double inner_area_m2 = 0, surface_area_m2 = 0;
    double outline_area_m2 = 0;         // inside the tissue's outer boundary (engine/core/tissue_outline.hpp)
    double space_area_m2 = 0;           // intercellular space inside it [m^2]
    double space_fraction = 0;          // space / outline [1]
    std::size_t bonds_intact = 0, bonds_broken = 0;
    double max_lamella_strain = 0;      // largest opening (r - r0) / t_ml of an intact bond (TISSUE §T2) [1]
};

TissueReadout readTissue(const World& world, const std::vector<CellReading>& cells);
Spread spreadOf(const std::vector<double>& values);

}  // namespace cellsim
