// Wall-fluid Lennard-Jones-type contact via wall and virtual beads (MODEL §2.4, §0.4 P5):
//   F_a<-w = f0 [ (r0/r)^p1 - (r0/r)^p2 - shift ] e_aw   for r < r_c,   F_w<-a = -F_a<-w
// Default (12,4), shifted force, r0 = 3 um, r_c = 6 um, f0 = 6e-5 N: the quietest form measured (P5).
// A cutoff at r0 makes it repulsive only (MODEL §4.4.1 recipe step 2).
// A virtual bead's reaction is split 1/2-1/2 onto its two wall beads (MODEL §1.3).
#include <algorithm>
#include <cmath>

#include "engine/effects/effects.hpp"
#include "engine/effects/lennard_jones.hpp"
#include "engine/core/worker_pool.hpp"

namespace cellsim::effects {
namespace {

class WallFluidContact final : public Effect {
    // From this many fluid particles the contact is summed per half of the fluid (below: one pass). Part of
    // the arithmetic (the order of each bead's reactions), so fixed here and not tied to the thread pool's
    // split size, which only decides who runs a half: changing it changes results in between by round-off.
    static constexpr std::uint32_t kHalvesFrom = 4096;

public:
    using Effect::Effect;
    void configure(World& world) override {
        f0_N_ = params_.real("strength_N");
        r0_m_ = params_.real("zero_force_distance_m");
        rc_m_ = std::max(params_.real("cutoff_m"), r0_m_);
        p1_ = params_.integer("repulsive_exponent");
        p2_ = params_.integer("attractive_exponent");
        // Shifted force: subtract the force at the cutoff so it vanishes continuously there.
        shift_ = params_.boolean("shifted_force") ? ljShape(r0_m_ / rc_m_, p1_, p2_) : 0.0;
        law_ = BoundedLennardJones(r0_m_, p1_, p2_, shift_, params_.real("linear_below_ratio"));
        world.request.contact_pairs = true;
        world.contact_r0_m = r0_m_;
        world.request.contact_cutoff_m = std::max(world.request.contact_cutoff_m, rc_m_);
    }
    void run(Phase, World& world) override {
        auto& w = world.wall;
        auto& v = world.virt;
        const std::size_t nw = w.size();
        const std::uint32_t n = static_cast<std::uint32_t>(world.fluid.size());
        if (n < kHalvesFrom) {  // one pass, on any thread count
            pairForces(world, 0, n, w.fx.data(), w.fy.data(), v.fx.data(), v.fy.data());
            return;
        }
        // The pairs of each half of the fluid on the thread that owns that half (WorkerPool::forHalves), so the
        // near-wall particles' forces stay in their thread's cache. The first half's reactions go straight onto
        // the beads, the second's into its own sums added after it: the same bits on any thread count.
        reaction_x_.resize(2 * nw);
        reaction_y_.resize(2 * nw);
        auto lane = [&](int l) {
            if (l == 0) {
                pairForces(world, 0, n / 2, w.fx.data(), w.fy.data(), v.fx.data(), v.fy.data());
            } else {
                std::fill(reaction_x_.begin(), reaction_x_.end(), 0.0);
                std::fill(reaction_y_.begin(), reaction_y_.end(), 0.0);
                pairForces(world, n / 2, n, reaction_x_.data(), reaction_y_.data(), reaction_x_.data() + nw,
                           reaction_y_.data() + nw);
            }
        };
        WorkerPool::forHalves(world.pool, n, lane);
        for (std::size_t c = 0; c < nw; ++c) {
            w.fx[c] += reaction_x_[c];
            w.fy[c] += reaction_y_[c];
            v.fx[c] += reaction_x_[nw + c];
            v.fy[c] += reaction_y_[nw + c];
        }
    }
    StepLimit stepLimit(const World& world) const override {
        // Pair stiffness f0 |phi'(s)| / r0 at s = r/r0 = 0.8 (deeper than the ~0.9 compression carrying the
        // fresh turgor, MODEL §2.4), acting on the reduced mass of a fluid particle and a wall bead.
        if (world.fluid.size() == 0 || f0_N_ <= 0) return {};
        const double k = f0_N_ * ljShapeSlope(0.8, p1_, p2_) / r0_m_;
        double m_f = world.fluid.mass[0];
        for (double m : world.fluid.mass) m_f = std::min(m_f, m);
        double inv_m = 1.0 / m_f;
        if (!world.wall.fixed && world.wall.bead_mass_kg > 0) inv_m += 1.0 / world.wall.bead_mass_kg;
        return {2.0 / std::sqrt(k * inv_m), "wall-fluid contact 2/omega at r = 0.8 r0"};
    }

private:
    // The contact of the fluid particles first .. last - 1; reactions subtracted from the given bead (bx, by)
    // and virtual bead (vx, vy) force arrays [N].
    void pairForces(World& world, std::uint32_t first, std::uint32_t last, double* bx, double* by, double* vx,
                    double* vy) const {
        // The default exponents (12, 4) with their powers unrolled: the same arithmetic without the loops.
        if (law_.p1() == 12 && law_.p2() == 4) pairForcesWith<12, 4>(world, first, last, bx, by, vx, vy);
        else pairForcesWith<0, 0>(world, first, last, bx, by, vx, vy);
    }
    template <int P1, int P2>  // P1 = 0: the law's exponents
    void pairForcesWith(World& world, std::uint32_t first, std::uint32_t last, double* bx, double* by, double* vx,
                        double* vy) const {
        auto& f = world.fluid;
        const auto& w = world.wall;
        const auto& v = world.virt;
        const auto& p = world.contact_pairs;
        const std::size_t nw = w.size();
        const double rc2 = rc_m_ * rc_m_;
        // Only the pairs that were within r_c + skin at the rebuild can be within r_c now.
        const std::size_t n = p.forcePairs();
        // The arrays as local pointers: a store through a double* cannot change them, so they stay in registers.
        const std::uint32_t *pair_fluid = p.fluid.data(), *pair_centre = p.centre.data();
        const double *fx_m = f.x.data(), *fy_m = f.y.data(), *wx = w.x.data(), *wy = w.y.data();
        const double *vx_m = v.x.data(), *vy_m = v.y.data();
        double *ffx = f.fx.data(), *ffy = f.fy.data();
        for (std::size_t q = 0; q < n; ++q) {
            const std::uint32_t a = pair_fluid[q], c = pair_centre[q];
            if (a < first || a >= last) continue;
            const bool is_bead = c < nw;
            const double cx = is_bead ? wx[c] : vx_m[c - nw];
            const double cy = is_bead ? wy[c] : vy_m[c - nw];
            const double dx = fx_m[a] - cx, dy = fy_m[a] - cy;
            const double r2 = dx * dx + dy * dy;
            if (r2 >= rc2 || r2 == 0.0) continue;
            const double r = std::sqrt(r2), inv_r = 1.0 / r;
            const double mag = f0_N_ * (P1 > 0 ? law_.forceOverF0<P1, P2>(r, inv_r) : law_.forceOverF0(r, inv_r));
            const double fx = mag * dx * inv_r, fy = mag * dy * inv_r;
            ffx[a] += fx;
            ffy[a] += fy;
            if (is_bead) {
                bx[c] -= fx;
                by[c] -= fy;
            } else {
                vx[c - nw] -= fx;
                vy[c - nw] -= fy;
            }
        }
    }

