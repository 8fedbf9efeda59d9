#pragma once
// The reference the fused fluid pair pass (engine/step/fluid_pair_pass.cpp) is compared with: the terms the
// effects registered in World::pair_terms, summed over the stored active pairs (world.fluid_pairs, from the
// neighbour search or test_support.hpp's allFluidPairs) one pair at a time, in list order. It uses the same
// per-pair formulas (engine/effects/fluid_pair_terms.hpp), so it checks the pass's blocks, lanes and SIMD;
// the formulas themselves are checked against hand values and the all-pairs sum of tests/test_fluid_pair_pass.cpp.
#include <cstdint>

#include "engine/core/world.hpp"
#include "engine/effects/fluid_pair_terms.hpp"

namespace cellsim::test {

template <int Mask>
void referencePairSumsMasked(World& world, const FluidPairTerms& terms) {
    using namespace pair_terms;
    constexpr bool C = Mask & kContinuity, P = Mask & kPressure, F = Mask & (kPressure | kViscosity);
    auto& f = world.fluid;
    const auto& p = world.fluid_pairs;
    const Constants k = constantsOf(world, terms);
    for (std::size_t q = 0; q < p.count; ++q) {
        const std::uint32_t a = p.i[q], b = p.j[q];
        const double dvx = f.vx_pred[a] - f.vx_pred[b], dvy = f.vy_pred[a] - f.vy_pred[b];
        double drho_a = 0, drho_b = 0, fx = 0, fy = 0;
        pairTerms<Mask>(k, f.mass[a], f.mass[b], P ? terms.pressure_coeff[a] : 0.0,
                        P ? terms.pressure_coeff[b] : 0.0, f.rho_pred[a], f.rho_pred[b], p.dx[q], p.dy[q], p.r2[q],
                        p.grad[q] * k.inv_H, dvx, dvy, drho_a, drho_b, fx, fy);
        if constexpr (C) {
            f.drho[a] += drho_a;
            f.drho[b] += drho_b;
        }
        if constexpr (F) {
            f.fx[a] += fx;
            f.fy[a] += fy;
            f.fx[b] -= fx;
            f.fy[b] -= fy;
        }
    }
}

// Adds the registered terms to f.drho, f.fx, f.fy.
inline void referencePairSums(World& world, const FluidPairTerms& terms) {
    using Sum = void (*)(World&, const FluidPairTerms&);
    static constexpr Sum table[8] = {&referencePairSumsMasked<0>, &referencePairSumsMasked<1>,
                                     &referencePairSumsMasked<2>, &referencePairSumsMasked<3>,
                                     &referencePairSumsMasked<4>, &referencePairSumsMasked<5>,
                                     &referencePairSumsMasked<6>, &referencePairSumsMasked<7>};
    table[pair_terms::maskOf(terms)](world, terms);
}

}  // namespace cellsim::test
