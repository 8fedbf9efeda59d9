#pragma once
// Lays the fluid out in blocks of four near particles (World::fluid_blocks), so the fused pair pass evaluates
// one particle against four partners at a time from contiguous memory: no gathers, and the four partners'
// sums are added in one vector operation (engine/step/fluid_pair_pass.cpp).
//
// Layout: particles are binned into bands of height w along y and sorted by x within a band (ties by index),
// each band padded to a multiple of four slots, so a block spans about 4 spacings / w by w. A slot s lists
// every block holding a particle in a slot above s within the cutoff (2h + skin, the Verlet list's reach),
// once, in ascending order. The pass masks the lanes that are not partners now (r >= 2h) or not above s, so
// it sums exactly the pairs within 2h, each once.
// The blocks are found straight from the bands (a particle's partners above it lie in its own band, further
// along x, and in the next ceil(cutoff / w) bands, each a window of the band's x order), not from a pair list:
// a function of the positions at the build and the cutoff alone, so a saved state rebuilds the same blocks.
#include <cstdint>
#include <vector>

#include "engine/core/world.hpp"

namespace cellsim {

class PairBlockBuilder {
public:
    // x_m, y_m: fluid positions at the build [m], finite; cutoff_m > 0: the reach of a pair [m];
    // band_height_m > 0 (raised if the fluid spans more than 4 n + 1024 bands). The two halves of the slots
    // (half_slot) are laid out and searched on the two threads of `pool` from WorkerPool::kMinSplit particles.
    void build(const std::vector<double>& x_m, const std::vector<double>& y_m, double cutoff_m, double band_height_m,
               WorkerPool* pool, FluidPairBlocks& out);

    static constexpr std::size_t kMaxReach = 8;  // bands a cutoff may span (the band height is raised to keep it)

private:
    // Blocks above each slot of [s0, s1) within the cutoff, appended to `entries`; entry_start[s] is set to
    // the slot's first entry counted from the start of `entries`.
    void searchSlots(std::size_t s0, std::size_t s1, double cutoff_m, FluidPairBlocks& out,
                     std::vector<std::uint32_t>& entries) const;

    std::vector<std::uint32_t> order_, count_, scratch_;
    std::vector<std::int64_t> band_;
    std::vector<std::size_t> band_first_slot_;  // band b: slots band_first_slot_[b] .. band_first_slot_[b + 1]
    std::vector<double> slot_x_, slot_y_;       // positions in slot order [m]; padding far away
    std::vector<std::uint32_t> lane_entries_[2];
    std::size_t reach_bands_ = 0;  // bands above a slot's own that the cutoff reaches
};

}  // namespace cellsim
