#pragma once
// Cell-list neighbour search with a Verlet skin (never all pairs for the fluid).
// The lists hold every pair within cutoff + skin; they are rebuilt when any particle has moved more than
// skin/2 since the last build, so no pair inside the cutoff can be missing in between.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/step/pair_blocks.hpp"
#include "engine/core/state_archive.hpp"
#include "engine/core/world.hpp"

namespace cellsim {

// A state the search cannot index: a non-finite position, or a particle flung far outside the cell.
struct NumericalFault : std::runtime_error {
    NumericalFault(const std::string& what, std::vector<std::uint32_t> fluid, std::vector<std::uint32_t> wall)
        : std::runtime_error(what), fluid_particles(std::move(fluid)), wall_beads(std::move(wall)) {}
    std::vector<std::uint32_t> fluid_particles, wall_beads;
};

class NeighbourSearch {
public:
    explicit NeighbourSearch(double skin_m) : skin_m_(skin_m) {}

    // Rebuilds the lists if needed, then refreshes the per-pair geometry and kernel values, the virtual
    // bead positions and the near-wall flags. Call once per step after the predictor.
    void update(World& world);

    void forceRebuild() { valid_ = false; }
    std::uint64_t rebuilds() const { return rebuilds_; }
    // The lists' reference positions (the lists live in the world); loading also rebuilds world.fluid_blocks
    // from the reference positions, as the build did.
    void serialize(StateArchive& ar, World& world);
    double skin() const { return skin_m_; }

private:
    void rebuild(World& world);
    // Whether a bead or particle moved more than skin/2 since the build; with flag_near_wall, each thread also
    // sets the near-wall flags of its half of the fluid from the current lists (where it found none moved).
    bool movedTooFar(World& world, bool flag_near_wall);
    static bool splitNearWall(const World& world);  // the near-wall flags set by halves on two threads
    void flagNearWallHalf(World& world, int half) const;
    void buildFluidPairs(World& world, double cutoff_m);
    void buildContactPairs(World& world, double cutoff_m, double force_cutoff_m);
    void buildWallPairs(World& world, double cutoff_m);
    void buildFluidBlocks(World& world);
    void refreshFluidPairs(World& world) const;
    void refreshNearWall(World& world);

    double skin_m_;
    bool valid_ = false;
    std::uint64_t rebuilds_ = 0;
    double built_h_m_ = 0;
    std::vector<double> fluid_x0_, fluid_y0_, wall_x0_, wall_y0_;  // positions at the last build
    std::vector<double> separated_x_;  // a tissue's fluid x with each cell shifted (FluidPairBlocks)

    // Cell grid of fluid particles (counting sort), reused between builds to avoid allocation.
    double grid_x0_ = 0, grid_y0_ = 0, cell_m_ = 0;
    int nx_ = 0, ny_ = 0;
    std::vector<std::uint32_t> cell_start_, cell_particles_, particle_cell_;
    // Each lane's contact pairs (within the force cutoff, and beyond it) and wall pairs, joined in order.
    struct ContactLane {
        std::vector<std::uint32_t> force_fluid, force_centre, near_fluid, near_centre;
    };
    ContactLane contact_lane_[2];
    std::vector<std::uint32_t> wall_lane_k_[2], wall_lane_l_[2], wall_found_[2];
    // Cell grid of the wall beads for the wall pairs, reused between builds.
    std::vector<std::uint32_t> wall_cell_start_, wall_cell_beads_, wall_bead_cell_;
    PairBlockBuilder block_builder_;
    // The contact pairs (fluid particle, centre) of each half of the fluid, so that each thread flags its half
    // from its own pairs instead of every thread reading the whole list; taken from the list after each
    // rebuild or load.
    struct NearPair {
        std::uint32_t fluid, centre;
    };
    std::vector<NearPair> near_pairs_[2];
    std::vector<std::uint32_t> near_always_[2];  // each half's particles within 2h of a centre until the rebuild
    std::vector<std::uint8_t> near_mark_;        // scratch of the split, all zero between splits
    void splitNearPairs(const World& world, int half);
    bool near_pairs_stale_ = true;
};

// Recomputes virtual bead positions and velocities (midpoints of the segments, MODEL §1.3) from v*.
void updateVirtualBeads(World& world);

}  // namespace cellsim
