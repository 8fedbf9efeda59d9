#pragma once
// A change of one cell's water spread over its particles (MODEL §3.3): each particle's water share scaled by
// s = 1 + dM/M, its density by its own mass ratio, so the particle volume is kinematic and added water first
// raises pressure; dry matter (solid_mass) is never moved. Shared by the effects that move a tissue's water.
#include <cstddef>
#include <vector>

#include "engine/core/world.hpp"

namespace cellsim::effects {

inline void scaleCellWater(FluidState& f, std::size_t c, double s) {
    for (std::size_t a = f.cellBegin(c); a < f.cellEnd(c); ++a) {
        const double m_new = f.solid_mass.empty() ? s * f.mass[a] : f.solid_mass[a] + s * (f.mass[a] - f.solid_mass[a]);
        f.rho[a] *= m_new / f.mass[a];
        f.mass[a] = m_new;
    }
}

// The wall length each cell shares with its neighbours [m] (from world.cell_contacts; 0 for a cell alone).
inline std::vector<double> sharedWallLengths(const World& world) {
    std::vector<double> shared(world.wall.rings(), 0.0);
    for (const World::CellContact& k : world.cell_contacts) {
        shared[k.i] += k.shared_length_m;
        shared[k.j] += k.shared_length_m;
    }
    return shared;
}

}  // namespace cellsim::effects
