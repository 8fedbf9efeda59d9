// Morris, Fox & Zhu (1997) laminar viscosity (MODEL §2.9 option M):
//   dv_a/dt = sum_b mu_b (eta_a + eta_b) (r_ab . grad_a W_ab) / (rho_a rho_b (r_ab^2 + 0.01 h^2)) v_ab
#include "engine/effects/effects.hpp"

namespace cellsim::effects {
namespace {

class MorrisViscosity final : public Effect {
public:
    using Effect::Effect;
    void configure(World& world) override {
        eta_Pa_s_ = params_.real("viscosity_Pa_s");
        world.request.fluid_pairs = true;
    }
    void run(Phase, World& world) override {
        auto& f = world.fluid;
        const auto& p = world.fluid_pairs;
        const double inv_h = 1.0 / world.height_m;
        const double eps2 = 0.01 * world.smoothing_length_m * world.smoothing_length_m;
        for (std::size_t q = 0; q < p.count; ++q) {
            const std::uint32_t a = p.i[q], b = p.j[q];
            // r_ab . grad_a W_ab = r^2 (dW/dr)/r  (< 0): the force opposes the relative velocity.
            const double s = f.mass[a] * f.mass[b] * inv_h * 2.0 * eta_Pa_s_ * p.r2[q] * p.grad[q] /
                             (f.rho_pred[a] * f.rho_pred[b] * (p.r2[q] + eps2));
            const double fx = s * (f.vx_pred[a] - f.vx_pred[b]);
            const double fy = s * (f.vy_pred[a] - f.vy_pred[b]);
            f.fx[a] += fx;
            f.fy[a] += fy;
            f.fx[b] -= fx;
            f.fy[b] -= fy;
        }
    }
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
