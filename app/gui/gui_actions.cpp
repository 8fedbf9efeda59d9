#include "app/gui/gui_actions.hpp"

#include <algorithm>

namespace cellsim::app::gui {

const WaterPreset* waterPresets(int& count) {
    // The three states of the drying experiment (MODEL §4.2): Psi_e set, the cell follows to steady state.
    static const WaterPreset list[] = {
        {"Fresh", "Pure water outside (Ψₑ = 0): the cell takes up water until turgor balances Π.", 0.0},
        {"Turgor loss", "Ψₑ = −0.3 MPa, equal to Π: turgor falls to about zero, the cell barely shrinks.", -0.3e6},
        {"Dried", "Ψₑ = −0.75 MPa, well below Π: water leaves and the cell shrinks. With the solute fixed "
                  "(van 't Hoff law) it stops near X/X0 = Π/Ψₑ = 0.4; with a constant Π it keeps drying.", -0.75e6},
    };
    count = static_cast<int>(std::size(list));
    return list;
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
    setParameter("osmotic_transport", "external_potential_Pa", p.external_potential_Pa);
    ui_.tell(std::string("Preset: ") + p.label);
}

}  // namespace cellsim::app::gui
