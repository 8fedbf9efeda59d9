#pragma once
// Which cell of a snapshot a point lies in: the window's hover read-out of a tissue's cells.
#include <optional>

#include "engine/snapshot.hpp"

namespace cellsim::render {

// The ring whose wall polygon (bead centres, in ring order) contains (x_m, y_m), by the even-odd rule; none
// when the point is outside every ring (in a lamella gap, or outside the tissue). Rings do not overlap.
std::optional<std::size_t> cellAt(const Snapshot& snapshot, double x_m, double y_m);

}  // namespace cellsim::render
