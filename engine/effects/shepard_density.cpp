// Shepard-normalised summation density (MODEL §2.7 option 2, Liu & Liu sum_density with nor_density):
//   rho_a = sum_b mu_b W_ab / sum_b (mu_b / rho_b) W_ab,      sums over b including b = a, mu_b = m_b / H
// (H cancels in the ratio). A scene lists this effect or continuity_density, not both.
// The ratio is a kernel-weighted mean of the neighbours' densities: it removes the edge truncation of plain
// summation but carries no compression of its own (MODEL §4.4.2), so form = "filter" (the default) is the
// continuity equation, as continuity_density, re-initialised by this pass every `interval_steps` steps. The
// pass runs in the Density phase on rho* and shifts rho^(n-1/2) by the same amount, so the leapfrog carries the
// filtered density on (MODEL §5.1); the effect sits after `pressure` in the registry (a one-step lag).
// form = "summation", the pass alone, is kept to show MODEL §4.4.2's failure. Accuracy and cost against
// continuity density: docs/accuracy.md.
#include "engine/effects/effects.hpp"
#include "engine/effects/continuity_density.hpp"

namespace cellsim::effects {
namespace {

class ShepardDensity final : public Effect {
public:
    using Effect::Effect;
    void configure(World& world) override {
        interval_ = static_cast<std::uint64_t>(params_.integer("interval_steps"));
        continuity_ = params_.choice("form") == "filter";
        world.request.fluid_pairs = true;
        world.request.kernel_values = true;  // the pass needs W itself, not only its gradient
    }
    void run(Phase, World& world) override {
        if (continuity_) addContinuityRatesOverStoredPairs(world);
        if (world.step % interval_ == 0) shepardPass(world);
    }

private:
    void shepardPass(World& world) {
        auto& f = world.fluid;
        const auto& p = world.fluid_pairs;
        const std::size_t n = f.size();
        const double w0 = KernelEvaluator(world.kernel, world.smoothing_length_m)(0.0).w;
        // Self terms first (b = a), then every active pair once for both particles. The masses are used
        // without 1/H: it cancels between numerator and denominator.
        num_.resize(n);
        den_.resize(n);
        for (std::size_t a = 0; a < n; ++a) {
            num_[a] = f.mass[a] * w0;
            den_[a] = f.mass[a] / f.rho_pred[a] * w0;
        }
        for (std::size_t q = 0; q < p.count; ++q) {
            const std::uint32_t a = p.i[q], b = p.j[q];
            const double w = p.w[q];
            num_[a] += f.mass[b] * w;
            num_[b] += f.mass[a] * w;
            den_[a] += f.mass[b] / f.rho_pred[b] * w;
            den_[b] += f.mass[a] / f.rho_pred[a] * w;
        }
        for (std::size_t a = 0; a < n; ++a) {
            const double filtered = num_[a] / den_[a];  // den_ >= m_a W(0) / rho_a > 0
            f.rho[a] += filtered - f.rho_pred[a];
            f.rho_pred[a] = filtered;
        }
    }

    std::uint64_t interval_ = 1;
    bool continuity_ = true;
    std::vector<double> num_, den_;  // sum m_b W_ab [kg m^-2], sum (m_b/rho_b) W_ab [m]; kept to avoid allocation
};

const std::vector<ParamSpec>& specs() {
    static const std::vector<ParamSpec> s = {
        intParam("interval_steps", 1, 1, 1000000,
                 "steps between Shepard passes; continuity density in between (1 = every step, MODEL §4.4.2)"),
        choiceParam("form", {"filter", "summation"}, 0,
                    "filter: continuity every step, Shepard pass every interval_steps; summation: the pass alone "
                    "(density held between passes; the prototype's failing form, MODEL §4.4.2)"),
    };
    return s;
}

}  // namespace

EffectInfo shepardDensityInfo() {
    return {"shepard_density",
            "continuity density re-initialised by Shepard-normalised summation every k steps (MODEL §2.7 option 2)",
            phaseBit(Phase::Density), specs(),
            [](ParamSet ps) { return std::make_unique<ShepardDensity>(std::move(ps)); }};
}

}  // namespace cellsim::effects
