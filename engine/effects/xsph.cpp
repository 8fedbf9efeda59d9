// XSPH, position-only (Monaghan) form (MODEL §2.10, §0.4 P7): after the leapfrog update each fluid particle
// moves by dt * eps * sum_b 2 mu_b (v_b - v_a)/(rho_a + rho_b) W_ab, velocities untouched. Liu's form (added to
// the velocity) acted as strong dt-dependent artificial viscosity (P7), so it is not offered.
// Uses the kernel values at x^n (the pair cache of this step) and v^(n+1/2).
#include <vector>

#include "engine/effects/effects.hpp"

namespace cellsim::effects {
namespace {

class Xsph final : public Effect {
public:
    using Effect::Effect;
    void configure(World& world) override {
        eps_ = params_.real("epsilon");
        world.request.fluid_pairs = true;
        world.request.kernel_values = true;
    }
    void run(Phase, World& world) override {
        auto& f = world.fluid;
        const auto& p = world.fluid_pairs;
        dx_.assign(f.size(), 0.0);
        dy_.assign(f.size(), 0.0);
        const double inv_h = 1.0 / world.height_m;
        for (std::size_t q = 0; q < p.count; ++q) {
            const std::uint32_t a = p.i[q], b = p.j[q];
            const double s = 2.0 * p.w[q] * inv_h / (f.rho_pred[a] + f.rho_pred[b]);
            const double dvx = f.vx[b] - f.vx[a], dvy = f.vy[b] - f.vy[a];
            dx_[a] += f.mass[b] * s * dvx;
            dy_[a] += f.mass[b] * s * dvy;
            dx_[b] -= f.mass[a] * s * dvx;
            dy_[b] -= f.mass[a] * s * dvy;
        }
        const double k = world.dt_s * eps_;
        for (std::size_t a = 0; a < f.size(); ++a) {
            f.x[a] += k * dx_[a];
            f.y[a] += k * dy_[a];
        }
    }

private:
    double eps_ = 0;
    std::vector<double> dx_, dy_;  // velocity corrections [m/s], kept to avoid allocation per step
};

const std::vector<ParamSpec>& specs() {
    static const std::vector<ParamSpec> s = {
        realParam("epsilon", "1", 0.3, 0.0, 1.0, "XSPH factor (Liu & Liu: 0.3; MODEL §0.4 P7 recommends off)"),
    };
    return s;
}

}  // namespace

EffectInfo xsphInfo() {
    return {"xsph", "position-only XSPH smoothing of the particle drift (MODEL §2.10, off by default)",
            phaseBit(Phase::Integrate), specs(),
            [](ParamSet ps) { return std::make_unique<Xsph>(std::move(ps)); }};
}

}  // namespace cellsim::effects
