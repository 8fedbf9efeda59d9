#include "app/gui/gui_actions.hpp"

#include <algorithm>
#include <iterator>

#include "engine/scene/dried_recipe.hpp"
#include "render/colour_scale.hpp"
#include "render/field.hpp"

namespace cellsim::app::gui {

const WaterPreset* waterPresets(int& count) {
    // The three states of the drying experiment (MODEL §4.2): Psi_e set, the cell follows to steady state.
    static const WaterPreset list[] = {
        {"fresh", "Fresh", "Pure water outside (Ψₑ = 0): the cell takes up water until turgor balances Π.",
         WaterPreset::Kind::Fresh},
        {"turgor_loss", "Turgor loss",
         "Ψₑ = Π (−0.3 MPa in the fresh cell): turgor falls to about zero, the cell barely shrinks.",
         WaterPreset::Kind::TurgorLoss},
        {"dried", "Dried",
         "The solute is fixed (van 't Hoff law) and Ψₑ = Π/0.4 (−0.75 MPa for Π = −0.3 MPa): water leaves until "
         "X/X0 = 0.4, with the dried-cell settings (MODEL §4.4.1). Only on scenes that have them (the drying "
         "scenes); elsewhere the cell would dry without end.",
         WaterPreset::Kind::Dried},
    };
    count = static_cast<int>(std::size(list));
    return list;
}

double presetExternalPotential_Pa(const WaterPreset& p, double pi_Pa) {
    switch (p.kind) {
    case WaterPreset::Kind::Fresh: return 0.0;
    case WaterPreset::Kind::TurgorLoss: return pi_Pa;
    case WaterPreset::Kind::Dried: return pi_Pa / kDriedWaterFraction;
    }
    return 0.0;
}

namespace {

double liveOsmoticPotential(const EngineFrame& f) {
    for (const LiveParameter& lp : f.live_parameters)
        if (lp.table == "osmotic_transport" && lp.key == "osmotic_potential_Pa") return lp.value;
    return -300e3;  // the spec default (seed Table 1); not reached: the scene has osmotic_transport
}

}  // namespace

void GuiActions::lockColourRange(const EngineFrame& f, bool locked) {
    ui_.colour_locked = locked;
    if (!locked) return;
    render::RenderOptions options;
    options.field = ui_.field;
    const render::ColourScale scale = render::resolveColourScale(render::fieldValues(f.snapshot, ui_.field), options,
                                                                 render::colourCentre(f.snapshot, ui_.field));
    ui_.locked_field = ui_.field;
    ui_.locked_min_si = scale.min_si;
    ui_.locked_max_si = scale.max_si;
}

bool sceneHasEffect(const EngineFrame& f, const std::string& effect) {
    return std::find(f.effects.begin(), f.effects.end(), effect) != f.effects.end();
}

void GuiActions::applyWaterPreset(const EngineFrame& f, const WaterPreset& p) {
    if (!sceneHasEffect(f, "osmotic_transport")) {
        ui_.tell("Preset '" + std::string(p.label) + "' needs water transport (osmotic_transport), which scene '" +
                 f.scene_name + "' does not have.");
        return;
    }
    if (p.kind == WaterPreset::Kind::Dried) {
        if (!f.dried_recipe_missing.empty()) {
            ui_.tell("Preset 'Dried' is not offered on scene '" + f.scene_name + "': it has " +
                         f.dried_recipe_missing +
                         ". Without them the cell dries without end and folds into a tangle (MODEL §4.4). "
                         "Open drying_cell for a sound dried cell. Nothing was changed.",
                     15.0);
            return;
        }
        int count = 0;
        const DriedSwitch* switches = driedSwitches(count);
        for (int i = 0; i < count; ++i) setParameter(switches[i].table, switches[i].key, switches[i].value);
    }
    const double pi_Pa = liveOsmoticPotential(f);
    // Psi_e is set relative to Pi, so Pi is held too: a protocol stage that moved Pi afterwards (osmotic_jumps
    // steps it to 0) would otherwise leave Psi_e below Pi and the cell drying without end.
    if (p.kind != WaterPreset::Kind::Fresh) setParameter("osmotic_transport", "osmotic_potential_Pa", pi_Pa);
    setParameter("osmotic_transport", "external_potential_Pa", presetExternalPotential_Pa(p, pi_Pa));
    ui_.tell(std::string("Preset: ") + p.label);
}

}  // namespace cellsim::app::gui
