#include "engine/effects/fluid_pair_terms.hpp"

#include <array>
#include <utility>

namespace cellsim {

namespace {

using namespace pair_terms;

template <int Mask>
void storedPairs(const FluidPairs& p, const Constants& k, const Inputs& in, const Outputs& out) {
    constexpr bool C = Mask & kContinuity, P = Mask & kPressure;
    for (std::size_t q = 0; q < p.count; ++q) {
        const std::uint32_t a = p.i[q], b = p.j[q];
        const double dvx = in.vx[a] - in.vx[b], dvy = in.vy[a] - in.vy[b];
        double drho_a = 0, drho_b = 0, fx = 0, fy = 0;
        pairTerms<Mask>(k, in.m[a], in.m[b], P ? in.mp[a] : 0.0, P ? in.mp[b] : 0.0, in.rho[a], in.rho[b], p.dx[q],
                        p.dy[q], p.r2[q], p.grad[q] * k.inv_H, dvx, dvy, drho_a, drho_b, fx, fy);
        if constexpr (C) {
            out.drho[a] += drho_a;
            out.drho[b] += drho_b;
        }
        if constexpr (Mask & (kPressure | kViscosity)) {
            out.fx[a] += fx;
            out.fy[a] += fy;
            out.fx[b] -= fx;
            out.fy[b] -= fy;
        }
    }
}

template <std::size_t... M>
constexpr std::array<void (*)(const FluidPairs&, const Constants&, const Inputs&, const Outputs&), 8> storedTable(
    std::index_sequence<M...>) {
    return {&storedPairs<static_cast<int>(M)>...};
}

}  // namespace

void sumStoredPairs(World& world, const FluidPairTerms& terms) {
    static constexpr auto table = storedTable(std::make_index_sequence<8>{});
    auto& f = world.fluid;
    const Inputs in{f.x.data(), f.y.data(), f.vx_pred.data(), f.vy_pred.data(), f.mass.data(), f.rho_pred.data(),
                    terms.pressure_coeff};
    table[static_cast<std::size_t>(maskOf(terms))](world.fluid_pairs, constantsOf(world, terms), in,
                                                   {f.drho.data(), f.fx.data(), f.fy.data()});
}

}  // namespace cellsim
