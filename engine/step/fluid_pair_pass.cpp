#include "engine/step/fluid_pair_pass.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <utility>

#include "engine/core/kernel.hpp"
#include "engine/core/simd4.hpp"
#include "engine/core/worker_pool.hpp"
#include "engine/effects/fluid_pair_terms.hpp"

namespace cellsim {

namespace {

using simd::f64x4;
using simd::i64x4;
using namespace pair_terms;

// ---- Blocks: slots [s0, s1), each against its blocks of four; lanes that are not a partner within 2h in a
// higher slot get g = 0, so they add exactly +0. The outputs hold slots from `base` on (slot s at s - base).
// Returns the pairs within 2h.

template <KernelType K, int Mask>
std::size_t blockRange(const FluidPairBlocks& blocks, const KernelEvaluator& kernel_ref, double support2_m2,
                       const Constants& k_ref, const Inputs& in_ref, const Outputs& out_ref, std::size_t base,
                       std::size_t s0, std::size_t s1) {
    constexpr bool C = Mask & 1, P = Mask & 2, V = Mask & 4;
    // Local copies: a store through out.* could alias a double behind a reference, so the compiler would reload
        // every pointer and constant at each block; these stay in registers.
    const KernelEvaluator kernel = kernel_ref;
    const Constants k = k_ref;
    const Inputs in = in_ref;
    const Outputs out = out_ref;
    constexpr std::size_t W = FluidPairBlocks::kWidth;
    const std::uint32_t* start = blocks.entry_start.data();
    const std::uint32_t* block = blocks.entry_block.data();
    const f64x4 support2 = simd::splat(support2_m2), inv_H = simd::splat(k.inv_H);
    const f64x4 zero{};
    const i64x4 lane{0, 1, 2, 3};
    i64x4 active{};
    for (std::size_t s = s0; s < s1; ++s) {
        if (start[s] == start[s + 1]) continue;
        const double xa = in.x[s], ya = in.y[s], ma = in.m[s];
        const double vxa = C || V ? in.vx[s] : 0.0, vya = C || V ? in.vy[s] : 0.0;
        const double rhoa = V ? in.rho[s] : 1.0, mpa = P ? in.mp[s] : 0.0;
        const i64x4 self{static_cast<std::int64_t>(s), static_cast<std::int64_t>(s), static_cast<std::int64_t>(s),
                         static_cast<std::int64_t>(s)};
        f64x4 drho_a{}, fx_a{}, fy_a{};
        for (std::uint32_t e = start[s]; e < start[s + 1]; ++e) {
            const std::size_t j0 = static_cast<std::size_t>(block[e]) * W;
            const f64x4 dx = xa - simd::load(in.x + j0), dy = ya - simd::load(in.y + j0);
            const f64x4 r2 = dx * dx + dy * dy;
            const i64x4 partner = (r2 < support2) & ((lane + static_cast<std::int64_t>(j0)) > self);
            // The mask goes on 1/H, off the square-root chain; other lanes get g = +0 exactly.
            const f64x4 g = kernel.gradFactor<K>(simd::sqrt(r2), r2) * simd::keep(partner, inv_H);
            active -= partner;  // true lanes are -1
            const f64x4 dvx = C || V ? vxa - simd::load(in.vx + j0) : zero;
            const f64x4 dvy = C || V ? vya - simd::load(in.vy + j0) : zero;
            const f64x4 mb = simd::load(in.m + j0);
            const f64x4 rhob = V ? simd::load(in.rho + j0) : zero + 1.0;
            const f64x4 mpb = P ? simd::load(in.mp + j0) : zero;
            f64x4 dra = zero, drb = zero, fx = zero, fy = zero;
            pairTerms<Mask>(k, ma, mb, mpa, mpb, rhoa, rhob, dx, dy, r2, g, dvx, dvy, dra, drb, fx, fy);
            if constexpr (C) {
                drho_a += dra;
                simd::store(out.drho + (j0 - base), simd::load(out.drho + (j0 - base)) + drb);
            }
            if constexpr (P || V) {
                fx_a += fx;
                fy_a += fy;
                simd::store(out.fx + (j0 - base), simd::load(out.fx + (j0 - base)) - fx);
                simd::store(out.fy + (j0 - base), simd::load(out.fy + (j0 - base)) - fy);
            }
        }
        if constexpr (C) out.drho[s - base] += simd::sum(drho_a);
        if constexpr (P || V) {
            out.fx[s - base] += simd::sum(fx_a);
            out.fy[s - base] += simd::sum(fy_a);
        }
    }
    return static_cast<std::size_t>(simd::sum(active));
}

using BlockFn = std::size_t (*)(const FluidPairBlocks&, const KernelEvaluator&, double, const Constants&,
                                const Inputs&, const Outputs&, std::size_t, std::size_t, std::size_t);

template <KernelType K, std::size_t... M>
constexpr std::array<BlockFn, 8> blockTable(std::index_sequence<M...>) {
    return {&blockRange<K, static_cast<int>(M)>...};
}

BlockFn selectBlockFn(KernelType k, int mask) {
    static constexpr auto quartic = blockTable<KernelType::Quartic>(std::make_index_sequence<8>{});
    static constexpr auto cubic = blockTable<KernelType::CubicSpline>(std::make_index_sequence<8>{});
    static constexpr auto wendland = blockTable<KernelType::WendlandC2>(std::make_index_sequence<8>{});
    switch (k) {
    case KernelType::CubicSpline: return cubic[static_cast<std::size_t>(mask)];
    case KernelType::WendlandC2: return wendland[static_cast<std::size_t>(mask)];
    case KernelType::Quartic: break;
    }
    return quartic[static_cast<std::size_t>(mask)];
}

}  // namespace

void FluidPairPass::run(World& world, WorkerPool* pool) {
    const FluidPairTerms& t = world.pair_terms;
    auto& f = world.fluid;
    const FluidPairBlocks& blocks = world.fluid_blocks;
    const std::size_t ns = blocks.slot_particle.size();
    if (blocks.entry_start.size() != ns + 1 || ns < f.size() || blocks.particle_slot.size() != f.size() ||
        blocks.half_slot > ns || blocks.first_lane_end < blocks.half_slot || blocks.first_lane_end > ns)
        throw std::logic_error("fluid pair pass: the pair blocks were not built for these particles");
    const int mask = pair_terms::maskOf(t);

    // Inputs in slot order; padding slots sit far away (every lane against them is masked) with zero mass.
    constexpr double kFarAway_m = 1e20;
    packed_.resize(7 * ns);
    double* px = packed_.data();
    double *py = px + ns, *pvx = py + ns, *pvy = pvx + ns, *pm = pvy + ns, *prho = pm + ns, *pmp = prho + ns;
    // Each lane sums into its own arrays (drho, fx, fy, indexed by slot), reduced in lane order below, so 1 or
    // 2 threads give the same bits. The first lane writes only below first_lane_end, the second only from
    // half_slot on, so each array is cleared (and read back) only there: half the memory traffic of two
    // full-length sets. Every sum starts at +0 and never becomes -0, so adding a lane's untouched +0 changes
    // no bit and is skipped.
    static_assert(kPairLanes == 2, "the lanes are the two halves of the particles");
    // The second lane's arrays start at the block that holds half_slot: a slot's own block may be listed (it
    // holds partners above it), so the lane writes (+0 for slots below half_slot) from that block's start.
    constexpr std::size_t W = FluidPairBlocks::kWidth;
    const std::size_t half = blocks.half_slot, first_end = blocks.first_lane_end, base = half / W * W;
    const std::size_t second_len = ns - base;
    first_acc_.resize(3 * first_end);
    second_acc_.resize(3 * second_len);
    // The lanes split the slots at half_slot, where the per-particle loops split the particles (N_f/2): each
    // thread copies and clears the slots of the particles it owns in the other loops of the step, and the
    // first lane's sums that reach past half_slot, which it writes.
    const std::array<std::size_t, kPairLanes + 1> cut{0, half, ns};
    const bool separated = !f.cell.empty();  // a tissue: each cell's fluid shifted as the blocks were built
    WorkerPool::forHalves(pool, f.size(), [&](int l) {
        const std::size_t s0 = cut[static_cast<std::size_t>(l)], s1 = cut[static_cast<std::size_t>(l) + 1];
        if (l == 0) std::fill(first_acc_.begin(), first_acc_.end(), 0.0);
        else std::fill(second_acc_.begin(), second_acc_.end(), 0.0);
        for (std::size_t s = s0; s < s1; ++s) {
            const std::uint32_t a = blocks.slot_particle[s];
            if (a == FluidPairBlocks::kEmpty) {
                px[s] = py[s] = kFarAway_m;
                pvx[s] = pvy[s] = pm[s] = pmp[s] = 0.0;
                prho[s] = 1.0;
                continue;
            }
            px[s] = separated ? f.x[a] + FluidPairBlocks::kCellSeparation_m * f.cell[a] : f.x[a];
            py[s] = f.y[a];
            pvx[s] = f.vx_pred[a];
            pvy[s] = f.vy_pred[a];
            pm[s] = f.mass[a];
            prho[s] = f.rho_pred[a];
            pmp[s] = t.pressure_coeff ? t.pressure_coeff[a] : 0.0;
        }
    });
    const Inputs in{px, py, pvx, pvy, pm, prho, pmp};
    const Constants k = constantsOf(world, t);
    const KernelEvaluator kernel(world.kernel, world.smoothing_length_m);
    const double support2 = 4.0 * world.smoothing_length_m * world.smoothing_length_m;
    const BlockFn range = selectBlockFn(world.kernel, mask);

    std::array<std::size_t, kPairLanes> active{};
    auto lane = [&](int l) {
        const std::size_t len = l == 0 ? first_end : second_len;
        double* acc = l == 0 ? first_acc_.data() : second_acc_.data();
        active[static_cast<std::size_t>(l)] =
            range(blocks, kernel, support2, k, in, {acc, acc + len, acc + 2 * len}, l == 0 ? 0 : base,
                  cut[static_cast<std::size_t>(l)], cut[static_cast<std::size_t>(l) + 1]);
    };
    // The pass itself pays on two threads from a few hundred particles (~20 pairs each), unlike the copies.
    WorkerPool::forHalves(pool, f.size(), lane, 0);

    // Reduce in lane order, back to particle order, split over the particles like every per-particle loop.
    WorkerPool::forRanges(pool, f.size(), [&](std::size_t a0, std::size_t a1) {
        const double *d0 = first_acc_.data(), *x0 = d0 + first_end, *y0 = x0 + first_end;
        const double *d1 = second_acc_.data(), *x1 = d1 + second_len, *y1 = x1 + second_len;
        for (std::size_t a = a0; a < a1; ++a) {
            const std::size_t s = blocks.particle_slot[a];
            double drho, fx, fy;
            if (s < half) {
                drho = d0[s];
                fx = x0[s];
                fy = y0[s];
            } else {
                const std::size_t q = s - base;
                drho = d1[q];
                fx = x1[q];
                fy = y1[q];
                if (s < first_end) {  // in lane order: the first lane's sum, then the second's
                    drho = d0[s] + drho;
                    fx = x0[s] + fx;
                    fy = y0[s] + fy;
                }
            }
            if (mask & 1) f.drho[a] += drho;
            if (mask & 6) {
                f.fx[a] += fx;
                f.fy[a] += fy;
            }
        }
    });
    active_ = 0;
    for (std::size_t a : active) active_ += a;
}

}  // namespace cellsim
