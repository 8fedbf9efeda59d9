// The fused fluid pair pass (engine/step/fluid_pair_pass.cpp) over the pair blocks of four (engine/step/pair_blocks.cpp)
// against an independent all-pairs sum of the same SPH terms written out here from MODEL §2.6, §2.7, §2.9:
// every pair within 2h counted once, none missed, for each kernel, and still so after the particles moved
// (less than half the skin) without a rebuild; and against the stored-pair reference (tests/fluid_pair_reference.hpp)
// over the neighbour search's pair list. The blocks themselves against all pairs within their cutoff.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/step/fluid_pair_pass.hpp"
#include "engine/core/kernel.hpp"
#include "engine/step/neighbour_search.hpp"
#include "engine/step/pair_blocks.hpp"
#include "engine/core/world.hpp"
#include "fluid_pair_reference.hpp"

using namespace cellsim;

namespace {

// Deterministic pseudo-random numbers in [-1, 1).
struct Lcg {
    std::uint64_t s = 12345;
    double next() {
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<double>(s >> 11) / static_cast<double>(1ull << 52) - 1.0;
    }
};

constexpr double kSpacing_m = 1.4e-6;  // about the fresh_cell lattice (N_f = 500 in a 40 um cell)

// A disc of fluid on a jittered square lattice, row by row as engine/scene/setup.cpp lays it out, with velocities,
// densities and pressure terms that vary from particle to particle.
World jitteredDisc(KernelType kernel, int radius_spacings, std::vector<double>& pressure_coeff) {
    World w;
    w.kernel = kernel;
    w.smoothing_length_m = 1.2 * kSpacing_m;
    w.height_m = 100e-6;
    Lcg rng;
    auto& f = w.fluid;
    for (int j = -radius_spacings; j <= radius_spacings; ++j)
        for (int i = -radius_spacings; i <= radius_spacings; ++i) {
            if (i * i + j * j > radius_spacings * radius_spacings) continue;
            f.x.push_back((i + 0.2 * rng.next()) * kSpacing_m);
            f.y.push_back((j + 0.2 * rng.next()) * kSpacing_m);
        }
    const std::size_t n = f.x.size();
    for (auto* v : {&f.vx_pred, &f.vy_pred, &f.rho_pred, &f.mass, &f.drho, &f.fx, &f.fy}) v->assign(n, 0.0);
    pressure_coeff.resize(n);
    for (std::size_t a = 0; a < n; ++a) {
        f.vx_pred[a] = 1e-3 * rng.next();
        f.vy_pred[a] = 1e-3 * rng.next();
        f.rho_pred[a] = 1000.0 * (1.0 + 0.01 * rng.next());
        f.mass[a] = 1000.0 * kSpacing_m * kSpacing_m * w.height_m * (1.0 + 0.05 * rng.next());
        pressure_coeff[a] = f.mass[a] * 2e5 * (1.0 + 0.5 * rng.next()) / (1000.0 * 1000.0);
    }
    w.request.fluid_blocks = true;
    w.request.fluid_pairs = true;  // the stored list too, for the reference
    w.pair_terms.continuity = w.pair_terms.pressure = w.pair_terms.viscosity = true;
    w.pair_terms.pressure_coeff = pressure_coeff.data();
    w.pair_terms.viscosity_Pa_s = 1e-3;
    return w;
}

struct Sums {
    std::vector<double> drho, fx, fy;
    std::size_t pairs = 0;
};

// All pairs a < b with r < 2h, straight from the equations (no list, no blocks).
Sums allPairs(const World& w, const std::vector<double>& mp) {
    const auto& f = w.fluid;
    const std::size_t n = f.size();
    const double h = w.smoothing_length_m, inv_H = 1.0 / w.height_m, eta = w.pair_terms.viscosity_Pa_s;
    Sums s{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n), 0};
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = a + 1; b < n; ++b) {
            const double dx = f.x[a] - f.x[b], dy = f.y[a] - f.y[b], r = std::hypot(dx, dy);
            if (r >= 2.0 * h) continue;
            ++s.pairs;
            const double g = evaluateKernel(w.kernel, r, h).grad_factor;  // grad_a W_ab = g r_ab
            const double dvx = f.vx_pred[a] - f.vx_pred[b], dvy = f.vy_pred[a] - f.vy_pred[b];
            // §2.7: d rho_a/dt = sum_b mu_b v_ab . grad_a W_ab, mu_b = m_b / H.
            s.drho[a] += f.mass[b] * inv_H * (dvx * dx + dvy * dy) * g;
            s.drho[b] += f.mass[a] * inv_H * (dvx * dx + dvy * dy) * g;
            // §2.6: F_a = -sum_b (m_b mp_a + m_a mp_b)/H grad_a W_ab with mp = m (P + p_b)/rho^2.
            const double fp = -(f.mass[b] * mp[a] + f.mass[a] * mp[b]) * inv_H * g;
            // §2.9 (Morris): m_a mu_b (2 eta) r_ab . grad_a W_ab / (rho_a rho_b (r^2 + 0.01 h^2)) v_ab.
            const double fv = f.mass[a] * f.mass[b] * inv_H * 2.0 * eta * r * r * g /
                              (f.rho_pred[a] * f.rho_pred[b] * (r * r + 0.01 * h * h));
            const double fx = fp * dx + fv * dvx, fy = fp * dy + fv * dvy;
            s.fx[a] += fx;
            s.fy[a] += fy;
            s.fx[b] -= fx;
            s.fy[b] -= fy;
        }
    return s;
}

