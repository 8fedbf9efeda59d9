#include "engine/step/pair_blocks.hpp"

#include <algorithm>
#include <cmath>

#include "engine/core/simd4.hpp"
#include "engine/core/worker_pool.hpp"

namespace cellsim {

namespace {
using simd::f64x4;
using simd::i64x4;
constexpr std::size_t W = FluidPairBlocks::kWidth;
constexpr double kFarAway_m = 1e20;  // padding slots: beyond any cutoff of any real slot
}  // namespace

void PairBlockBuilder::build(const std::vector<double>& x_m, const std::vector<double>& y_m, double cutoff_m,
                             double band_height_m, WorkerPool* pool, FluidPairBlocks& out) {
    const std::size_t n = x_m.size();
    out.half_slot = 0;
    out.first_lane_end = 0;
    if (n == 0) {
        out.slot_particle.clear();
        out.particle_slot.clear();
        out.entry_block.clear();
        out.entry_start.assign(1, 0);
        return;
    }
    // Bands along y, sorted by x within a band: the lattice is laid out row by row (engine/scene/setup.cpp), so the
    // slots follow the particle order closely and the per-step copy into slot order reads memory in runs.
    const auto [ylo, yhi] = std::minmax_element(y_m.begin(), y_m.end());
    const double ymin = *ylo;
    // At most a few bands per particle (any height pairs correctly; a fluid spread thin must not ask for
    // gigabytes of band counters), as the cell grid bounds its cells.
    const double max_bands = 4.0 * static_cast<double>(n) + 1024.0;
    if ((*yhi - ymin) / band_height_m > max_bands) band_height_m = (*yhi - ymin) / max_bands;
    band_height_m = std::max(band_height_m, cutoff_m / static_cast<double>(kMaxReach));  // a reach the search holds
    band_.resize(n);
    std::int64_t bands = 0;
    for (std::size_t a = 0; a < n; ++a) {
        band_[a] = static_cast<std::int64_t>(std::floor((y_m[a] - ymin) / band_height_m));
        bands = std::max(bands, band_[a] + 1);
    }
    const std::size_t nb = static_cast<std::size_t>(bands);
    // Counting sort by band (stable, so by index within a band): band b is order_[count_[b] .. count_[b + 1]).
    count_.assign(nb + 1, 0);
    for (std::size_t a = 0; a < n; ++a) ++count_[static_cast<std::size_t>(band_[a]) + 1];
    for (std::size_t b = 0; b < nb; ++b) count_[b + 1] += count_[b];
    order_.resize(n);
    scratch_.assign(count_.begin(), count_.end() - 1);
    for (std::size_t a = 0; a < n; ++a) order_[scratch_[static_cast<std::size_t>(band_[a])]++] = static_cast<std::uint32_t>(a);
    // Each band padded to whole blocks.
    band_first_slot_.resize(nb + 1);
    band_first_slot_[0] = 0;
    for (std::size_t b = 0; b < nb; ++b)
        band_first_slot_[b + 1] = band_first_slot_[b] + (count_[b + 1] - count_[b] + W - 1) / W * W;
    const std::size_t ns = band_first_slot_[nb];
    // The second half begins at the slot of the (n/2)-th particle in slot order.
    const std::size_t half_band =
        static_cast<std::size_t>(std::upper_bound(count_.begin(), count_.end(), n / 2) - count_.begin()) - 1;
    out.half_slot = band_first_slot_[half_band] + (n / 2 - count_[half_band]);
    reach_bands_ = std::min(kMaxReach, static_cast<std::size_t>(std::ceil(cutoff_m / band_height_m)));

    out.slot_particle.resize(ns);
    out.particle_slot.resize(n);
    out.entry_start.resize(ns + 1);
    slot_x_.resize(ns);
    slot_y_.resize(ns);
    // Lay out the bands (sort each by x, ties by index) in two halves of the bands, then find each half's
    // blocks, then join the halves' entries: each half on the thread that owns those particles elsewhere.
    auto layOut = [&](int lane) {
        const std::size_t b0 = lane == 0 ? 0 : half_band + 1, b1 = lane == 0 ? half_band + 1 : nb;
        for (std::size_t b = b0; b < b1; ++b) {
            const auto first = order_.begin() + count_[b], last = order_.begin() + count_[b + 1];
            std::sort(first, last, [&](std::uint32_t p, std::uint32_t q) {
                return x_m[p] != x_m[q] ? x_m[p] < x_m[q] : p < q;
            });
            std::size_t s = band_first_slot_[b];
            for (auto it = first; it != last; ++it, ++s) {
                out.slot_particle[s] = *it;
                out.particle_slot[*it] = static_cast<std::uint32_t>(s);
                slot_x_[s] = x_m[*it];
                slot_y_[s] = y_m[*it];
            }
            for (; s < band_first_slot_[b + 1]; ++s) {
                out.slot_particle[s] = FluidPairBlocks::kEmpty;
                slot_x_[s] = slot_y_[s] = kFarAway_m;
            }
        }
    };
    WorkerPool::forHalves(pool, n, layOut);
    const std::size_t cut[3] = {0, out.half_slot, ns};
    auto search = [&](int lane) { searchSlots(cut[lane], cut[lane + 1], cutoff_m, out, lane_entries_[lane]); };
    WorkerPool::forHalves(pool, n, search);
    const std::size_t first_half = lane_entries_[0].size();
    out.entry_block.resize(first_half + lane_entries_[1].size());
    out.entry_start[ns] = static_cast<std::uint32_t>(out.entry_block.size());
    auto join = [&](int lane) {
        const std::size_t offset = lane == 0 ? 0 : first_half;
        std::copy(lane_entries_[lane].begin(), lane_entries_[lane].end(),
                  out.entry_block.begin() + static_cast<std::ptrdiff_t>(offset));
        for (std::size_t s = cut[lane]; s < cut[lane + 1]; ++s)
            out.entry_start[s] += static_cast<std::uint32_t>(offset);
    };
    WorkerPool::forHalves(pool, n, join);
    // A slot's blocks are listed in ascending order, so its last entry is the highest it reaches.
    std::size_t reach = 0;
    for (std::size_t s = 0; s < out.half_slot; ++s)
        if (out.entry_start[s + 1] > out.entry_start[s])
            reach = std::max(reach, (static_cast<std::size_t>(out.entry_block[out.entry_start[s + 1] - 1]) + 1) * W);
    out.first_lane_end = std::max(reach, out.half_slot);
}

void PairBlockBuilder::searchSlots(std::size_t s0, std::size_t s1, double cutoff_m, FluidPairBlocks& out,
                                   std::vector<std::uint32_t>& lane_entries) const {
    // Work on a vector held by this thread: the two lanes' vectors share a cache line, and every append
    // writes its end pointer.
    std::vector<std::uint32_t> entries;
    entries.swap(lane_entries);
    entries.clear();
    const double c2 = cutoff_m * cutoff_m;
    const f64x4 c2v = simd::splat(c2);
    const i64x4 lane{0, 1, 2, 3};
    const std::size_t nb = band_first_slot_.size() - 1;
    // Per band above (k = 1 .. reach), the window [lo, hi) of slots with |x_t - x| <= cutoff: as s runs along
    // its band x grows, so both ends only move forward (no search, no unpredictable branches).
    std::size_t lo[kMaxReach + 1] = {}, hi[kMaxReach + 1] = {};
    const std::size_t reach = reach_bands_;
    std::size_t band = nb;  // the band of the previous slot (none yet)
    for (std::size_t s = s0; s < s1; ++s) {
        out.entry_start[s] = static_cast<std::uint32_t>(entries.size());
        if (out.slot_particle[s] == FluidPairBlocks::kEmpty) continue;
        const std::size_t b = static_cast<std::size_t>(band_[out.slot_particle[s]]);
        if (b != band) {
            band = b;
            for (std::size_t k = 0; k <= reach && b + k < nb; ++k) lo[k] = hi[k] = band_first_slot_[b + k];
        }
        const double x = slot_x_[s], y = slot_y_[s];
        for (std::size_t k = 0; k <= reach && b + k < nb; ++k) {
            const std::size_t end = band_first_slot_[b + k] + (count_[b + k + 1] - count_[b + k]);  // real slots
            if (k == 0) {
                lo[0] = s + 1;  // own band: only the slots above s
            } else {
                while (lo[k] < end && slot_x_[lo[k]] < x - cutoff_m) ++lo[k];
            }
            if (hi[k] < lo[k]) hi[k] = lo[k];
            while (hi[k] < end && slot_x_[hi[k]] <= x + cutoff_m) ++hi[k];
            // The window's blocks, four slots at a time (a block never spans two bands: they are padded to
            // whole blocks); a partner is a slot of the window within the cutoff, as one slot at a time.
            const i64x4 lo_v = i64x4{} + static_cast<std::int64_t>(lo[k]);
            const i64x4 hi_v = i64x4{} + static_cast<std::int64_t>(hi[k]);
            for (std::size_t block = lo[k] / W; block * W < hi[k]; ++block) {
                const std::size_t t0 = block * W;
                const f64x4 dx = simd::load(slot_x_.data() + t0) - x, dy = simd::load(slot_y_.data() + t0) - y;
                const i64x4 t = lane + static_cast<std::int64_t>(t0);
                const i64x4 partner = (dx * dx + dy * dy < c2v) & (t >= lo_v) & (t < hi_v);
                if (partner[0] | partner[1] | partner[2] | partner[3])
                    entries.push_back(static_cast<std::uint32_t>(block));
            }
        }
    }
    entries.swap(lane_entries);
}

}  // namespace cellsim
