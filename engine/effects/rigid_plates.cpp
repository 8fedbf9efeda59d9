// Two rigid flat plates squeezing the cell (mechanical loading; docs/compression.md). The plates are parallel
// lines at any angle, either side of the cell. A bead or fluid particle a distance s in front of a plate feels
// the repulsive Lennard-Jones contact law of MODEL §2.4/§2.5 along the plate's normal,
//   F = f0 [ (r0/s)^p1 - (r0/s)^p2 ]   for s < r0,  zero beyond,
// bounded below s = 0.8 r0 like the other contacts; the plate takes the reaction. Wall beads are what touch the
// plates; the fluid is pushed too, so nothing can leak past a plate. The gap between the wall's mid-lines is the
// plate separation less twice the standoff r0 (where an unloaded bead rests).
// Modes: "off" (no plates), "gap" (the gap moves at speed_m_s towards its target, then holds it), "force" (the
// gap follows the load towards target_force_N). The plates are placed touching the cell when first switched on.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/effects/effects.hpp"
#include "engine/effects/lennard_jones.hpp"

namespace cellsim::effects {
namespace {

enum Mode : int { kOff = 0, kGap = 1, kForce = 2 };

class RigidPlates final : public Effect {
public:
    using Effect::Effect;
    void configure(World& world) override {
        mode_ = static_cast<int>(params_.real("mode"));
        f0_N_ = params_.real("strength_N");
        r0_m_ = params_.real("zero_force_distance_m");
        p1_ = params_.integer("repulsive_exponent");
        p2_ = params_.integer("attractive_exponent");
        law_ = BoundedLennardJones(r0_m_, p1_, p2_, 0.0, params_.real("linear_below_ratio"));
        speed_m_s_ = params_.real("speed_m_s");
        target_strain_ = params_.real("target_strain");
        target_gap_m_ = params_.real("target_gap_m");
        target_force_N_ = params_.real("target_force_N");
        gain_m_s_N_ = params_.real("force_gain_m_s_N");
        angle_rad_ = params_.real("angle_deg") * std::numbers::pi / 180.0;
        world.plates = state_;  // after a load: the plates as saved
    }

    void run(Phase, World& world) override {
        if (mode_ == kOff) {
            state_ = PlateReadings{};
            world.plates = state_;
            return;
        }
        if (!state_.engaged) engage(world);
        pressParticles(world);
        moveForNextStep(world.dt_s);
        world.plates = state_;
    }

    StepLimit stepLimit(const World& world) const override {
        // Pair stiffness f0 |phi'(0.8)| / r0 (the bounded law's stiffest) on the lighter of a wall bead and a
        // fluid particle against an immovable plate; a plate may move at most r0/10 per step.
        if (mode_ == kOff || f0_N_ <= 0) return {};
        return {rigidContactStepLimit_s(world, f0_N_, r0_m_, p1_, p2_, speed_m_s_),
                "rigid plates contact 2/omega at s = 0.8 r0, plate travel r0/10 per step"};
    }

    void serializeState(StateArchive& ar) override {
        PlateReadings& s = state_;
        ar.io(s.engaged);
        for (double* v : {&s.axis_x, &s.axis_y, &s.centre_x_m, &s.centre_y_m, &s.separation_m, &s.gap_m,
                          &s.contact_gap_m, &s.force_a_N, &s.force_b_N, &s.contact_a_m, &s.contact_b_m})
            ar.io(*v);
    }

private:
    // Place the plates just touching the wall: normal to the axis at angle_deg from y, at the wall's extremes.
    void engage(const World& world) {
        const auto& w = world.wall;
        PlateReadings s;
        s.engaged = true;
        s.axis_x = -std::sin(angle_rad_);
        s.axis_y = std::cos(angle_rad_);
        double lo = 1e300, hi = -1e300, cx = 0, cy = 0;
        for (std::size_t k = 0; k < w.size(); ++k) {
            const double p = s.axis_x * w.x[k] + s.axis_y * w.y[k];
            lo = std::min(lo, p);
            hi = std::max(hi, p);
            cx += w.x[k];
            cy += w.y[k];
        }
        if (w.size() == 0) lo = hi = 0;
        const double n = std::max<double>(1.0, static_cast<double>(w.size()));
        cx /= n;
        cy /= n;
        // Centre: the centroid moved along the axis to midway between the extremes.
        const double shift = 0.5 * (lo + hi) - (s.axis_x * cx + s.axis_y * cy);
        s.centre_x_m = cx + shift * s.axis_x;
        s.centre_y_m = cy + shift * s.axis_y;
        s.gap_m = hi - lo;
        s.contact_gap_m = s.gap_m;
        s.separation_m = s.gap_m + 2.0 * r0_m_;
        state_ = s;
    }

    // The contact force of one plate on a particle at distance d in front of it (> 0 pushes it away) [N].
    double contactForce(double d) const {
        if (d >= r0_m_) return 0.0;
        return f0_N_ * law_.forceOverF0(d, d > 0 ? 1.0 / d : 0.0);
    }

