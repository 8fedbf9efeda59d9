// Continuity density (MODEL §2.7 option 1, Liu & Liu con_density):
//   d rho_a/dt = sum_b mu_b (v_a - v_b) . grad_a W_ab,   mu_b = m_b / H  (mass per unit height).
// Wall beads are not SPH particles (MODEL §2 key fact), so only fluid pairs contribute.
// The pair sum is one term of the fused fluid pair pass (engine/step/fluid_pair_pass.cpp), which the stepper runs.
#include "engine/effects/effects.hpp"
#include "engine/effects/fluid_pair_terms.hpp"

namespace cellsim::effects {
namespace {

class ContinuityDensity final : public Effect {
public:
    using Effect::Effect;
    void configure(World& world) override {
        world.request.fluid_blocks = true;
        world.pair_terms.continuity = true;
    }
    void run(Phase, World& world) override {
        if (world.pair_terms.fused) return;  // summed by the stepper's pair pass
        FluidPairTerms mine;
        mine.continuity = true;
        sumStoredPairs(world, mine);
    }
};

}  // namespace

EffectInfo continuityDensityInfo() {
    return {"continuity_density",
            "density from the continuity equation, rho initialised to rho0 (MODEL §2.7 option 1)",
            phaseBit(Phase::Density),
            {},
            [](ParamSet ps) { return std::make_unique<ContinuityDensity>(std::move(ps)); }};
}

}  // namespace cellsim::effects
