// Non-bonded wall-wall repulsion (MODEL §2.5): the Lennard-Jones form, repulsive only (cut at r0,ww), between
// wall beads k, l with |k - l| >= 2 along the ring. No attraction: it would resist the warping of dried walls.
#include <algorithm>
#include <cmath>

#include "engine/effects/effects.hpp"
#include "engine/effects/lennard_jones.hpp"

namespace cellsim::effects {
namespace {

class WallWallRepulsion final : public Effect {
public:
    using Effect::Effect;
    void configure(World& world) override {
        f0_N_ = params_.real("strength_N");
        r0_m_ = params_.real("zero_force_distance_m");
        if (r0_m_ <= 0 && world.wall.size() > 0)  // 0 = the rest spacing l0 (MODEL §2.5)
            r0_m_ = *std::min_element(world.wall.rest_length_m.begin(), world.wall.rest_length_m.end());
        p1_ = params_.integer("repulsive_exponent");
        p2_ = params_.integer("attractive_exponent");
        law_ = BoundedLennardJones(r0_m_, p1_, p2_, 0.0, params_.real("linear_below_ratio"));
        world.request.wall_pairs = true;
        world.request.wall_cutoff_m = std::max(world.request.wall_cutoff_m, r0_m_);
    }
    void run(Phase, World& world) override {
        auto& w = world.wall;
        const auto& p = world.wall_pairs;
        const double r02 = r0_m_ * r0_m_;
        for (std::size_t q = 0; q < p.k.size(); ++q) {
            const std::uint32_t k = p.k[q], l = p.l[q];
            const double dx = w.x[k] - w.x[l], dy = w.y[k] - w.y[l];
            const double r2 = dx * dx + dy * dy;
            if (r2 >= r02 || r2 == 0.0) continue;
            const double r = std::sqrt(r2);
            const double mag = f0_N_ * law_.forceOverF0(r);
            const double fx = mag * dx / r, fy = mag * dy / r;
            w.fx[k] += fx;
            w.fy[k] += fy;
            w.fx[l] -= fx;
            w.fy[l] -= fy;
        }
    }
    StepLimit stepLimit(const World& world) const override {
        // Pair stiffness at r = 0.8 r0 acting on the reduced mass m_w/2.
        if (world.wall.size() == 0 || world.wall.fixed || f0_N_ <= 0) return {};
        const double k = f0_N_ * ljShapeSlope(0.8, p1_, p2_) / r0_m_;
        return {2.0 / std::sqrt(2.0 * k / world.wall.bead_mass_kg), "wall-wall repulsion 2/omega at r = 0.8 r0"};
    }

private:
    double f0_N_ = 0, r0_m_ = 0;
    int p1_ = 12, p2_ = 4;
    BoundedLennardJones law_{1, 12, 4, 0, 0};
};

const std::vector<ParamSpec>& specs() {
    static const std::vector<ParamSpec> s = {
        realParam("strength_N", "N", 4e-4, 0.0, 1.0, "force scale f0,ww (MODEL Appendix A: ~4e-4 N)"),
        realParam("zero_force_distance_m", "m", 0.0, 0.0, 1e-4,
                  "r0,ww: the force acts for r < r0,ww; 0 = the wall rest spacing l0 (MODEL §2.5)"),
        intParam("repulsive_exponent", 12, 1, 24, "p1"),
        intParam("attractive_exponent", 4, 0, 23, "p2"),
        realParam("linear_below_ratio", "1", 0.8, 0.0, 1.0,
                  "below r = ratio * r0 the force grows linearly (bounded stiffness); 0 = the pure power law"),
    };
    return s;
}

}  // namespace

EffectInfo wallWallRepulsionInfo() {
    return {"wall_wall_repulsion", "repulsion between non-bonded wall beads (MODEL §2.5)", phaseBit(Phase::Forces),
            specs(), [](ParamSet ps) { return std::make_unique<WallWallRepulsion>(std::move(ps)); }};
}

}  // namespace cellsim::effects
