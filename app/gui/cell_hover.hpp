#pragma once
// Hovering a tissue's cell in the picture shows its own numbers: water X_i/X0_i, turgor, osmotic potential,
// area, and whether it is a surface or an inner cell.
#include "engine/snapshot.hpp"

namespace cellsim::app::gui {

// The tissue cell under the pointer at (x_m, y_m) [m], or -1 (a single cell, or no cell there).
int hoveredCell(const Snapshot& snapshot, double x_m, double y_m);
// The cell's numbers in a tooltip at the pointer; nothing for -1. Call between ImGui's NewFrame and Render.
void drawCellTooltip(const Snapshot& snapshot, int cell);

}  // namespace cellsim::app::gui
