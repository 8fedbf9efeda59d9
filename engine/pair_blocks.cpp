#include "engine/pair_blocks.hpp"

#include <algorithm>
#include <cmath>

namespace cellsim {

void PairBlockBuilder::build(const std::vector<double>& x_m, const std::vector<double>& y_m,
                             const FluidPairs& list, double band_height_m, FluidPairBlocks& out) {
    constexpr std::size_t W = FluidPairBlocks::kWidth;
    const std::size_t n = x_m.size();
    out.slot_particle.clear();
    out.entry_block.clear();
    out.particle_slot.clear();
    out.half_slot = 0;
    if (n == 0) {
        out.entry_start.assign(1, 0);
        return;
    }
    // Bands along y, sorted by x within a band: the lattice is laid out row by row (engine/setup.cpp), so the
    // slots follow the particle order closely and the per-step copy into slot order reads memory in runs.
    const auto [ylo, yhi] = std::minmax_element(y_m.begin(), y_m.end());
    const double ymin = *ylo;
    // At most a few bands per particle (any height pairs correctly; a fluid spread thin must not ask for
    // gigabytes of band counters), as the cell grid bounds its cells.
    const double max_bands = 4.0 * static_cast<double>(n) + 1024.0;
    if ((*yhi - ymin) / band_height_m > max_bands) band_height_m = (*yhi - ymin) / max_bands;
    band_.resize(n);
    std::int64_t bands = 0;
    for (std::size_t a = 0; a < n; ++a) {
        band_[a] = static_cast<std::int64_t>(std::floor((y_m[a] - ymin) / band_height_m));
        bands = std::max(bands, band_[a] + 1);
    }
    // Counting sort by band (stable, so by index within a band), then each band by x (ties by index).
    count_.assign(static_cast<std::size_t>(bands) + 1, 0);
    for (std::size_t a = 0; a < n; ++a) ++count_[static_cast<std::size_t>(band_[a]) + 1];
    for (std::size_t b = 0; b < static_cast<std::size_t>(bands); ++b) count_[b + 1] += count_[b];
    order_.resize(n);
    scratch_.assign(count_.begin(), count_.end() - 1);
    for (std::size_t a = 0; a < n; ++a) order_[scratch_[static_cast<std::size_t>(band_[a])]++] = static_cast<std::uint32_t>(a);
    for (std::size_t b = 0; b < static_cast<std::size_t>(bands); ++b)
        std::sort(order_.begin() + count_[b], order_.begin() + count_[b + 1], [&](std::uint32_t p, std::uint32_t q) {
            return x_m[p] != x_m[q] ? x_m[p] < x_m[q] : p < q;
        });
    auto& particle_slot = out.particle_slot;
    particle_slot.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t a = order_[k];
        if (k > 0 && band_[a] != band_[order_[k - 1]])
            while (out.slot_particle.size() % W) out.slot_particle.push_back(FluidPairBlocks::kEmpty);
        if (k == n / 2) out.half_slot = out.slot_particle.size();
        particle_slot[a] = static_cast<std::uint32_t>(out.slot_particle.size());
        out.slot_particle.push_back(a);
    }
    while (out.slot_particle.size() % W) out.slot_particle.push_back(FluidPairBlocks::kEmpty);
    const std::size_t ns = out.slot_particle.size();

    // Each pair goes to its lower slot as the block of its higher slot: bucket by slot (counting sort), then
    // keep each slot's blocks once, in the order of the list (a stamp per block marks the slot that took it).
    count_.assign(ns + 1, 0);
    const std::size_t np = list.list_i.size();
    pair_low_.resize(np);
    pair_block_.resize(np);
    for (std::size_t q = 0; q < np; ++q) {
        const std::uint32_t sa = particle_slot[list.list_i[q]], sb = particle_slot[list.list_j[q]];
        pair_low_[q] = std::min(sa, sb);
        pair_block_[q] = std::max(sa, sb) / static_cast<std::uint32_t>(W);
        ++count_[pair_low_[q] + 1];
    }
    for (std::size_t s = 0; s < ns; ++s) count_[s + 1] += count_[s];
    scratch_.resize(np);
    out.entry_start.assign(count_.begin(), count_.end());  // fill cursor per slot, rewritten below
    for (std::size_t q = 0; q < np; ++q) scratch_[out.entry_start[pair_low_[q]]++] = pair_block_[q];
    stamp_.assign(ns / W, FluidPairBlocks::kEmpty);
    out.entry_block.reserve(np);
    out.entry_start[0] = 0;
    for (std::size_t s = 0; s < ns; ++s) {
        for (std::uint32_t e = count_[s]; e < count_[s + 1]; ++e) {
            const std::uint32_t b = scratch_[e];
            if (stamp_[b] == s) continue;
            stamp_[b] = static_cast<std::uint32_t>(s);
            out.entry_block.push_back(b);
        }
        out.entry_start[s + 1] = static_cast<std::uint32_t>(out.entry_block.size());
    }
}

}  // namespace cellsim