    void pressParticles(World& world) {
        PlateReadings& s = state_;
        const double half = 0.5 * s.separation_m;
        auto& w = world.wall;
        bead_load_a_.assign(w.size(), 0.0);
        bead_load_b_.assign(w.size(), 0.0);
        double load_a = 0, load_b = 0;
        // Plate A at +half along the axis pushes along -axis; plate B at -half pushes along +axis.
        auto press = [&](double x, double y, double& fx, double& fy, double* la, double* lb) {
            const double p = s.axis_x * (x - s.centre_x_m) + s.axis_y * (y - s.centre_y_m);
            const double fa = contactForce(half - p), fb = contactForce(p + half);
            const double net = fb - fa;
            fx += net * s.axis_x;
            fy += net * s.axis_y;
            load_a += fa;
            load_b += fb;
            if (la) *la = fa;
            if (lb) *lb = fb;
        };
        if (!w.fixed)
            for (std::size_t k = 0; k < w.size(); ++k) press(w.x[k], w.y[k], w.fx[k], w.fy[k], &bead_load_a_[k], &bead_load_b_[k]);
        auto& f = world.fluid;
        for (std::size_t a = 0; a < f.size(); ++a) press(f.x[a], f.y[a], f.fx[a], f.fy[a], nullptr, nullptr);
        s.force_a_N = load_a;
        s.force_b_N = load_b;
        // Contact length: the beads carrying at least half the plate's largest bead load, each standing for one
        // mean element length (a flat contact loads its beads evenly; the curved wall leaving it, little).
        double perimeter = 0;
        for (std::size_t k = 0; k < w.size(); ++k) {
            const std::size_t k1 = w.next(k);
            perimeter += std::hypot(w.x[k1] - w.x[k], w.y[k1] - w.y[k]);
        }
        const double element = w.size() ? perimeter / static_cast<double>(w.size()) : 0.0;
        s.contact_a_m = contactLength(bead_load_a_, element);
        s.contact_b_m = contactLength(bead_load_b_, element);
    }

    static double contactLength(const std::vector<double>& load, double element_m) {
        const double peak = load.empty() ? 0.0 : *std::max_element(load.begin(), load.end());
        if (peak <= 0) return 0.0;
        const auto n = std::count_if(load.begin(), load.end(), [&](double l) { return l >= 0.5 * peak; });
        return static_cast<double>(n) * element_m;
    }

    void moveForNextStep(double dt_s) {
        PlateReadings& s = state_;
        double rate = 0;  // d(gap)/dt [m/s]
        if (mode_ == kGap) {
            const double target = target_gap_m_ > 0 ? target_gap_m_ : (1.0 - target_strain_) * s.contact_gap_m;
            const double diff = target - s.gap_m;
            const double step = speed_m_s_ * dt_s;
            rate = (std::abs(diff) <= step ? diff : std::copysign(step, diff)) / dt_s;
        } else if (mode_ == kForce) {
            // Close while the load is below its target, open while above, at most at speed_m_s.
            rate = std::clamp(-gain_m_s_N_ * (target_force_N_ - s.force_N()), -speed_m_s_, speed_m_s_);
        }
        s.gap_m = std::max(0.0, s.gap_m + rate * dt_s);
        s.separation_m = s.gap_m + 2.0 * r0_m_;
    }

    PlateReadings state_;
    std::vector<double> bead_load_a_, bead_load_b_;  // this step's load of each bead on each plate [N]
    int mode_ = kOff;
    double f0_N_ = 0, r0_m_ = 0, speed_m_s_ = 0, target_strain_ = 0, target_gap_m_ = 0, target_force_N_ = 0;
    double gain_m_s_N_ = 0, angle_rad_ = 0;
    int p1_ = 12, p2_ = 4;
    BoundedLennardJones law_{1, 12, 4, 0, 0};
};

const std::vector<ParamSpec>& specs() {
    static const std::vector<ParamSpec> s = [] {
        std::vector<ParamSpec> v = {
            choiceParam("mode", {"off", "gap", "force"}, 0,
                        "off: no plates; gap: the gap moves to its target at speed_m_s and holds; force: the gap "
                        "follows the load to target_force_N (placed touching the cell when switched on)"),
            realParam("angle_deg", "deg", 0.0, -180.0, 180.0,
                      "compression axis from the y axis (0: plates above and below the cell)"),
            realParam("speed_m_s", "m s^-1", 0.1, 0.0, 50.0,
                      "rate at which the gap between the plates closes or opens (each plate moves half of it)", true),
            realParam("target_strain", "1", 0.5, -1.0, 0.95,
                      "gap mode: target gap = (1 - strain) x the gap at first contact; < 0 opens past contact "
                      "(release)", true),
            realParam("target_gap_m", "m", 0.0, 0.0, 1e-2,
                      "gap mode: target gap between the wall's mid-lines; 0 = use target_strain", true),
            realParam("target_force_N", "N", 0.0, 0.0, 10.0, "force mode: the load each plate should carry", true),
            realParam("force_gain_m_s_N", "m s^-1 N^-1", 100.0, 0.0, 1e6,
                      "force mode: gap rate per newton of load error, capped at speed_m_s", true),
            realParam("strength_N", "N", 5e-4, 0.0, 1.0,
                      "contact force scale f0: one bead's share of a 2 MPa turgor load (P l0 H) carried at "
                      "s = 0.9 r0 (MODEL §2.4 calibration)"),
            realParam("zero_force_distance_m", "m", 1.5e-6, 1e-8, 1e-4,
                      "r0: the contact acts for s < r0; the standoff of an unloaded bead (MODEL §2.5)"),
            intParam("repulsive_exponent", 12, 1, 24, "p1 (MODEL §0.4 P5: 12)"),
            intParam("attractive_exponent", 4, 0, 23, "p2 (MODEL §0.4 P5: 4)"),
            realParam("linear_below_ratio", "1", 0.8, 0.0, 1.0,
                      "below s = ratio * r0 the force grows linearly (bounded stiffness); 0 = the pure power law"),
        };
        v[0].live = true;
        return v;
    }();
    return s;
}

}  // namespace

EffectInfo rigidPlatesInfo() {
    return {"rigid_plates",
            "two rigid flat plates pressing the cell at a set speed, gap or force (MODEL §2.4/§2.5 contact)",
            phaseBit(Phase::Forces), specs(),
            [](ParamSet ps) { return std::make_unique<RigidPlates>(std::move(ps)); }};
}

}  // namespace cellsim::effects
