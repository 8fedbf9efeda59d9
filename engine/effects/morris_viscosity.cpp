// Morris, Fox & Zhu (1997) laminar viscosity (MODEL §2.9 option M):
//   dv_a/dt = sum_b mu_b (eta_a + eta_b) (r_ab . grad_a W_ab) / (rho_a rho_b (r_ab^2 + 0.01 h^2)) v_ab
// The pair force is written once, in morris_viscosity.hpp; the stepper sums it over the fluid pairs in its fused
// pair pass (engine/step/fluid_pair_pass.cpp).
#include "engine/effects/effects.hpp"

namespace cellsim::effects {
namespace {

class MorrisViscosity final : public Effect {
public:
    using Effect::Effect;
    void configure(World& world) override {
        eta_Pa_s_ = params_.real("viscosity_Pa_s");
        world.request.fluid_blocks = true;
        world.pair_terms.viscosity = true;
        world.pair_terms.viscosity_Pa_s = eta_Pa_s_;
    }
    void run(Phase, World&) override {}  // the force is summed by the stepper's pair pass
    StepLimit stepLimit(const World& world) const override {
        // Viscous diffusion limit 0.125 h^2 / nu (MODEL §5.3).
        const double nu = eta_Pa_s_ / world.rest_density_kg_m3;
        if (nu <= 0) return {};
        return {0.125 * world.smoothing_length_m * world.smoothing_length_m / nu, "viscous diffusion 0.125 h^2/nu"};
    }

private:
    double eta_Pa_s_ = 0;
};

const std::vector<ParamSpec>& specs() {
    static const std::vector<ParamSpec> s = {
        realParam("viscosity_Pa_s", "Pa s", 1e-2, 0.0, 10.0,
                  "dynamic viscosity eta of the cell fluid (seed Table 1, unit corrected, MODEL §2.9)"),
    };
    return s;
}

}  // namespace

EffectInfo morrisViscosityInfo() {
    return {"morris_viscosity", "Morris laminar viscosity between fluid particles (MODEL §2.9 option M)",
            phaseBit(Phase::Forces), specs(),
            [](ParamSet ps) { return std::make_unique<MorrisViscosity>(std::move(ps)); }};
}

}  // namespace cellsim::effects
