#pragma once
// The symmetric fluid pair sums that read the same kernel gradient, evaluated in one loop (MODEL §2.6, §2.7,
// §2.9). The effects that own the physics (continuity_density, pressure, morris_viscosity) register their term
// in World::pair_terms when configured; the stepper then runs this pass once per step, after the density phase,
// over the pair blocks of four (engine/pair_blocks.hpp): each particle against four partners at once,
// distance, support test and kernel computed in the loop, nothing stored per pair.
// An effect run on its own (a unit test with hand-made pairs) sums its term alone over the stored active pairs
// with the same per-pair code (sumStoredPairs).
#include <cstddef>
#include <vector>

#include "engine/world.hpp"

namespace cellsim {

class WorkerPool;

// Lanes the slots are cut into: each lane sums into its own accumulators, reduced in lane order, so the
// result is the same for 1 or 2 threads bit for bit. Two lanes for the two cores this runs on; on one thread
// the second lane costs only the slots where the first lane's partners reach into it.
constexpr int kPairLanes = 2;

// Sums the registered terms of world.pair_terms over the stored active pairs (world.fluid_pairs.i/j/dx/...).
void sumStoredPairs(World& world, const FluidPairTerms& terms);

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