// Largest difference relative to the largest magnitude of the reference: the pass sums the same ~20 terms
// per particle in another order, so they agree to round-off, 1e-12 being a thousand times the ~1e-15 a
// double sum of 20 terms of mixed sign can drift; a pair missed or counted twice changes a sum by ~5 %.
double worstRelative(const std::vector<double>& got, const std::vector<double>& want) {
    double scale = 0, worst = 0;
    for (double v : want) scale = std::max(scale, std::abs(v));
    for (std::size_t a = 0; a < want.size(); ++a) worst = std::max(worst, std::abs(got[a] - want[a]));
    return worst / scale;
}

void checkPassAgainstAllPairs(World& w, const std::vector<double>& mp) {
    auto& f = w.fluid;
    std::fill(f.drho.begin(), f.drho.end(), 0.0);
    std::fill(f.fx.begin(), f.fx.end(), 0.0);
    std::fill(f.fy.begin(), f.fy.end(), 0.0);
    FluidPairPass pass;
    pass.run(w, nullptr);
    const Sums want = allPairs(w, mp);
    CHECK(pass.activePairs() == want.pairs);
    CHECK(worstRelative(f.drho, want.drho) < 1e-12);
    CHECK(worstRelative(f.fx, want.fx) < 1e-12);
    CHECK(worstRelative(f.fy, want.fy) < 1e-12);
    // The stored-pair reference over the search's list (the same per-pair formulas, one pair at a time): the
    // same pairs, and the same sums to the same round-off bound.
    World ref = w;
    for (auto* v : {&ref.fluid.drho, &ref.fluid.fx, &ref.fluid.fy}) std::fill(v->begin(), v->end(), 0.0);
    test::referencePairSums(ref, ref.pair_terms);
    CHECK(ref.fluid_pairs.count == want.pairs);
    CHECK(worstRelative(f.drho, ref.fluid.drho) < 1e-12);
    CHECK(worstRelative(f.fx, ref.fluid.fx) < 1e-12);
    CHECK(worstRelative(f.fy, ref.fluid.fy) < 1e-12);
}

}  // namespace

TEST_CASE("fluid pair pass over blocks of four = all pairs within 2h from the equations, each kernel") {
    for (KernelType k : {KernelType::Quartic, KernelType::CubicSpline, KernelType::WendlandC2}) {
        CAPTURE(kernelName(k));
        std::vector<double> mp;
        World w = jitteredDisc(k, 11, mp);  // 377 particles: bands of 3-19, padded slots in most blocks' rows
        NeighbourSearch search(0.15 * w.smoothing_length_m);
        search.update(w);
        REQUIRE(w.fluid_blocks.slot_particle.size() % FluidPairBlocks::kWidth == 0);
        REQUIRE(w.fluid_blocks.slot_particle.size() > w.fluid.size());  // padding present
        checkPassAgainstAllPairs(w, mp);

        // Move every particle by up to 0.07 h (under half the 0.15 h skin): no rebuild, the same blocks.
        Lcg rng;
        rng.s = 99;
        for (std::size_t a = 0; a < w.fluid.size(); ++a) {
            w.fluid.x[a] += 0.05 * w.smoothing_length_m * rng.next();
            w.fluid.y[a] += 0.05 * w.smoothing_length_m * rng.next();
        }
        const std::uint64_t rebuilds = search.rebuilds();
        search.update(w);
        REQUIRE(search.rebuilds() == rebuilds);
        checkPassAgainstAllPairs(w, mp);
    }
}