    std::vector<double> reaction_x_, reaction_y_;  // the second half's reactions on beads, then virtual beads [N]
    double f0_N_ = 0, r0_m_ = 0, rc_m_ = 0, shift_ = 0;
    int p1_ = 12, p2_ = 4;
    BoundedLennardJones law_{1, 12, 4, 0, 0};
};

const std::vector<ParamSpec>& specs() {
    static const std::vector<ParamSpec> s = {
        realParam("strength_N", "N", 6e-5, 0.0, 1.0, "force scale f0 (MODEL §0.4 P5: 6e-5 N for (12,4))"),
        realParam("zero_force_distance_m", "m", 3e-6, 1e-8, 1e-4, "r0, where the force changes sign (MODEL §2.4)"),
        realParam("cutoff_m", "m", 6e-6, 1e-8, 1e-4,
                  "r_c, beyond which the force is zero; r_c <= r0 makes the contact repulsive only (MODEL §4.4.1)"),
        intParam("repulsive_exponent", 12, 1, 24, "p1 (MODEL §0.4 P5: 12)"),
        intParam("attractive_exponent", 4, 0, 23, "p2 (MODEL §0.4 P5: 4)"),
        boolParam("shifted_force", true, "subtract the force at r_c so it vanishes continuously (MODEL §2.4)"),
        realParam("linear_below_ratio", "1", 0.8, 0.0, 1.0,
                  "below r = ratio * r0 the force grows linearly (bounded stiffness, the one the dt limit assumes); "
                  "0 = the pure power law"),
    };
    return s;
}

}  // namespace

EffectInfo wallFluidContactInfo() {
    return {"wall_fluid_contact",
            "Lennard-Jones contact between fluid particles and wall + virtual beads (MODEL §2.4, §0.4 P5)",
            phaseBit(Phase::Forces), specs(),
            [](ParamSet ps) { return std::make_unique<WallFluidContact>(std::move(ps)); }};
}

}  // namespace cellsim::effects
