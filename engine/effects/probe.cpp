// A round indenter (the app's mouse probe, docs/compression.md): a rigid disc of radius R_p that follows a
// target position at up to speed_m_s and pushes wall beads and fluid particles out of it with the repulsive
// contact law of MODEL §2.4/§2.5, F = f0 [(r0/s)^12 - (r0/s)^4] for s < r0, s the distance from the disc's
// rim, bounded below 0.8 r0. The disc takes the reaction: the force the cell puts on the probe is recorded.
// It appears at its target as a point and grows to R_p at speed_m_s, its rim moving no faster than the disc
// may travel: a probe put down on the cell (a click inside it) would otherwise start with whole layers of
// particles inside its rim, all at the bounded force at once.
#include <algorithm>
#include <cmath>

#include "engine/effects/effects.hpp"
#include "engine/effects/lennard_jones.hpp"

namespace cellsim::effects {
namespace {

class Probe final : public Effect {
public:
    using Effect::Effect;
    void configure(World& world) override {
        enabled_ = params_.boolean("enabled");
        radius_m_ = params_.real("radius_m");
        speed_m_s_ = params_.real("speed_m_s");
        target_x_m_ = params_.real("target_x_m");
        target_y_m_ = params_.real("target_y_m");
        f0_N_ = params_.real("strength_N");
        r0_m_ = params_.real("zero_force_distance_m");
        law_ = BoundedLennardJones(r0_m_, 12, 4, 0.0, 0.8);
        state_.radius_m = std::min(state_.radius_m, radius_m_);  // a smaller R_p at once, a larger one grown to
        world.probe = state_;
    }

    void run(Phase, World& world) override {
        if (!enabled_) {
            state_ = ProbeReadings{};
            world.probe = state_;
            return;
        }
        if (!state_.engaged) {  // appears at its target, as a point
            state_.engaged = true;
            state_.x_m = target_x_m_;
            state_.y_m = target_y_m_;
            state_.radius_m = 0;
        }
        const double radius_m = state_.radius_m;
        double fx_sum = 0, fy_sum = 0;
        auto press = [&](double x, double y, double& fx, double& fy) {
            const double dx = x - state_.x_m, dy = y - state_.y_m;
            const double r = std::sqrt(dx * dx + dy * dy);
            const double s = r - radius_m;
            if (s >= r0_m_ || r == 0.0) return;
            const double f = f0_N_ * law_.forceOverF0(s, s > 0 ? 1.0 / s : 0.0);
            fx += f * dx / r;
            fy += f * dy / r;
            fx_sum -= f * dx / r;
            fy_sum -= f * dy / r;
        };
        auto& w = world.wall;
        if (!w.fixed)
            for (std::size_t k = 0; k < w.size(); ++k) press(w.x[k], w.y[k], w.fx[k], w.fy[k]);
        auto& f = world.fluid;
        for (std::size_t a = 0; a < f.size(); ++a) press(f.x[a], f.y[a], f.fx[a], f.fy[a]);
        state_.force_x_N = fx_sum;
        state_.force_y_N = fy_sum;
        // Grow towards R_p and move towards the target for the next step, each at most speed_m_s.
        state_.radius_m = std::min(radius_m_, radius_m + speed_m_s_ * world.dt_s);
        const double ex = target_x_m_ - state_.x_m, ey = target_y_m_ - state_.y_m;
        const double dist = std::hypot(ex, ey), step = speed_m_s_ * world.dt_s;
        if (dist <= step) {
            state_.x_m = target_x_m_;
            state_.y_m = target_y_m_;
        } else if (dist > 0) {
            state_.x_m += ex / dist * step;
            state_.y_m += ey / dist * step;
        }
        world.probe = state_;
    }

    StepLimit stepLimit(const World& world) const override {
        if (!enabled_ || f0_N_ <= 0) return {};
        return {rigidContactStepLimit_s(world, f0_N_, r0_m_, 12, 4, speed_m_s_),
                "probe contact 2/omega at s = 0.8 r0, probe travel r0/10 per step"};
    }

    void serializeState(StateArchive& ar) override {
        ar.io(state_.engaged);
        for (double* v : {&state_.x_m, &state_.y_m, &state_.radius_m, &state_.force_x_N, &state_.force_y_N}) ar.io(*v);
    }

private:
    ProbeReadings state_;
    bool enabled_ = false;
    double radius_m_ = 0, speed_m_s_ = 0, target_x_m_ = 0, target_y_m_ = 0, f0_N_ = 0, r0_m_ = 0;
    BoundedLennardJones law_{1, 12, 4, 0, 0};
};

const std::vector<ParamSpec>& specs() {
    static const std::vector<ParamSpec> s = [] {
        std::vector<ParamSpec> v = {
            boolParam("enabled", false, "the probe is in the scene (it appears at its target)"),
            realParam("radius_m", "m", 10e-6, 1e-7, 1e-3, "indenter radius R_p", true),
            realParam("target_x_m", "m", 0.0, -1.0, 1.0, "where the probe goes (the app: the mouse)", true),
            realParam("target_y_m", "m", 200e-6, -1.0, 1.0, "where the probe goes (the app: the mouse)", true),
            realParam("speed_m_s", "m s^-1", 1.0, 0.0, 50.0, "the fastest the probe follows its target", true),
            realParam("strength_N", "N", 5e-4, 0.0, 1.0, "contact force scale f0 (as rigid_plates, MODEL §2.4)"),
            realParam("zero_force_distance_m", "m", 1.5e-6, 1e-8, 1e-4, "r0 from the probe's rim (MODEL §2.5)"),
        };
        v[0].live = true;
        return v;
    }();
    return s;
}

}  // namespace

EffectInfo probeInfo() {
    return {"probe", "a round indenter following a target position, pushing the wall and fluid (MODEL §2.4/§2.5 contact)",
            phaseBit(Phase::Forces), specs(), [](ParamSet ps) { return std::make_unique<Probe>(std::move(ps)); }};
}

}  // namespace cellsim::effects
