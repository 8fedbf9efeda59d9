#pragma once
// Regroups the fluid Verlet list into blocks of four near particles (World::fluid_blocks), so the fused pair
// pass evaluates one particle against four partners at a time from contiguous memory: no gathers, and the
// four partners' sums are added in one vector operation (engine/fluid_pair_pass.cpp).
//
// Layout: particles are binned into bands of height w along y and sorted by x within a band (ties by index),
// each band padded to a multiple of four slots, so a block spans about 4 spacings / w by w. A slot
// s lists every block holding a Verlet partner in a slot above s, once. The pass masks the lanes that are not
// partners now (r >= 2h) or not above s, so it sums exactly the pairs within 2h, each once.
// A function of the positions at the build and the list alone: a saved state rebuilds the same blocks.
#include <cstdint>
#include <vector>

#include "engine/world.hpp"

namespace cellsim {

class PairBlockBuilder {
public:
    // x_m, y_m: fluid positions when the list was built [m], finite; band_height_m > 0 (raised if the fluid
    // spans more than 4 n + 1024 bands).
    void build(const std::vector<double>& x_m, const std::vector<double>& y_m, const FluidPairs& list,
               double band_height_m, FluidPairBlocks& out);

private:
    std::vector<std::uint32_t> order_, count_, scratch_, stamp_, pair_low_, pair_block_;
    std::vector<std::int64_t> band_;
};

}  // namespace cellsim
