#pragma once
#include "engine/scene/scene.hpp"
#include "engine/core/world.hpp"

namespace cellsim {

// Number of cell-centred square-lattice points (i+1/2, j+1/2) Delta with r <= limit_m.
std::size_t latticeCount(double spacing_m, double limit_m);

// Largest spacing Delta for which the lattice inside r <= R - clearance*Delta holds at least n points
// (MODEL §0.4 P6: the count is a knife edge in Delta, so it is found, not assumed).
double latticeSpacingFor(std::size_t n, double radius_m, double clearance_ratio);

// The initial state of a scene (MODEL §1): wall ring, massless virtual beads, fluid lattice at rho0 (P = 0).
World buildWorld(const Scene& scene);

}  // namespace cellsim
