// Wall element spring (MODEL §2.1). Element k joins beads k and k+1; stretch lambda = l / l0.
//   tension  (lambda >= 1):  T = G t_w H (lambda - lambda^-3)     incompressible neo-Hookean, plane strain
//   compression (lambda < 1): T = k_s (l - l0),  k_s = 4 G t_w H / l0   (linear branch, default: a thin wall
//   buckles rather than stiffening, and the neo-Hookean tangent at lambda = 0.8 would break dt, MODEL §5.3)
// Force on k: +T e, on k+1: -T e, with e the unit vector from k to k+1.
// G is the scene's modulus times world.wall_modulus_factor (1 unless wall_stiffening changes it with moisture).
#include <algorithm>
#include <cmath>

#include "engine/effects/effects.hpp"

namespace cellsim::effects {
namespace {

enum class Branch { NeoHookean, Linear, None };

class WallSpring final : public Effect {
public:
    using Effect::Effect;
    void configure(World& world) override {
        shear_Pa_ = params_.real("shear_modulus_Pa");
        tension_ = params_.choice("tension_law") == "linear" ? Branch::Linear : Branch::NeoHookean;
        const std::string& c = params_.choice("compression_law");
        compression_ = c == "neo_hookean" ? Branch::NeoHookean : c == "tension_only" ? Branch::None : Branch::Linear;
        gth_N_ = shear_Pa_ * world.wall_thickness_m * world.height_m;
    }
    void run(Phase, World& world) override {
        auto& w = world.wall;
        const std::size_t n = w.size();
        w.tension_N.resize(n);
        const double gth_N = gth_N_ * world.wall_modulus_factor;
        double energy = 0;
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t k1 = w.next(k);
            const double dx = w.x[k1] - w.x[k], dy = w.y[k1] - w.y[k];
            const double l = std::sqrt(dx * dx + dy * dy);
            const double l0 = w.rest_length_m[k];
            const double lambda = l / l0;
            const Branch b = lambda >= 1.0 ? tension_ : compression_;
            double t = 0;
            switch (b) {
            case Branch::NeoHookean: {
                const double inv = 1.0 / lambda;
                t = gth_N * (lambda - inv * inv * inv);
                // W = (G/2)(lambda^2 + lambda^-2 - 2) per reference volume l0 t_w H.
                energy += 0.5 * gth_N * l0 * (lambda * lambda + inv * inv - 2.0);
                break;
            }
            case Branch::Linear: {
                const double ks = 4.0 * gth_N / l0;
                t = ks * (l - l0);
                energy += 0.5 * ks * (l - l0) * (l - l0);
                break;
            }
            case Branch::None: break;
            }
            w.tension_N[k] = t;
            if (l > 0) {
                const double fx = t * dx / l, fy = t * dy / l;
                w.fx[k] += fx;
                w.fy[k] += fy;
                w.fx[k1] -= fx;
                w.fy[k1] -= fy;
            }
        }
        world.wall_elastic_energy_J += energy;
    }
    StepLimit stepLimit(const World& world) const override {
        // Highest axial mode of a ring chain: omega_max = 2 sqrt(k_tangent / m_w); leapfrog needs omega dt < 2,
        // so dt < sqrt(m_w / k_tangent) (MODEL §5.3). The tangent is largest at lambda = 1 (4GtH/l0) for the
        // default laws; with the neo-Hookean compression branch it is taken at lambda = 0.8 (factor (1+3/0.8^4)/4).
        if (world.wall.size() == 0 || world.wall.fixed) return {};
        const double l0 = *std::min_element(world.wall.rest_length_m.begin(), world.wall.rest_length_m.end());
        double k = 4.0 * gth_N_ * world.wall_modulus_factor / l0;
        if (compression_ == Branch::NeoHookean) k *= (1.0 + 3.0 / std::pow(0.8, 4)) / 4.0;
        return {std::sqrt(world.wall.bead_mass_kg / k), "wall spring chain 2/omega_max"};
    }

private:
    double shear_Pa_ = 0, gth_N_ = 0;
    Branch tension_ = Branch::NeoHookean, compression_ = Branch::Linear;
};

const std::vector<ParamSpec>& specs() {
    static const std::vector<ParamSpec> s = {
        realParam("shear_modulus_Pa", "Pa", 80e6, 1e3, 1e11, "wall shear modulus G (seed Table 1: 80 MPa)", true),
        choiceParam("tension_law", {"neo_hookean", "linear"}, 0,
                    "law for lambda >= 1: neo-Hookean plane strain G t H (lambda - lambda^-3), or linear k_s (l - l0)"),
        choiceParam("compression_law", {"linear", "neo_hookean", "tension_only"}, 0,
                    "law for lambda < 1: linear k_s (l - l0) (MODEL §2.1 default), neo-Hookean, or no force"),
    };
    return s;
}

}  // namespace

EffectInfo wallSpringInfo() {
    return {"wall_spring", "neo-Hookean wall element spring with linear compression branch (MODEL §2.1)",
            phaseBit(Phase::Forces), specs(),
            [](ParamSet ps) { return std::make_unique<WallSpring>(std::move(ps)); }};
}

}  // namespace cellsim::effects
