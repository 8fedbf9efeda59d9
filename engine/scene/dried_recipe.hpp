#pragma once
// Can this scene hold a dried cell? A state far below turgor loss is sound only with the fixed-solute
// (van 't Hoff) law, which gives it a steady state M/M_ref = Pi_ref/Psi_e (MODEL §4.2 P2), and with the
// dried-cell recipe of MODEL §4.4.1: background pressure, repulsive-only wall-fluid contact, bending, and h
// rescaled with the particle mass. Without them the cell dries without end or folds into a tangle (§0.4 P11).
#include <string>

#include "engine/scene/scene.hpp"

namespace cellsim {

// "" when the scene has every part of the recipe; otherwise the parts it lacks, in a sentence fragment
// ("no background pressure (pressure.background_pressure_Pa = 0), ...").
std::string driedRecipeMissing(const Scene& scene);

// The settings a dried-state request switches on, in a scene that has the recipe: the van 't Hoff law
// (solute fixed at the water mass of that moment) and h following the particle mass.
struct DriedSwitch {
    const char* table;
    const char* key;
    double value;  // choices by index, switches 0/1
};
const DriedSwitch* driedSwitches(int& count);

}  // namespace cellsim
