#pragma once
// One cell of a tissue as a world of its own: its wall ring and its fluid, copied, with the scene's constants.
// The single-cell measurements and health checks then apply to each cell unchanged (TISSUE §T4).
#include "engine/core/world.hpp"

namespace cellsim {

// Cell c (0 .. world.fluid.cells() - 1): ring c and cell c's fluid, in their order. Its water bookkeeping is
// its own mass (initial mass = current mass, no flux): the water balance is the tissue's, not a cell's.
World cellWorld(const World& world, std::size_t c);

// Whether the world holds more than one cell.
inline bool isTissue(const World& world) { return world.fluid.cells() > 1 || world.wall.rings() > 1; }

}  // namespace cellsim
