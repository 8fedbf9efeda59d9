// Liu & Liu leapfrog (MODEL §5.1, Appendix B). Positions at integer steps, velocities and densities at half steps.
//   predict (n >= 1):  v* = v^(n-1/2) + dt/2 a^(n-1),  rho* = rho^(n-1/2) + dt/2 drho^(n-1)   (n = 0: v* = v0)
//   integrate:         v^(n+1/2) = v^(n-1/2) + dt a^n   (n = 0: v^(1/2) = v^0 + dt/2 a^0), same for rho,
//                      x^(n+1) = x^n + dt v^(n+1/2)
// When dt changes between steps (dt following h), the predictor uses the previous step's half and the kick
// the mean of the two half steps, (dt_prev + dt)/2, which keeps the scheme second order.
#include "engine/effects/effects.hpp"
#include "engine/worker_pool.hpp"

namespace cellsim::effects {
namespace {

class Leapfrog final : public Effect {
public:
    using Effect::Effect;
    void configure(World&) override {}
    void run(Phase phase, World& world) override {
        if (phase == Phase::Predict) predict(world);
        else integrate(world);
    }

private:
    static void predict(World& world) {
        const double half = world.first_step ? 0.0 : 0.5 * world.dt_prev_s;
        auto& f = world.fluid;
        WorkerPool::forRanges(world.pool, f.size(), [&](std::size_t a0, std::size_t a1) {
            for (std::size_t a = a0; a < a1; ++a) {
                f.vx_pred[a] = f.vx[a] + half * f.ax_prev[a];
                f.vy_pred[a] = f.vy[a] + half * f.ay_prev[a];
                f.rho_pred[a] = f.rho[a] + half * f.drho_prev[a];
            }
        });
        auto& w = world.wall;
        for (std::size_t k = 0; k < w.size(); ++k) {
            w.vx_pred[k] = w.vx[k] + half * w.ax_prev[k];
            w.vy_pred[k] = w.vy[k] + half * w.ay_prev[k];
        }
    }
    static void integrate(World& world) {
        const double dt = world.dt_s;
        const double kick = world.first_step ? 0.5 * dt : 0.5 * (world.dt_prev_s + dt);
        auto& f = world.fluid;
        WorkerPool::forRanges(world.pool, f.size(), [&](std::size_t a0, std::size_t a1) {
            for (std::size_t a = a0; a < a1; ++a) {
                const double ax = f.fx[a] / f.mass[a], ay = f.fy[a] / f.mass[a];
                f.vx[a] += kick * ax;
                f.vy[a] += kick * ay;
                f.rho[a] += kick * f.drho[a];
                f.x[a] += dt * f.vx[a];
                f.y[a] += dt * f.vy[a];
                f.ax_prev[a] = ax;
                f.ay_prev[a] = ay;
                f.drho_prev[a] = f.drho[a];
            }
        });
        auto& w = world.wall;
        if (w.fixed) return;
        const double inv_m = 1.0 / w.bead_mass_kg;
        for (std::size_t k = 0; k < w.size(); ++k) {
            const double ax = w.fx[k] * inv_m, ay = w.fy[k] * inv_m;
            w.vx[k] += kick * ax;
            w.vy[k] += kick * ay;
            w.x[k] += dt * w.vx[k];
            w.y[k] += dt * w.vy[k];
            w.ax_prev[k] = ax;
            w.ay_prev[k] = ay;
        }
    }
};

}  // namespace

EffectInfo leapfrogInfo() {
    return {"leapfrog", "Liu & Liu leapfrog time integration (MODEL §5.1)",
            phaseBit(Phase::Predict) | phaseBit(Phase::Integrate), {},
            [](ParamSet ps) { return std::make_unique<Leapfrog>(std::move(ps)); }};
}

}  // namespace cellsim::effects
