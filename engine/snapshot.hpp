#pragma once
// A self-contained, copyable picture of the simulation at one instant.
// The renderer, the app and the file writers see only this, never engine internals.
#include <cstdint>
#include <string>
#include <vector>

namespace cellsim {

struct Snapshot {
    std::uint64_t step = 0;   // steps taken since the scene began
    double time_s = 0.0;      // simulated time since the scene began [s]
    std::string scene_name;   // scene "name" key, for labels

    // Wall beads in ring order (bead k is bonded to k+1, the last to the first).
    std::vector<double> wall_x_m, wall_y_m;
    std::vector<double> wall_tension_N;   // tension of element k -> k+1 [N], > 0 stretched
    double wall_thickness_m = 6e-6;       // drawn band width [m] (MODEL §1.1 t_w)
    // A tissue's rings: ring r holds beads wall_ring_start[r] .. wall_ring_start[r + 1] - 1, each closed on
    // itself (empty: one ring of all the beads).
    std::vector<std::uint32_t> wall_ring_start;
    std::size_t wallRings() const { return wall_ring_start.empty() ? 1 : wall_ring_start.size() - 1; }
    std::size_t wallRingBegin(std::size_t r) const { return wall_ring_start.empty() ? 0 : wall_ring_start[r]; }
    std::size_t wallRingEnd(std::size_t r) const {
        return wall_ring_start.empty() ? wall_x_m.size() : wall_ring_start[r + 1];
    }
    // The bead bonded after k (its ring's first after its last).
    std::size_t wallNext(std::size_t k) const {
        for (std::size_t r = 0; r < wallRings(); ++r)
            if (k + 1 == wallRingEnd(r)) return wallRingBegin(r);
        return k + 1;
    }

    // Fluid (SPH) particles.
    std::vector<double> fluid_x_m, fluid_y_m;
    std::vector<double> fluid_vx_m_s, fluid_vy_m_s;
    std::vector<double> fluid_pressure_Pa;     // P = K(rho/rho0 - 1) [Pa]
    std::vector<double> fluid_density_kg_m3;   // [kg m^-3]
    std::vector<double> fluid_mass_kg;         // full 3-D particle mass [kg]
    double smoothing_length_m = 0.0;           // h [m]
    double particle_spacing_m = 0.0;           // sqrt(mean m/(rho H)): the spacing the particle volumes fill [m]

    // Rigid plates (the rigid_plates effect), drawn as two bars normal to the axis; absent when not engaged.
    bool plates_engaged = false;
    double plate_axis_x = 0, plate_axis_y = 1;       // unit compression axis
    double plate_centre_x_m = 0, plate_centre_y_m = 0;
    double plate_separation_m = 0;                   // plate surface to surface [m]
    double plate_gap_m = 0, plate_strain = 0, plate_force_N = 0;  // mid-line gap [m], strain [1], mean load [N]

    // The round indenter (the probe effect), drawn as a disc; absent when not engaged.
    bool probe_engaged = false;
    double probe_x_m = 0, probe_y_m = 0, probe_radius_m = 0, probe_force_N = 0;

    // Particles a health check flagged (indices into the fluid arrays / wall arrays); drawn highlighted.
    std::vector<std::uint32_t> flagged_fluid, flagged_wall;
    // A tissue's cells (empty for a single cell): fluid particles of cell c are fluid_cell_start[c] ..
    // fluid_cell_start[c + 1] - 1, and its wall is ring c.
    std::vector<std::uint32_t> fluid_cell_start;
    struct CellReadout {
        double moisture_ratio = 1;              // X_i/X0_i: the cell's water over its fresh water (1 without one)
        double turgor_Pa = 0;                   // P_i, the cell's interior mean pressure (MODEL §3.4) [Pa]
        double osmotic_Pa = 0;                  // Pi_i [Pa]
        double area_m2 = 0;                     // the cell's wall polygon area [m^2]
        double centre_x_m = 0, centre_y_m = 0;  // that polygon's centroid [m]
        bool surface = false;                   // the cell has an exposed wall
    };
    std::vector<CellReadout> cells;
    // Lamella bonds between beads of neighbouring rings (indices into the wall arrays), and which have broken.
    std::vector<std::uint32_t> bond_bead_a, bond_bead_b;
    std::vector<std::uint8_t> bond_broken;

    // Scalars for labels and plots.
    double turgor_Pa = 0.0;            // interior volume-weighted mean pressure (MODEL §3.4)
    double osmotic_potential_Pa = 0.0; // Pi [Pa]
    double external_potential_Pa = 0.0;// Psi_e [Pa]
    double permeability_m_Pa_s = 0.0;  // Lp [m Pa^-1 s^-1]
    double fluid_mass_total_kg = 0.0;  // M [kg]
    double moisture_ratio = 1.0;       // X/X0 = M / M_fresh (1 when the scene has no fresh reference)
    double area_m2 = 0.0;              // wall polygon area [m^2]
    double area_ratio = 1.0;           // A/A0 (1 when unknown)
    double dt_s = 0.0;                 // current step [s]
    double dt_limit_s = 0.0;           // stability limit [s]
    bool healthy = true;               // false once a health check failed
    std::string health_message;        // which check failed, for the UI
};

}  // namespace cellsim
