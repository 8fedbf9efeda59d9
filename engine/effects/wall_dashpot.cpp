// Wall dashpot between bonded beads (MODEL §2.2):
//   central: F_k = sum_{j = k+-1} gamma [ (v_j - v_k) . e_kj ] e_kj      (conserves angular momentum; default)
//   full:    F_k = sum_{j = k+-1} gamma (v_j - v_k)                        (also damps transverse flutter)
// gamma = 1e-6 N s/m (seed Table 1 "damping ratio", unit corrected to a dashpot coefficient).
#include <cmath>

#include "engine/effects/effects.hpp"

namespace cellsim::effects {
namespace {

class WallDashpot final : public Effect {
public:
    using Effect::Effect;
    void configure(World&) override {
        gamma_ = params_.real("damping_N_s_m");
        central_ = params_.choice("form") == "central";
    }
    void run(Phase, World& world) override {
        auto& w = world.wall;
        const std::size_t n = w.size();
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t k1 = w.next(k);
            double fx = gamma_ * (w.vx_pred[k1] - w.vx_pred[k]);
            double fy = gamma_ * (w.vy_pred[k1] - w.vy_pred[k]);
            if (central_) {
                const double dx = w.x[k1] - w.x[k], dy = w.y[k1] - w.y[k];
                const double l2 = dx * dx + dy * dy;
                if (l2 == 0) continue;
                const double along = (fx * dx + fy * dy) / l2;
                fx = along * dx;
                fy = along * dy;
            }
            w.fx[k] += fx;
            w.fy[k] += fy;
            w.fx[k1] -= fx;
            w.fy[k1] -= fy;
        }
    }
    StepLimit stepLimit(const World& world) const override {
        // Explicit damping of the alternating mode (relative velocity 2v over two bonds: 4 gamma v) is stable
        // for 4 gamma dt / m_w < 2.
        if (world.wall.size() == 0 || world.wall.fixed || gamma_ <= 0) return {};
        return {world.wall.bead_mass_kg / (2.0 * gamma_), "wall dashpot m_w/(2 gamma)"};
    }

private:
    double gamma_ = 0;
    bool central_ = true;
};

const std::vector<ParamSpec>& specs() {
    static const std::vector<ParamSpec> s = {
        realParam("damping_N_s_m", "N s m^-1", 1e-6, 0.0, 1e-2, "dashpot coefficient gamma (seed Table 1, MODEL §2.2)"),
        choiceParam("form", {"central", "full"}, 0, "project the relative velocity on the bond (central) or not (full)"),
    };
    return s;
}

}  // namespace

EffectInfo wallDashpotInfo() {
    return {"wall_dashpot", "dashpot between bonded wall beads (MODEL §2.2)", phaseBit(Phase::Forces), specs(),
            [](ParamSet ps) { return std::make_unique<WallDashpot>(std::move(ps)); }};
}

}  // namespace cellsim::effects