TEST_CASE("fluid pair blocks: every particle in one slot, blocks of near particles") {
    std::vector<double> mp;
    World w = jitteredDisc(KernelType::Quartic, 11, mp);
    NeighbourSearch search(0.15 * w.smoothing_length_m);
    search.update(w);
    const auto& b = w.fluid_blocks;
    std::vector<int> seen(w.fluid.size(), 0);
    for (std::uint32_t a : b.slot_particle)
        if (a != FluidPairBlocks::kEmpty) ++seen[a];
    CHECK(std::all_of(seen.begin(), seen.end(), [](int c) { return c == 1; }));
    // A block lies in one band of height 1.25 h and holds four consecutive particles along x: its members
    // are within 1.25 h in y and, at a spacing of h/1.2, within about 4 spacings (3.3 h) in x.
    double widest = 0;
    for (std::size_t s0 = 0; s0 < b.slot_particle.size(); s0 += FluidPairBlocks::kWidth)
        for (std::size_t s = s0; s < s0 + FluidPairBlocks::kWidth; ++s)
            for (std::size_t t = s + 1; t < s0 + FluidPairBlocks::kWidth; ++t) {
                const std::uint32_t p = b.slot_particle[s], q = b.slot_particle[t];
                if (p == FluidPairBlocks::kEmpty || q == FluidPairBlocks::kEmpty) continue;
                CHECK(std::abs(w.fluid.y[p] - w.fluid.y[q]) < 1.25 * w.smoothing_length_m);
                widest = std::max(widest, std::abs(w.fluid.x[p] - w.fluid.x[q]));
            }
    CHECK(widest < 4.0 * w.smoothing_length_m);
}

TEST_CASE("pair blocks found from the bands: every pair within the cutoff, no block without one, the halves, the first lane's reach") {
    std::vector<double> mp;
    const World w = jitteredDisc(KernelType::Quartic, 11, mp);
    const auto& f = w.fluid;
    const double h = w.smoothing_length_m;
    // 2h + 0.3h reaches two bands of 1.25 h; 2h + 20h would reach 18, more than the search holds (kMaxReach),
    // so the builder raises the band height: both must find the same pairs.
    for (double cutoff_m : {2.3 * h, 22.0 * h}) {
        CAPTURE(cutoff_m / h);
        PairBlockBuilder builder;
        FluidPairBlocks b;
        builder.build(f.x, f.y, cutoff_m, 1.25 * h, nullptr, b);
        constexpr std::size_t W = FluidPairBlocks::kWidth;
        auto listed = [&](std::size_t s, std::size_t block) {
            return std::find(b.entry_block.begin() + b.entry_start[s], b.entry_block.begin() + b.entry_start[s + 1],
                             static_cast<std::uint32_t>(block)) != b.entry_block.begin() + b.entry_start[s + 1];
        };
        std::size_t missing = 0, needless = 0, pairs = 0;
        for (std::size_t p = 0; p < f.size(); ++p)
            for (std::size_t q = p + 1; q < f.size(); ++q)
                if (std::hypot(f.x[p] - f.x[q], f.y[p] - f.y[q]) < cutoff_m) {
                    ++pairs;
                    const std::size_t lo = std::min(b.particle_slot[p], b.particle_slot[q]);
                    const std::size_t hi = std::max(b.particle_slot[p], b.particle_slot[q]);
                    if (!listed(lo, hi / W)) ++missing;
                }
        for (std::size_t s = 0; s + 1 < b.entry_start.size(); ++s)
            for (std::uint32_t e = b.entry_start[s]; e < b.entry_start[s + 1]; ++e) {
                bool partner = false;
                for (std::size_t t = W * b.entry_block[e]; t < W * b.entry_block[e] + W; ++t) {
                    const std::uint32_t p = b.slot_particle[s], q = b.slot_particle[t];
                    if (t > s && q != FluidPairBlocks::kEmpty &&
                        std::hypot(f.x[p] - f.x[q], f.y[p] - f.y[q]) < cutoff_m)
                        partner = true;
                }
                if (!partner) ++needless;
            }
        REQUIRE(pairs > 0);
        CHECK(missing == 0);
        CHECK(needless == 0);
        // Slot and particle maps are inverse; half_slot has N_f/2 particles below it.
        std::size_t below = 0;
        for (std::size_t a = 0; a < f.size(); ++a) {
            CHECK(b.slot_particle[b.particle_slot[a]] == a);
            if (b.particle_slot[a] < b.half_slot) ++below;
        }
        CHECK(below == f.size() / 2);
        // first_lane_end: one past the highest slot the first lane's blocks reach, found here from every pair.
        std::size_t reach = b.half_slot;
        for (std::size_t p = 0; p < f.size(); ++p)
            for (std::size_t q = 0; q < f.size(); ++q)
                if (b.particle_slot[p] < b.half_slot && b.particle_slot[q] > b.particle_slot[p] &&
                    std::hypot(f.x[p] - f.x[q], f.y[p] - f.y[q]) < cutoff_m)
                    reach = std::max(reach, (b.particle_slot[q] / W + 1) * W);
        CHECK(b.first_lane_end == reach);
        CHECK(b.first_lane_end > b.half_slot);  // pairs cross the middle of a disc
    }
}
