// Settling damping (MODEL §0.4 P9, §5.4): a global force -c_d m v on every particle, for scenes that want the
// steady state, not the physical transient. c_d = 1e5 1/s meets the §6.3 steady test at ~100 us instead of
// ~500 us and moved the prototype's steady values by <= 1 %; tests/test_physics.cpp checks it here.
#include "engine/effects/effects.hpp"
#include "engine/core/worker_pool.hpp"

namespace cellsim::effects {
namespace {

class SettlingDamping final : public Effect {
public:
    using Effect::Effect;
    void configure(World&) override { rate_ = params_.real("rate_per_s"); }
    void run(Phase, World& world) override {
        auto& f = world.fluid;
        WorkerPool::forRanges(world.pool, f.size(), [&](std::size_t a0, std::size_t a1) {
            for (std::size_t a = a0; a < a1; ++a) {
                f.fx[a] -= rate_ * f.mass[a] * f.vx_pred[a];
                f.fy[a] -= rate_ * f.mass[a] * f.vy_pred[a];
            }
        });
        auto& w = world.wall;
        if (w.fixed) return;
        for (std::size_t k = 0; k < w.size(); ++k) {
            w.fx[k] -= rate_ * w.bead_mass_kg * w.vx_pred[k];
            w.fy[k] -= rate_ * w.bead_mass_kg * w.vy_pred[k];
        }
    }
    StepLimit stepLimit(const World&) const override {
        if (rate_ <= 0) return {};
        return {2.0 / rate_, "settling damping 2/c_d"};  // explicit damping: c_d dt < 2
    }

private:
    double rate_ = 0;
};

const std::vector<ParamSpec>& specs() {
    static const std::vector<ParamSpec> s = {
        realParam("rate_per_s", "s^-1", 1e5, 0.0, 1e8, "damping rate c_d (MODEL §0.4 P9: 1e5)", true),
    };
    return s;
}

}  // namespace

EffectInfo settlingDampingInfo() {
    return {"settling_damping", "global velocity damping -c_d m v for steady-state scenes (MODEL §0.4 P9)",
            phaseBit(Phase::Forces), specs(),
            [](ParamSet ps) { return std::make_unique<SettlingDamping>(std::move(ps)); }};
}

}  // namespace cellsim::effects
