// Continuity density (MODEL §2.7 option 1, Liu & Liu con_density):
//   d rho_a/dt = sum_b mu_b (v_a - v_b) . grad_a W_ab,   mu_b = m_b / H  (mass per unit height).
// Wall beads are not SPH particles (MODEL §2 key fact), so only fluid pairs contribute.
// The pair term is written once, in continuity_density.hpp; the stepper sums it over the fluid pairs in its
// fused pair pass (engine/step/fluid_pair_pass.cpp), and shepard_density between its passes over the stored pairs.
#include "engine/effects/continuity_density.hpp"

#include "engine/effects/effects.hpp"

namespace cellsim {

void addContinuityRatesOverStoredPairs(World& world) {
    auto& f = world.fluid;
    const auto& p = world.fluid_pairs;
    const double inv_H = 1.0 / world.height_m;
    for (std::size_t q = 0; q < p.count; ++q) {
        const std::uint32_t a = p.i[q], b = p.j[q];
        double drho_a = 0, drho_b = 0;
        pair_terms::continuityRates(f.mass[a], f.mass[b], p.dx[q], p.dy[q], f.vx_pred[a] - f.vx_pred[b],
                                    f.vy_pred[a] - f.vy_pred[b], p.grad[q] * inv_H, drho_a, drho_b);
        f.drho[a] += drho_a;
        f.drho[b] += drho_b;
    }
}

namespace effects {
namespace {

class ContinuityDensity final : public Effect {
public:
    using Effect::Effect;
    void configure(World& world) override {
        world.request.fluid_blocks = true;
        world.pair_terms.continuity = true;
    }
    void run(Phase, World&) override {}  // the rate is summed by the stepper's pair pass
};

}  // namespace

EffectInfo continuityDensityInfo() {
    return {"continuity_density",
            "density from the continuity equation, rho initialised to rho0 (MODEL §2.7 option 1)",
            phaseBit(Phase::Density),
            {},
            [](ParamSet ps) { return std::make_unique<ContinuityDensity>(std::move(ps)); }};
}

}  // namespace effects
}  // namespace cellsim
