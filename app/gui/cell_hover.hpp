#pragma once
// Hovering a tissue's cell in the picture shows its own numbers: water X_i/X0_i, turgor, osmotic potential,
// area, and whether it is a surface or an inner cell.
#include "engine/snapshot.hpp"

namespace cellsim::app::gui {

// Draws the tooltip when (x_m, y_m), the pointer in metres, lies in a cell of a tissue snapshot. Returns the
// cell's index, or -1 (a single cell, or no cell under the pointer).
int drawCellTooltip(const Snapshot& snapshot, double x_m, double y_m);

}  // namespace cellsim::app::gui
