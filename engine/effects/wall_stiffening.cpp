// Wall stiffness changing with moisture (MODEL §4.3, later papers: k_s,j = k_s,fresh s_k(X/X0), default s_k = 1):
//   s_k(X/X0) = 1 + beta (1 - X/X0)        (linear; beta = 0 leaves the wall as it is)
// A drying wall loses the water that plasticises its polysaccharide matrix and stiffens; the form and beta are
// not published (MODEL §4.3 flags them as placeholders), so a scene that uses this states its beta as a
// hypothesis. The factor multiplies the wall spring's modulus (world.wall_modulus_factor, read by wall_spring in
// both its force and its stability limit), so the hoop strain at a turgor P follows
//   G s_k t_w (lambda - lambda^-3) = P R          (MODEL §2.1 neo-Hookean plane strain, §7.1 T = P R).
// X0 is the water mass when the effect is first enabled, unless reference_mass_kg gives it.
#include <algorithm>

#include "engine/effects/effects.hpp"

namespace cellsim::effects {
namespace {

class WallStiffening final : public Effect {
public:
    using Effect::Effect;
    void configure(World& world) override {
        beta_ = params_.real("stiffening_coefficient");
        interval_ = static_cast<std::uint64_t>(params_.integer("interval_steps"));
        enabled_ = params_.boolean("enabled");
        if (enabled_ && !captured_) {
            const double given = params_.real("reference_mass_kg");
            m_ref_kg_ = given > 0 ? given : world.waterMass();
            captured_ = true;
        }
        if (enabled_) update(world);
    }
    void run(Phase, World& world) override {
        if (enabled_ && world.step % interval_ == 0) update(world);
    }
    void serializeState(StateArchive& ar) override {
        ar.io(captured_);
        ar.io(m_ref_kg_);
    }

private:
    void update(World& world) const {
        if (!(m_ref_kg_ > 0)) return;  // no water to refer to (a wall-only scene): the wall is left as it is
        const double x = world.waterMass() / m_ref_kg_;
        // Bounded below so a wetter-than-reference cell (x > 1) never softens the wall to nothing.
        world.wall_modulus_factor = std::max(0.05, 1.0 + beta_ * (1.0 - x));
    }
    double beta_ = 0, m_ref_kg_ = 0;
    std::uint64_t interval_ = 100;
    bool enabled_ = true, captured_ = false;
};

const std::vector<ParamSpec>& specs() {
    static const std::vector<ParamSpec> s = {
        realParam("stiffening_coefficient", "1", 0.0, -0.9, 20.0,
                  "beta of s_k = 1 + beta (1 - X/X0); no published value (MODEL §4.3), 0 = no change", true),
        realParam("reference_mass_kg", "kg", 0.0, 0.0, 1e-3,
                  "X0 as a water mass; 0 = the water mass when the effect is first enabled"),
        intParam("interval_steps", 100, 1, 1000000, "steps between updates of the factor"),
        boolParam("enabled", true, "follow the moisture from now on (a stage switches it on at the fresh state)"),
    };
    return s;
}

}  // namespace

EffectInfo wallStiffeningInfo() {
    return {"wall_stiffening", "wall modulus changing with moisture, G (1 + beta (1 - X/X0)) (MODEL §4.3)",
            phaseBit(Phase::Transport), specs(),
            [](ParamSet ps) { return std::make_unique<WallStiffening>(std::move(ps)); }};
}

}  // namespace cellsim::effects
