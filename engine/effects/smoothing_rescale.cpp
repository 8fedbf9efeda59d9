// Smoothing length following the particle mass (MODEL §4.4.1 step 5, §4.4.2): as water leaves, the uniform
// mass scaling shrinks each particle's volume, so the spacing falls like sqrt(m); with h fixed the neighbour
// count grows (2h/Delta = 4.4 at X/X0 = 0.3) and with it the cost per step. Every `interval_steps` steps:
//   h = h_ref sqrt(m / m_ref)                       (h_ref, m_ref: the values when the effect is first enabled)
// and, because continuity density never sees a change of h, each density is corrected by the ratio of the
// summation densities at the new and the old h at the current positions (the h-consistent update of §4.4.2,
// which removed the +1..+3 % packing drift the prototype found):
//   rho_a <- rho_a * sum_b m_b W_ab(h_new) / sum_b m_b W_ab(h_old)      (sums include b = a)
// The pair blocks hold every pair to 2h_old + skin (the Verlet list's reach), which covers 2h_new for the small
// steps of h between updates.
#include <cmath>
#include <vector>

#include "engine/effects/effects.hpp"

namespace cellsim::effects {
namespace {

class SmoothingRescale final : public Effect {
public:
    using Effect::Effect;
    void configure(World& world) override {
        interval_ = static_cast<std::uint64_t>(params_.integer("interval_steps"));
        enabled_ = params_.boolean("enabled");
        if (!enabled_) captured_ = false;  // re-enabling takes a new reference
        world.request.fluid_blocks = true;  // the pairs only: the sums below compute their distances
    }
    void run(Phase, World& world) override {
        if (!enabled_ || world.fluid.size() == 0 || world.step % interval_ != 0) return;
        double m = 0;
        for (double v : world.fluid.mass) m += v;
        m /= static_cast<double>(world.fluid.size());
        if (!captured_) {
            h_ref_m_ = world.smoothing_length_m;
            m_ref_kg_ = m;
            captured_ = true;
            return;
        }
        const double h_old = world.smoothing_length_m;
        const double h_new = h_ref_m_ * std::sqrt(m / m_ref_kg_);
        if (h_new == h_old) return;
        correctDensity(world, h_old, h_new);
        world.smoothing_length_m = h_new;  // the neighbour search rebuilds its lists for the new h
    }
    void serializeState(StateArchive& ar) override {
        ar.io(captured_);
        ar.io(h_ref_m_);
        ar.io(m_ref_kg_);
    }

private:
    void correctDensity(World& world, double h_old, double h_new) {
        auto& f = world.fluid;
        const std::size_t n = f.size();
        const KernelEvaluator k_old(world.kernel, h_old), k_new(world.kernel, h_new);
        const double w0_old = k_old(0.0).w, w0_new = k_new(0.0).w;
        sum_old_.resize(n);
        sum_new_.resize(n);
        for (std::size_t a = 0; a < n; ++a) {
            sum_old_[a] = f.mass[a] * w0_old;
            sum_new_[a] = f.mass[a] * w0_new;
        }
        // Every pair once: slot s against the slots above it in its blocks (engine/step/pair_blocks.hpp).
        const auto& blocks = world.fluid_blocks;
        constexpr std::size_t kW = FluidPairBlocks::kWidth;
        for (std::size_t s = 0; s < blocks.slot_particle.size(); ++s) {
            const std::uint32_t a = blocks.slot_particle[s];
            if (a == FluidPairBlocks::kEmpty) continue;
            for (std::uint32_t e = blocks.entry_start[s]; e < blocks.entry_start[s + 1]; ++e)
                for (std::size_t t = kW * blocks.entry_block[e]; t < kW * blocks.entry_block[e] + kW; ++t) {
                    const std::uint32_t b = blocks.slot_particle[t];
                    if (t <= s || b == FluidPairBlocks::kEmpty) continue;
                    const double dx = f.x[a] - f.x[b], dy = f.y[a] - f.y[b];
                    // not std::hypot: slower, and micrometres cannot overflow
                    const double r = std::sqrt(dx * dx + dy * dy);
                    const double wo = k_old(r).w, wn = k_new(r).w;
                    sum_old_[a] += f.mass[b] * wo;
                    sum_old_[b] += f.mass[a] * wo;
                    sum_new_[a] += f.mass[b] * wn;
                    sum_new_[b] += f.mass[a] * wn;
                }
        }
        for (std::size_t a = 0; a < n; ++a) f.rho[a] *= sum_new_[a] / sum_old_[a];
    }

    std::uint64_t interval_ = 100;
    bool enabled_ = true, captured_ = false;
    double h_ref_m_ = 0, m_ref_kg_ = 0;
    std::vector<double> sum_old_, sum_new_;  // summation densities times H [kg m^-2], kept to avoid allocation
};

const std::vector<ParamSpec>& specs() {
    static const std::vector<ParamSpec> s = {
        intParam("interval_steps", 100, 1, 1000000, "steps between updates of h (MODEL §4.4.1: 100)"),
        boolParam("enabled", true, "follow the mass from now on (a stage may switch it on after the fresh state)"),
    };
    return s;
}

}  // namespace

EffectInfo smoothingRescaleInfo() {
    return {"smoothing_rescale",
            "smoothing length h follows sqrt(particle mass), with the h-consistent density update (MODEL §4.4.2)",
            phaseBit(Phase::Transport), specs(),
            [](ParamSet ps) { return std::make_unique<SmoothingRescale>(std::move(ps)); }};
}

}  // namespace cellsim::effects
