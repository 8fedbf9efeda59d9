// Continuity density (MODEL §2.7 option 1, Liu & Liu con_density):
//   d rho_a/dt = sum_b mu_b (v_a - v_b) . grad_a W_ab,   mu_b = m_b / H  (mass per unit height).
// Wall beads are not SPH particles (MODEL §2 key fact), so only fluid pairs contribute.
#include "engine/effects/effects.hpp"

namespace cellsim::effects {
namespace {

class ContinuityDensity final : public Effect {
public:
    using Effect::Effect;
    void configure(World& world) override { world.request.fluid_pairs = true; }
    void run(Phase, World& world) override {
        auto& f = world.fluid;
        const auto& p = world.fluid_pairs;
        const double inv_h = 1.0 / world.height_m;
        for (std::size_t q = 0; q < p.count; ++q) {
            const std::uint32_t a = p.i[q], b = p.j[q];
            // v_ab . grad_a W_ab = (v_ab . r_ab) (dW/dr)/r; the same for b (both factors change sign).
            const double vr = (f.vx_pred[a] - f.vx_pred[b]) * p.dx[q] + (f.vy_pred[a] - f.vy_pred[b]) * p.dy[q];
            const double g = vr * p.grad[q] * inv_h;
            f.drho[a] += f.mass[b] * g;
            f.drho[b] += f.mass[a] * g;
        }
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
