// Middle lamella failure (TISSUE §T2): a bond breaks once the lamella's own strain, its opening since set-up
// over its thickness,
//   eps = (|x_b - x_a| - |d_0|) / t_ml,
// exceeds a critical strain (not r/r0, which the wall's share t_w of r0 dilutes). A broken bond acts no more
// (lamella_bonds skips it) and never heals; the length two cells share is their intact bonds' (TISSUE §T3), so
// water stops crossing where the walls have parted. Closing (eps < 0) never breaks a bond: turgor presses
// shared walls together. Runs in the forces phase after lamella_bonds, so a bond past the threshold at step n
// has acted at n and is gone from n + 1.
#include <cmath>
#include <vector>

#include "engine/effects/effects.hpp"

namespace cellsim::effects {
namespace {

class LamellaFailure final : public Effect {
public:
    using Effect::Effect;
    void configure(World& world) override {
        critical_strain_ = params_.real("critical_strain");
        // The broken flags are this effect's record; the world's bond list (rebuilt by lamella_bonds'
        // configure, before this one) mirrors them.
        if (broken_.size() != world.lamella_bonds.size()) broken_.assign(world.lamella_bonds.size(), 0);
        for (std::size_t q = 0; q < broken_.size(); ++q) world.lamella_bonds[q].broken = broken_[q] != 0;
        world.updateCellContacts();
    }
    void run(Phase, World& world) override {
        const double t_ml = world.lamella_thickness_m;
        if (t_ml <= 0) return;
        if (broken_.size() != world.lamella_bonds.size()) broken_.assign(world.lamella_bonds.size(), 0);
        const WallState& w = world.wall;
        bool any = false;
        for (std::size_t q = 0; q < world.lamella_bonds.size(); ++q) {
            World::LamellaBond& b = world.lamella_bonds[q];
            if (b.broken) continue;
            const double dx = w.x[b.b] - w.x[b.a], dy = w.y[b.b] - w.y[b.a];
            const double strain = (std::sqrt(dx * dx + dy * dy) - b.rest_m) / t_ml;
            if (strain > critical_strain_) {
                b.broken = true;
                broken_[q] = 1;
                any = true;
            }
        }
        if (any) world.updateCellContacts();
    }
    void serializeState(StateArchive& ar) override { ar.io(broken_); }

private:
    double critical_strain_ = 2.0;
    std::vector<std::uint8_t> broken_;  // 1 for a broken bond, in the order of World::lamella_bonds
};

const std::vector<ParamSpec>& specs() {
    static const std::vector<ParamSpec> s = {
        realParam("critical_strain", "1", 2.0, 1e-3, 100.0,
                  "a bond breaks when its opening since set-up exceeds this many lamella thicknesses, "
                  "(r - r_0) / t_ml (TISSUE §T2; no measured strength: 2 keeps the fresh tissue whole, whose "
                  "junction bonds open to 1.31, docs/tissue.md)",
                  true),
    };
    return s;
}

}  // namespace

EffectInfo lamellaFailureInfo() {
    return {"lamella_failure",
            "middle lamella failure: a bond breaks past a critical lamella strain (r - r0) / t_ml (TISSUE §T2)",
            phaseBit(Phase::Forces), specs(), [](ParamSet ps) { return std::make_unique<LamellaFailure>(std::move(ps)); }};
}

}  // namespace cellsim::effects
