// Wall contraction with drying (MODEL §4.3, later papers; §4.4.2): the wall rest length falls with the
// moisture content,
//   l0_k = l0_k,fresh [1 - c_w (1 - X/X0)],   X/X0 = M / M_fresh  (M the water mass),
// so a wall that warps without stretching loses perimeter as SEM images of dried apple show (-30 %).
// M_fresh and l0_fresh are taken when the effect is first enabled (a stage switches it on at the fresh
// state); the change follows the water, so it is as gradual as the drying. c_w is a fit to the perimeter
// data, not a published constant (MODEL §4.3); docs/drying.md reports the fit.
#include <vector>

#include "engine/effects/effects.hpp"

namespace cellsim::effects {
namespace {

class WallContraction final : public Effect {
public:
    using Effect::Effect;
    void configure(World&) override {
        c_w_ = params_.real("coefficient");
        interval_ = static_cast<std::uint64_t>(params_.integer("interval_steps"));
        enabled_ = params_.boolean("enabled");
    }
    void run(Phase, World& world) override {
        if (!enabled_ || world.step % interval_ != 0) return;
        const double m = world.waterMass();  // X counts water only (MODEL §6.2)
        if (!captured_) {
            m_fresh_kg_ = m;
            l0_fresh_m_ = world.wall.rest_length_m;
            captured_ = true;
        }
        const double factor = 1.0 - c_w_ * (1.0 - m / m_fresh_kg_);
        auto& l0 = world.wall.rest_length_m;
        for (std::size_t k = 0; k < l0.size(); ++k) l0[k] = l0_fresh_m_[k] * factor;
    }
    void serializeState(StateArchive& ar) override {
        ar.io(captured_);
        ar.io(m_fresh_kg_);
        ar.io(l0_fresh_m_);
    }

private:
    double c_w_ = 0, m_fresh_kg_ = 0;
    std::uint64_t interval_ = 100;
    bool enabled_ = true, captured_ = false;
    std::vector<double> l0_fresh_m_;
};

const std::vector<ParamSpec>& specs() {
    static const std::vector<ParamSpec> s = {
        realParam("coefficient", "1", 0.364, 0.0, 0.9,
                  "c_w: rest length falls by c_w (1 - X/X0) (MODEL §4.4.2: 0.364 gives P/P0 = 0.70 at X/X0 = 0.2)"),
        intParam("interval_steps", 100, 1, 1000000, "steps between updates of the rest lengths"),
        boolParam("enabled", true, "contract from now on (a stage switches it on at the fresh state)"),
    };
    return s;
}

}  // namespace

EffectInfo wallContractionInfo() {
    return {"wall_contraction", "wall rest length falling with moisture, l0 (1 - c_w (1 - X/X0)) (MODEL §4.3)",
            phaseBit(Phase::Transport), specs(),
            [](ParamSet ps) { return std::make_unique<WallContraction>(std::move(ps)); }};
}

}  // namespace cellsim::effects
