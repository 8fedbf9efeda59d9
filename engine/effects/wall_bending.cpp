// Optional wall bending stiffness (MODEL §2.3; not in the seed). Angular spring at every bead k on the
// turning angle theta_k between u = r_k - r_{k-1} and w = r_{k+1} - r_k:
//   U = 1/2 k_b (theta_k - theta_0)^2,  theta = atan2(u x w, u . w)
//   d theta/d w = (-w_y, w_x)/|w|^2,  d theta/d u = (u_y, -u_x)/|u|^2
//   F_{k+1} = -k_b dtheta (d theta/d w),  F_{k-1} = +k_b dtheta (d theta/d u),  F_k = -(F_{k+1} + F_{k-1})
// Rest angle: "regular" = 2 pi / N with the ring's orientation (the unstressed circle, MODEL §4.4.1 step 3),
// or "initial" = the angle of the initial bead polygon.
#include <cmath>
#include <numbers>

#include "engine/effects/effects.hpp"

namespace cellsim::effects {
namespace {

double turningAngle(const WallState& w, std::size_t k) {
    const std::size_t km = w.prev(k), kp = w.next(k);
    const double ux = w.x[k] - w.x[km], uy = w.y[k] - w.y[km];
    const double wx = w.x[kp] - w.x[k], wy = w.y[kp] - w.y[k];
    return std::atan2(ux * wy - uy * wx, ux * wx + uy * wy);
}

class WallBending final : public Effect {
public:
    using Effect::Effect;
    void configure(World& world) override {
        kb_ = params_.real("stiffness_N_m_rad");
        const auto& w = world.wall;
        const std::size_t n = w.size();
        rest_.assign(n, 0.0);
        if (n < 3) return;
        if (params_.choice("rest_angle") == "initial") {
            if (!captured_) {
                for (std::size_t k = 0; k < n; ++k) rest_initial_.push_back(turningAngle(w, k));
                captured_ = true;
            }
            rest_ = rest_initial_;
        } else {
            double twice_area = 0;
            for (std::size_t k = 0; k < n; ++k) {
                const std::size_t k1 = w.next(k);
                twice_area += w.x[k] * w.y[k1] - w.x[k1] * w.y[k];
            }
            // Each ring's regular polygon (one ring: 2 pi / N_w at every bead).
            for (std::size_t r = 0; r < w.rings(); ++r)
                for (std::size_t k = w.ringBegin(r); k < w.ringEnd(r); ++k)
                    rest_[k] = (twice_area >= 0 ? 1.0 : -1.0) * 2.0 * std::numbers::pi /
                               static_cast<double>(w.ringEnd(r) - w.ringBegin(r));
        }
    }
    void run(Phase, World& world) override {
        auto& w = world.wall;
        const std::size_t n = w.size();
        if (n < 3) return;
        double energy = 0;
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t km = w.prev(k), kp = w.next(k);
            const double ux = w.x[k] - w.x[km], uy = w.y[k] - w.y[km];
            const double wx = w.x[kp] - w.x[k], wy = w.y[kp] - w.y[k];
            const double u2 = ux * ux + uy * uy, w2 = wx * wx + wy * wy;
            if (u2 == 0 || w2 == 0) continue;
            const double dtheta = std::atan2(ux * wy - uy * wx, ux * wx + uy * wy) - rest_[k];
            energy += 0.5 * kb_ * dtheta * dtheta;
            const double s = kb_ * dtheta;
            const double fpx = -s * (-wy / w2), fpy = -s * (wx / w2);  // on k+1
            const double fmx = s * (uy / u2), fmy = s * (-ux / u2);    // on k-1
            w.fx[kp] += fpx;
            w.fy[kp] += fpy;
            w.fx[km] += fmx;
            w.fy[km] += fmy;
            w.fx[k] -= fpx + fmx;
            w.fy[k] -= fpy + fmy;
        }
        world.wall_elastic_energy_J += energy;
    }
    void serializeState(StateArchive& ar) override {
        ar.io(captured_);
        ar.io(rest_initial_);
    }
    StepLimit stepLimit(const World& world) const override {
        // Zig-zag mode: bead displacement u changes each turning angle by 4u/l0, so the effective bead
        // stiffness is 16 k_b / l0^2 and dt < 2/omega = (l0/2) sqrt(m_w / k_b).
        if (world.wall.size() < 3 || world.wall.fixed || kb_ <= 0) return {};
        double l0 = world.wall.rest_length_m[0];
        for (double l : world.wall.rest_length_m) l0 = std::min(l0, l);
        return {0.5 * l0 * std::sqrt(world.wall.bead_mass_kg / kb_), "wall bending zig-zag mode"};
    }

private:
    double kb_ = 0;
    bool captured_ = false;
    std::vector<double> rest_, rest_initial_;
};

const std::vector<ParamSpec>& specs() {
    static const std::vector<ParamSpec> s = {
        realParam("stiffness_N_m_rad", "N m rad^-1", 1e-10, 0.0, 1e-5,
                  "bending constant k_b (beam estimate E I / l0 = 9.2e-8; drying recipe 1e-10 to 3e-10, MODEL §2.3, §4.4)",
                  true),
        choiceParam("rest_angle", {"regular", "initial"}, 0,
                    "rest turning angle: 2 pi/N (regular polygon) or that of the initial bead polygon"),
    };
    return s;
}

}  // namespace

EffectInfo wallBendingInfo() {
    return {"wall_bending", "angular bending springs at the wall beads (MODEL §2.3, optional)",
            phaseBit(Phase::Forces), specs(),
            [](ParamSet ps) { return std::make_unique<WallBending>(std::move(ps)); }};
}

}  // namespace cellsim::effects
