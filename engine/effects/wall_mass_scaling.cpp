// Wall mass scaling for steady-state scenes (MODEL §0.4 P9, §5.3): the wall beads' inertial mass is the scene's
// wall mass times `factor`. The steady state is a force balance (MODEL §6.3) in which no mass appears, so it is
// unchanged, while the wall chain limit sqrt(m_w / k) grows like sqrt(factor) until the fluid's acoustic CFL
// binds: fresh_cell with factor 2 and dt_mode = follow_limit steps at 8.4e-9 s instead of 5.9e-9 s. The
// transient is not physical (slower wall modes); tests/test_physics.cpp checks the steady area and turgor
// against the plain physical run.
#include "engine/effects/effects.hpp"

namespace cellsim::effects {
namespace {

class WallMassScaling final : public Effect {
public:
    using Effect::Effect;
    void configure(World& world) override {
        if (!captured_) {  // the scene's mass, once: configure runs again after every parameter change
            scene_bead_mass_kg_ = world.wall.bead_mass_kg;
            captured_ = true;
        }
        world.wall.bead_mass_kg = scene_bead_mass_kg_ * params_.real("factor");
    }
    void run(Phase, World&) override {}
    void serializeState(StateArchive& ar) override {
        ar.io(captured_);
        ar.io(scene_bead_mass_kg_);
    }

private:
    bool captured_ = false;
    double scene_bead_mass_kg_ = 0;  // m_w of the scene [kg]
};

const std::vector<ParamSpec>& specs() {
    static const std::vector<ParamSpec> s = {
        realParam("factor", "1", 2.0, 1.0, 1e4,
                  "wall bead mass / scene wall bead mass (fresh_cell: 2, wall chain limit x sqrt 2, MODEL §5.3)"),
    };
    return s;
}

}  // namespace

EffectInfo wallMassScalingInfo() {
    return {"wall_mass_scaling",
            "heavier wall beads for a larger stable step; the steady state does not depend on the mass (MODEL §5.3)",
            0, specs(), [](ParamSet ps) { return std::make_unique<WallMassScaling>(std::move(ps)); }};
}

}  // namespace cellsim::effects
