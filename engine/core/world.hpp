#pragma once
// The simulated state, structure-of-arrays, SI units throughout (MODEL §0.3 notation).
// Time levels follow the Liu & Liu leapfrog (MODEL §5.1): positions at step n, velocities and densities at
// half steps, "predicted" fields (v*, rho*) at step n for force evaluation.
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "engine/core/kernel.hpp"

namespace cellsim {

class WorkerPool;

// Wall (DEM) beads in ring order: bead k is bonded to k+1, the last to the first (MODEL §1.2).
struct WallState {
    std::vector<double> x, y;            // position at step n [m]
    std::vector<double> vx, vy;          // velocity at n-1/2 [m/s]
    std::vector<double> vx_pred, vy_pred;// predicted velocity v* at n [m/s]
    std::vector<double> fx, fy;          // total force at n [N]
    std::vector<double> ax_prev, ay_prev;// acceleration of the previous step [m/s^2]
    std::vector<double> rest_length_m;   // rest length of element k -> k+1 [m]
    std::vector<double> tension_N;       // tension of element k -> k+1 [N] (written by wall_spring)
    double bead_mass_kg = 0;             // m_w, equal for all beads (MODEL §1.2)
    bool fixed = false;                  // a fixed ring is never moved (fluid_only scene)
    // A tissue's walls: ring r holds beads ring_start[r] .. ring_start[r + 1] - 1 (empty: one ring of all the
    // beads, the single cell). Set by setRings, which also fills the neighbour tables; derived from the scene,
    // so state files do not carry them.
    std::vector<std::uint32_t> ring_start;
    std::vector<std::uint32_t> next_bead, prev_bead;  // along each ring (empty with one ring)
    std::size_t size() const { return x.size(); }
    std::size_t rings() const { return ring_start.empty() ? 1 : ring_start.size() - 1; }
    std::size_t ringBegin(std::size_t r) const { return ring_start.empty() ? 0 : ring_start[r]; }
    std::size_t ringEnd(std::size_t r) const { return ring_start.empty() ? x.size() : ring_start[r + 1]; }
    // The bead after (before) k on its ring: element k joins k and next(k).
    std::size_t next(std::size_t k) const {
        return next_bead.empty() ? (k + 1 == x.size() ? 0 : k + 1) : next_bead[k];
    }
    std::size_t prev(std::size_t k) const {
        return prev_bead.empty() ? (k == 0 ? x.size() - 1 : k - 1) : prev_bead[k];
    }
    void setRings(std::vector<std::uint32_t> starts);  // starts: first bead of each ring, then N_w
};

// Massless midpoints of wall segments, slaved to the beads (MODEL §1.3). Virtual bead k sits on element k -> k+1.
struct VirtualBeads {
    std::vector<double> x, y, vx, vy;    // [m], [m/s]
    std::vector<double> fx, fy;          // force collected this step [N], split 1/2-1/2 onto beads k, k+1
};

// Fluid (SPH) particles. Masses are full 3-D masses of a prism of height H (MODEL §0.3).
struct FluidState {
    std::vector<double> x, y;              // [m] at n
    std::vector<double> vx, vy;            // [m/s] at n-1/2
    std::vector<double> vx_pred, vy_pred;  // v* [m/s] at n
    std::vector<double> rho, rho_pred;     // density at n-1/2 and predicted at n [kg m^-3]
    std::vector<double> drho, drho_prev;   // d rho/dt at n and n-1 [kg m^-3 s^-1]
    std::vector<double> mass;              // [kg]
    std::vector<double> pressure;          // P = K(rho*/rho0 - 1) at n [Pa] (written by the pressure effect)
    std::vector<double> fx, fy;            // total force at n [N]
    std::vector<double> ax_prev, ay_prev;  // acceleration of the previous step [m/s^2]
    std::vector<std::uint8_t> near_wall;   // 1 when a wall or virtual bead lies within 2h (MODEL §3.4, §0.4 P1)
    // Dry-matter share of each mass [kg], as the mass of water (rho0) that would fill the same volume; empty
    // when the cell holds only water. Written once by the dry_solids effect; water transport never changes it.
    std::vector<double> solid_mass;
    // A tissue's fluids: cell c holds particles cell_start[c] .. cell_start[c + 1] - 1 and cell[a] is a's cell
    // (both empty: one cell). Fluid pairs exist only within a cell (TISSUE §T2). Derived from the scene.
    std::vector<std::uint32_t> cell_start;
    std::vector<std::uint32_t> cell;
    std::size_t size() const { return x.size(); }
    std::size_t cells() const { return cell_start.empty() ? 1 : cell_start.size() - 1; }
    std::size_t cellBegin(std::size_t c) const { return cell_start.empty() ? 0 : cell_start[c]; }
    std::size_t cellEnd(std::size_t c) const { return cell_start.empty() ? x.size() : cell_start[c + 1]; }
    void setCells(std::vector<std::uint32_t> starts);  // starts: first particle of each cell, then N_f
};

// Fluid-fluid pairs: the Verlet list (all pairs within 2h + skin at the last rebuild) and, refreshed every
// step when an effect asks for them (NeighbourRequest::fluid_pairs), the pairs of it that are within 2h now,
// with the kernel evaluated at the current positions; otherwise the active arrays stay empty.
struct FluidPairs {
    std::vector<std::uint32_t> list_i, list_j;   // Verlet list
    std::vector<std::uint32_t> i, j;             // active pairs (i < j), r < 2h: the first `count` entries
    std::size_t count = 0;                       // number of active pairs
    std::vector<double> dx, dy;        // r_ij = r_i - r_j [m]
    std::vector<double> r2;            // |r_ij|^2 [m^2]
    std::vector<double> w, grad;       // W [m^-2] (only when requested) and (dW/dr)/r [m^-4]
};

// The fluid laid out for the fused pair pass (engine/step/pair_blocks.hpp): the fluid particles placed in
// slots, every four consecutive slots a block of near particles (padding slots hold none), and for each slot
// the blocks that hold a partner in a higher slot. Rebuilt when the Verlet list would be.
struct FluidPairBlocks {
    static constexpr std::uint32_t kEmpty = 0xffffffffu;  // padding slot
    static constexpr std::size_t kWidth = 4;              // slots per block
    // A tissue's cells are placed this far apart along x for the pair search and pass (cell c shifted by
    // c times it), beyond any tissue's size plus cutoff, so fluids of two cells are never partners.
    static constexpr double kCellSeparation_m = 1e-2;
    std::vector<std::uint32_t> slot_particle;  // slot -> fluid particle or kEmpty; size a multiple of kWidth
    std::vector<std::uint32_t> entry_start;    // slot s: entry_block[entry_start[s] .. entry_start[s + 1])
    std::vector<std::uint32_t> entry_block;    // block index b, slots kWidth b .. kWidth b + kWidth - 1
    std::vector<std::uint32_t> particle_slot;  // fluid particle -> its slot
    // The pair pass's second lane starts at this slot: the first slot from which the particles in lower slots
    // number at least N_f/2, so the lanes split the particles as the per-particle loops split their indices
    // (the lattice is numbered row by row, as the bands run) and each thread mostly works on its own half.
    std::size_t half_slot = 0;
    // One past the highest slot the first lane's sums reach (its own slots and its partners' blocks), at least
    // half_slot: the second lane's particles that the first lane adds to lie in [half_slot, first_lane_end).
    std::size_t first_lane_end = 0;
};

// Fluid particle to wall centre pairs; centre c < N_w is wall bead c, c >= N_w is virtual bead c - N_w.
// The list holds every pair within max(contact cutoff, 2h) + skin at the last rebuild (2h for the near-wall
// flags); the first force_count of them were within the contact cutoff + skin, the only ones the contact force
// can reach before the next rebuild (all of them when the list is made by hand).
struct ContactPairs {
    std::vector<std::uint32_t> fluid, centre;
    std::uint64_t force_count = ~std::uint64_t{0};
    std::size_t forcePairs() const { return force_count < fluid.size() ? force_count : fluid.size(); }
};

// Non-bonded wall bead pairs (|k - l| >= 2 along the ring).
struct WallPairs {
    std::vector<std::uint32_t> k, l;
};

// What the effects of a scene need from the neighbour search (filled when effects are configured).
struct NeighbourRequest {
    bool fluid_pairs = false;      // the active pairs with their stored geometry and kernel, refreshed every step
    bool fluid_blocks = false;     // the pair blocks of the fused pair pass (found without the list)
    bool contact_pairs = false;
    bool wall_pairs = false;
    bool kernel_values = false;    // W itself (not only its gradient) for every fluid pair
    double contact_cutoff_m = 0;   // fluid to wall centre (also 2h for the near-wall flag)
    double wall_cutoff_m = 0;      // wall bead to wall bead
};

// Terms of the fused fluid pair pass (engine/step/fluid_pair_pass.hpp), registered by the effects that own them.
struct FluidPairTerms {
    bool continuity = false;                 // d rho_a/dt (continuity_density, MODEL §2.7)
    bool pressure = false;                   // symmetric pressure force (pressure, MODEL §2.6)
    const double* pressure_coeff = nullptr;  // m_a (P_a + p_b)/rho_a^2 per particle, set by pressure every step
    bool viscosity = false;                  // Morris laminar viscosity (morris_viscosity, MODEL §2.9)
    double viscosity_Pa_s = 0;               // eta [Pa s]
    bool any() const { return continuity || pressure || viscosity; }
};

// The rigid plates pressing the cell (MODEL §2.4/§2.5 contact law), as the rigid_plates effect last placed and
// measured them; engaged stays false in a scene without them. Kept by that effect with its state (it writes
// them again after a load), so the world's own state format does not carry them.
struct PlateReadings {
    bool engaged = false;            // the plates have been placed against the cell
    double axis_x = 0, axis_y = 1;   // unit compression axis: plate A's inward normal is -axis, plate B's +axis
    double centre_x_m = 0, centre_y_m = 0;  // the point midway between the plates [m]
    double separation_m = 0;         // plate surface to plate surface [m]
    double gap_m = 0;                // between the wall's mid-lines: separation less twice the standoff r0 [m]
    double contact_gap_m = 0;        // the gap when the plates first touched the cell (strain reference) [m]
    double force_a_N = 0, force_b_N = 0;  // load the cell puts on each plate along its normal (pushing out > 0) [N]
    double contact_a_m = 0, contact_b_m = 0;  // contact length on each plate (beads carrying >= half its largest bead load) [m]
    double strain() const { return contact_gap_m > 0 ? 1.0 - gap_m / contact_gap_m : 0.0; }
    double force_N() const { return 0.5 * (force_a_N + force_b_N); }
    double contactLength_m() const { return 0.5 * (contact_a_m + contact_b_m); }
};

// The round indenter (probe effect) as it last was; engaged stays false without it. Kept like PlateReadings.
struct ProbeReadings {
    bool engaged = false;
    double x_m = 0, y_m = 0, radius_m = 0;   // centre and radius [m]
    double force_x_N = 0, force_y_N = 0;     // the force the cell puts on the probe [N]
    double force_N() const { return std::sqrt(force_x_N * force_x_N + force_y_N * force_y_N); }
};

struct World {
    // Constants of the scene (MODEL Appendix A).
    double height_m = 100e-6;              // H, out-of-plane thickness of the slice
    double rest_density_kg_m3 = 1000;      // rho_0
    double wall_thickness_m = 6e-6;        // t_w
    double lamella_thickness_m = 0;        // t_ml between a tissue's neighbouring walls (TISSUE §T1)
    std::vector<std::uint8_t> cell_surface;  // 1 for a tissue's cell with an exposed wall (the outer ring)
    // Middle lamella bonds between beads a < b of two rings (TISSUE §T2): |x_b - x_a| and the slide along a's
    // wall at set-up [m], and whether the bond has broken (lamella_failure). Formed by lamella_bonds and kept
    // with its state (the broken flags with lamella_failure's), so the world's own state format does not
    // carry them.
    struct LamellaBond {
        std::uint32_t a = 0, b = 0;
        double rest_m = 0, slide0_m = 0;
        bool broken = false;
    };
    std::vector<LamellaBond> lamella_bonds;
    // Neighbouring cells i < j of a tissue and the wall length they share, bond count x mean l0 [m] (TISSUE
    // §T3; written by lamella_bonds, empty without it): what cell-to-cell water and surface drying exchange over.
    struct CellContact {
        std::uint32_t i = 0, j = 0;
        double shared_length_m = 0;
    };
    std::vector<CellContact> cell_contacts;
    // cell_contacts from the intact lamella bonds: each pair of rings' bond count x the mean rest length l0.
    void updateCellContacts();
    // Each cell's osmotic potential Pi_i at the last transport step [Pa] (written by osmotic_transport in a
    // tissue, which owns the solute law; read by cell_to_cell_transport).
    std::vector<double> cell_osmotic_potential_Pa;
    double smoothing_length_m = 0;         // h
    double fluid_spacing_m = 0;            // initial lattice spacing Delta
    double dt_s = 5e-9;                    // time step of the coming step [s]
    double dt_prev_s = 5e-9;               // time step of the previous step [s] (differs when dt follows h)
    KernelType kernel = KernelType::Quartic;
    double bulk_modulus_Pa = 20e6;         // K of the equation of state (set by the pressure effect)
    double contact_r0_m = 3e-6;            // wall-fluid contact distance r0 (set by wall_fluid_contact)

