#pragma once
// Do a tissue's walls stay apart (TISSUE §T2: no ring crosses another)? The per-cell health checks see each
// ring alone (its own fluid inside it, itself not crossing); this looks across rings.
#include <cstddef>
#include <utility>
#include <vector>

#include "engine/core/world.hpp"

namespace cellsim {

// Pairs of rings (i < j) where an element of one crosses an element of the other, or a bead of one lies inside
// the other's polygon. Empty for a single cell and for a sound tissue.
std::vector<std::pair<std::size_t, std::size_t>> crossingRings(const World& world);

}  // namespace cellsim
