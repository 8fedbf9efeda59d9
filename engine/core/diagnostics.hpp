#pragma once
#include <vector>
// Output metrics of one instant (MODEL §6): geometry of the wall outline, turgor, Young-Laplace pressure,
// mass, energies, water balance, and the health quantities the monitors check.
#include <cstdint>

#include "engine/core/world.hpp"

namespace cellsim {

struct Measurements {
    std::uint64_t step = 0;
    double time_s = 0;
    // Pressures [Pa]
    double turgor_Pa = 0;            // interior volume-weighted mean (MODEL §3.4)
    double turgor_all_Pa = 0;        // all-particle mean, for comparison (§0.4 P1)
    double young_laplace_Pa = 0;     // <T_k> / (R H), R = sqrt(A/pi) (MODEL §3.4, §7.1)
    double osmotic_Pa = 0, external_Pa = 0, potential_gap_Pa = 0;  // Pi, Psi_e, Psi_e - Psi_c
    // Wall
    double mean_tension_N = 0;       // mean element tension <T_k>
    double hoop_strain = 0;          // wall length / rest length - 1
    double max_bond_stretch = 0;     // largest l / l0
    // Geometry [m, m^2]
    double area_m2 = 0, perimeter_m = 0, hull_perimeter_m = 0;
    double d_eq_m = 0, d_feret_m = 0, major_m = 0, minor_m = 0;
    double circularity = 0, roundness = 0, elongation = 0, compactness = 0;  // MODEL §6.1 definitions
    // Fluid
    double mass_kg = 0;              // water in the cell [kg] (fluid mass less any dry-matter share, MODEL §6.2)
    double density_ratio_min = 1, density_ratio_max = 1;  // rho / rho0
    double max_speed_m_s = 0;
    // Energies [J]
    double kinetic_J = 0, wall_elastic_J = 0;
    // Water balance |M - M(0) - integral flux dt| / M (MODEL §6)
    double water_balance_rel = 0;
    // Rigid plates (zero without them)
    double plate_gap_m = 0, plate_strain = 0, plate_force_N = 0, contact_length_m = 0;
    // Health
    int fluid_outside = 0;           // fluid particles outside the wall polygon
    bool wall_self_intersects = false;
    bool finite = true;              // every position, velocity, density is finite
};

// The cell's measurements; for a tissue (more than one cell) the tissue's: per-cell quantities averaged over
// the cells (pressures, tension, strains, geometry), extensive ones summed (water, energies, counts), extremes
// over all cells (speeds, densities, stretch), the water balance of the whole tissue.
Measurements measure(const World& world);
// Each cell's own measurements (one entry for a single cell), with the tissue's water balance.
std::vector<Measurements> measureCells(const World& world);

}  // namespace cellsim
