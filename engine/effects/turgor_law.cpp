// Prescribed turgor-moisture law (MODEL §4.3, later papers: P_T,j = P_T0 g(X/X0)):
//   g = 1 (constant) | g = X/X0 (linear) | g = max(0, (X/X0 - x_c)/(1 - x_c)) (threshold)
// In the seed the turgor emerges from the flux law and a wall of fixed rest length, and falls to zero by
// X/X0 = 0.95 (MODEL §4.2). To hold a prescribed turgor at lower moisture the wall must be shorter: this effect
// makes the wall's rest length follow, an integral controller on the interior turgor P_T (MODEL §3.4), every
// interval_steps steps,
//   l0_k <- l0_k [1 - gain (P_target - P_T) R / (E' t_w)],    R = sqrt(A/pi),  E' = 4 G (MODEL §2.1)
// (the change of hoop strain that would move the turgor by the error at fixed content). With the fluid in
// series (effective modulus 7.8 MPa against the wall's E' t/R = 25.6 MPa, MODEL §3.2) one update removes about
// 0.6 x gain of a turgor error at fixed content, and the moisture, which the flux law moves along with it,
// relaxes with about 16 updates / gain: gain 0.5 tracks a 100 us ramp of Psi_e. It acts only where
// the law asks for turgor (P_target > 0); on a flaccid branch the wall keeps its rest length. E' sets only the
// speed of the approach, not the steady state, which is P_T = P_T0 g(X/X0). Under protocol P2 (van 't Hoff
// Pi = Pi_ref X0/X, external potential Psi_e) the steady moisture then solves
//   Psi_e = P_T0 g(X/X0) + Pi_ref X0 / X,
// an analytic target for every stage. X0 is the water mass when the effect is first enabled.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/effects/effects.hpp"
#include "engine/core/geometry.hpp"
#include "engine/core/turgor.hpp"

namespace cellsim::effects {
namespace {

class TurgorLaw final : public Effect {
public:
    using Effect::Effect;
    void configure(World& world) override {
        const std::string& law = params_.choice("law");
        law_ = law == "constant" ? 0 : law == "linear" ? 1 : 2;
        p0_Pa_ = params_.real("fresh_turgor_Pa");
        x_c_ = params_.real("threshold_moisture");
        gain_ = params_.real("gain");
        modulus_Pa_ = params_.real("wall_plane_modulus_Pa");
        interval_ = static_cast<std::uint64_t>(params_.integer("interval_steps"));
        enabled_ = params_.boolean("enabled");
        if (enabled_ && !captured_) {
            m_ref_kg_ = world.waterMass();
            captured_ = true;
        }
    }
    void run(Phase, World& world) override {
        if (!enabled_ || world.step % interval_ != 0 || world.wall.size() < 3 || !(m_ref_kg_ > 0)) return;
        const double target = targetTurgor(world.waterMass() / m_ref_kg_);
        if (target <= 0) return;  // flaccid branch of the law: the wall is left as it is
        const double error_Pa = target - interiorTurgor(world);
        const Polygon poly{world.wall.x, world.wall.y};
        const double radius_m = std::sqrt(std::abs(signedArea(poly)) / std::numbers::pi);
        double strain = gain_ * error_Pa * radius_m / (modulus_Pa_ * world.wall_thickness_m);
        strain = std::clamp(strain, -2e-3, 2e-3);  // at most 0.2 % per update: no shock to the chain (§4.3)
        for (double& l0 : world.wall.rest_length_m) l0 *= 1.0 - strain;
    }
    void serializeState(StateArchive& ar) override {
        ar.io(captured_);
        ar.io(m_ref_kg_);
    }

private:
    double targetTurgor(double x) const {
        switch (law_) {
        case 0: return p0_Pa_;
        case 1: return p0_Pa_ * x;
        default: return p0_Pa_ * std::max(0.0, (x - x_c_) / (1.0 - x_c_));
        }
    }
    int law_ = 1;
    double p0_Pa_ = 300e3, x_c_ = 0.8, gain_ = 0.5, modulus_Pa_ = 320e6, m_ref_kg_ = 0;
    std::uint64_t interval_ = 100;
    bool enabled_ = true, captured_ = false;
};

const std::vector<ParamSpec>& specs() {
    static const std::vector<ParamSpec> s = {
        choiceParam("law", {"constant", "linear", "threshold"}, 1,
                    "g(X/X0): 1, X/X0, or max(0, (X/X0 - x_c)/(1 - x_c)) (MODEL §4.3)"),
        realParam("fresh_turgor_Pa", "Pa", 300e3, 0.0, 1e7, "P_T0, the fresh turgor (seed: 300 kPa)"),
        realParam("threshold_moisture", "1", 0.8, 0.0, 0.99, "x_c of the threshold law: turgor lost at X/X0 = x_c"),
        realParam("gain", "1", 0.5, 1e-4, 1.5,
                  "fraction of the turgor error corrected per update (speed only, not the steady state)"),
        realParam("wall_plane_modulus_Pa", "Pa", 320e6, 1e3, 1e12,
                  "E' = 4G of the controller's strain estimate (MODEL §2.1: 4 x 80 MPa)"),
        intParam("interval_steps", 100, 1, 1000000, "steps between rest-length updates"),
        boolParam("enabled", true, "follow the law from now on (a stage switches it on at the fresh state)"),
    };
    return s;
}

}  // namespace

EffectInfo turgorLawInfo() {
    return {"turgor_law", "prescribed turgor-moisture law P_T0 g(X/X0), held by the wall rest length (MODEL §4.3)",
            phaseBit(Phase::Transport), specs(),
            [](ParamSet ps) { return std::make_unique<TurgorLaw>(std::move(ps)); }};
}

}  // namespace cellsim::effects
