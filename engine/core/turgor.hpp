#pragma once
#include "engine/core/world.hpp"

namespace cellsim {

// Turgor pressure P_T = sum V_a P_a / sum V_a, V_a = m_a / rho_a, over interior particles: those with no wall
// or virtual bead within 2h (MODEL §3.4, §0.4 P1: the all-particle mean reads 10 % high because the edge layer
// keeps its compression history). Falls back to all particles when none is interior. [Pa]
double interiorTurgor(const World& world);

struct TurgorAndWater {
    double turgor_Pa = 0;      // interiorTurgor(world) [Pa]
    double water_mass_kg = 0;  // world.waterMass() [kg]
};
// Both in one pass over the fluid, with the same bits as the two calls (one parallel loop instead of two).
TurgorAndWater interiorTurgorAndWaterMass(const World& world);
// The same for cell c of a tissue (its fluid only), summed in particle order on the calling thread.
TurgorAndWater cellTurgorAndWaterMass(const World& world, std::size_t c);

}  // namespace cellsim