    WallState wall;
    VirtualBeads virt;
    FluidState fluid;

    NeighbourRequest request;
    FluidPairTerms pair_terms;
    WorkerPool* pool = nullptr;            // the stepper's threads for per-particle loops (null: one thread)
    FluidPairs fluid_pairs;
    FluidPairBlocks fluid_blocks;
    ContactPairs contact_pairs;
    WallPairs wall_pairs;

    // Clock.
    std::uint64_t step = 0;                // steps taken since the scene began
    double time_s = 0;                     // simulated time since the scene began [s]
    bool first_step = true;                // leapfrog start (MODEL §5.1 step 1)

    // Water bookkeeping (MODEL §3, §6): M(t) - M(0) must equal the integrated flux.
    double initial_fluid_mass_kg = 0;
    double integrated_flux_kg = 0;         // sum of dM over all steps [kg]
    double last_flux_kg_s = 0;             // dM/dt of the last step [kg/s]
    double water_potential_gap_Pa = 0;     // Psi_e - Psi_c of the last transport step [Pa]
    double osmotic_potential_Pa = 0;       // Pi in force at the last transport step [Pa]
    double external_potential_Pa = 0;      // Psi_e in force [Pa]
    double permeability_m_Pa_s = 0;        // Lp in force [m Pa^-1 s^-1]
    bool has_transport = false;

    // Wall stiffness relative to the scene's modulus, s_k(X/X0) of MODEL §4.3 (written by wall_stiffening).
    double wall_modulus_factor = 1.0;

    PlateReadings plates;                  // written by rigid_plates
    ProbeReadings probe;                   // written by probe

    // Energies updated by the effects that own them.
    double wall_elastic_energy_J = 0;      // stored wall energy [J]: cleared with the forces, each wall effect adds

    // The fluid mass [kg], summed as two halves of the particles (WorkerPool::sumHalves: the same bits on any
    // thread count, each half summed by the thread that owns it).
    double fluidMass() const;
    // The water in the cell [kg]: the fluid mass less its dry-matter share (= fluidMass() without dry solids).
    // Moisture X/X0, the van 't Hoff law and the flux act on this mass (MODEL §6.2: X counts water only).
    double waterMass() const;
    std::size_t wallCentres() const { return 2 * wall.size(); }
};

}  // namespace cellsim
