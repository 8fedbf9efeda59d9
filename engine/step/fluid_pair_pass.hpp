#pragma once
// The fluid pair terms registered in World::pair_terms (continuity density, pressure, Morris viscosity: their
// formulas are in their effects' headers, composed in engine/effects/fluid_pair_terms.hpp), evaluated in one
// loop once per step after the density phase, over the pair blocks of four (engine/step/pair_blocks.hpp): each
// particle against four partners at once, distance, support test and kernel computed in the loop, nothing
// stored per pair.
#include <cstddef>
#include <vector>

#include "engine/core/world.hpp"

namespace cellsim {

class WorkerPool;

// Lanes the slots are cut into: each lane sums into its own accumulators, reduced in lane order, so the
// result is the same for 1 or 2 threads bit for bit. Two lanes for the two cores this runs on; on one thread
// the second lane costs only the slots where the first lane's partners reach into it.
constexpr int kPairLanes = 2;

class FluidPairPass {
public:
    // Adds the registered terms to f.drho, f.fx, f.fy. pool may be null (one thread).
    void run(World& world, WorkerPool* pool);
    std::size_t activePairs() const { return active_; }  // pairs inside 2h in the last run

private:
    std::size_t active_ = 0;
    std::vector<double> packed_;    // inputs in slot order: x, y, vx, vy, m, rho, mp, each one per slot, reused
    // Per lane: drho, fx, fy, one per slot, reused: the first lane's for slots [0, first_lane_end), the
    // second's from the block holding half_slot to the end.
    std::vector<double> first_acc_, second_acc_;
};

}  // namespace cellsim
