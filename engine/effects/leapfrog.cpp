// Liu & Liu leapfrog (MODEL §5.1, Appendix B). Positions at integer steps, velocities and densities at half steps.
//   predict (n >= 1):  v* = v^(n-1/2) + dt/2 a^(n-1),  rho* = rho^(n-1/2) + dt/2 drho^(n-1)   (n = 0: v* = v0)
//   integrate:         v^(n+1/2) = v^(n-1/2) + dt a^n   (n = 0: v^(1/2) = v^0 + dt/2 a^0), same for rho,
//                      x^(n+1) = x^n + dt v^(n+1/2)
// When dt changes between steps (dt following h), the predictor uses the previous step's half and the kick
// the mean of the two half steps, (dt_prev + dt)/2, which keeps the scheme second order.
#include "engine/effects/effects.hpp"
#include "engine/core/worker_pool.hpp"

namespace cellsim::effects {
namespace {

// The fluid's loops over [a0, a1), on raw arrays that cannot overlap (__restrict): in a lambda over the
// FluidState vectors GCC reloads every array pointer after each store and vectorises neither loop (12 arrays
// are more than its runtime alias checks cover); as functions on restrict pointers both vectorise, element by
// element, so the bits are the same as a scalar loop's.
void predictFluid(std::size_t a0, std::size_t a1, double half, const double* __restrict vx,
                  const double* __restrict vy, const double* __restrict rho, const double* __restrict ax_prev,
                  const double* __restrict ay_prev, const double* __restrict drho_prev, double* __restrict vx_pred,
                  double* __restrict vy_pred, double* __restrict rho_pred) {
    for (std::size_t a = a0; a < a1; ++a) {
        vx_pred[a] = vx[a] + half * ax_prev[a];
        vy_pred[a] = vy[a] + half * ay_prev[a];
        rho_pred[a] = rho[a] + half * drho_prev[a];
    }
}

void integrateFluid(std::size_t a0, std::size_t a1, double dt, double kick, const double* __restrict fx,
                    const double* __restrict fy, const double* __restrict drho, const double* __restrict mass,
                    double* __restrict vx, double* __restrict vy, double* __restrict rho, double* __restrict x,
                    double* __restrict y, double* __restrict ax_prev, double* __restrict ay_prev,
                    double* __restrict drho_prev) {
    for (std::size_t a = a0; a < a1; ++a) {
        const double ax = fx[a] / mass[a], ay = fy[a] / mass[a];
        vx[a] += kick * ax;
        vy[a] += kick * ay;
        rho[a] += kick * drho[a];
        x[a] += dt * vx[a];
        y[a] += dt * vy[a];
        ax_prev[a] = ax;
        ay_prev[a] = ay;
        drho_prev[a] = drho[a];
    }
}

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
            predictFluid(a0, a1, half, f.vx.data(), f.vy.data(), f.rho.data(), f.ax_prev.data(), f.ay_prev.data(),
                         f.drho_prev.data(), f.vx_pred.data(), f.vy_pred.data(), f.rho_pred.data());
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
            integrateFluid(a0, a1, dt, kick, f.fx.data(), f.fy.data(), f.drho.data(), f.mass.data(), f.vx.data(),
                           f.vy.data(), f.rho.data(), f.x.data(), f.y.data(), f.ax_prev.data(), f.ay_prev.data(),
                           f.drho_prev.data());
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
