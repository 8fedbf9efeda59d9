// Shepard-normalised summation density (MODEL §2.7 option 2, Liu & Liu sum_density with nor_density):
//   rho_a = sum_b mu_b W_ab / sum_b (mu_b / rho_b) W_ab,      sums over b including b = a, mu_b = m_b / H
// (H cancels in the ratio). A scene lists this effect or continuity_density, not both.
//
// What the formula is: mu_b W_ab = rho_b (mu_b/rho_b) W_ab, so rho_a is the kernel-weighted mean of the
// neighbours' densities with weights V_b W_ab (V_b = mu_b/rho_b, the particle areas). The normalisation removes
// the edge truncation of plain summation (rho ~ 0.5-0.7 rho0 at the free edge, MODEL §2.7), but it also means
// the pass carries no compression signal of its own: a uniformly compressed lattice with uniform rho_b returns
// rho_b unchanged. Compression enters only through rho_b. Used alone every step, the density is only smoothed
// (and scaled with the mass by the water exchange, MODEL §2.7): no response to the volume, the failure MODEL
// §4.4.2 reports (uniform rho, no pressure response, NaN at r -> 0).
//
// So the effect (form = "filter", the default) is the continuity equation, exactly as continuity_density
// (MODEL §2.7 option 1), every step, re-initialised by the Shepard pass every `interval_steps` steps: a
// periodic density filter. The pass runs in the Density phase at x^n on rho* (both at step n); it sets rho* to
// the filtered value and shifts the half-step density rho^(n-1/2) by the same amount, so the leapfrog carries
// the filtered density on (MODEL §5.1). The effect sits after `pressure` in the registry, so the equation of
// state sees the filtered density from the next step on (a one-step lag). form = "summation" is the pass alone,
// the density held between passes: kept only so the study can show MODEL §4.4.2's failure.
//
// Measured (`cellsim bench accuracy`, docs/accuracy.md; N_f = 500, dt = 0.75 of the limit):
//  * filter every step (the default): stable fresh and dried; the edge layer's compression history is
//    filtered away (all-particle mean pressure = interior turgor, rho uniform to 1e-4), the fresh steady state
//    comes 2.3x sooner (66 us instead of 154 us simulated), but the wall reads low: Young-Laplace -2.0 % and
//    hoop strain -2.1 % (continuity density: +1.6 %, +1.6 %), dried A/A0 +1.9 % against the finest run
//    (continuity: +0.6 %). Not more accurate, so no preset uses it.
//  * filter every 20 steps: the same errors, and each pass kicks the settling cell (steady at 204 us).
//  * summation every step: turgor then follows the mass alone (P = K(M/M0 - 1), no response to the
//    volume): fresh Young-Laplace -24 %; in the dried state (Psi_e = -0.75 MPa) the fluid collapses to
//    A/A0 = 0.06 (continuity density: 0.41), particles crowding towards r -> 0 so that each simulated us costs
//    20x more - the collapse that ended in NaN in the prototype. The pass must not replace the continuity
//    equation.
#include "engine/effects/effects.hpp"
#include "engine/effects/fluid_pair_terms.hpp"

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
        if (continuity_) continuityRate(world);
        if (world.step % interval_ == 0) shepardPass(world);
    }

private:
    // d rho_a/dt = sum_b mu_b (v_a - v_b) . grad_a W_ab: continuity_density's term, over the stored pairs.
    static void continuityRate(World& world) {
        FluidPairTerms continuity;
        continuity.continuity = true;
        sumStoredPairs(world, continuity);
    }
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
