#include "app/gui/cell_hover.hpp"

#include <imgui.h>

#include "render/cell_pick.hpp"

namespace cellsim::app::gui {

int hoveredCell(const Snapshot& s, double x_m, double y_m) {
    if (s.cells.empty()) return -1;
    const auto cell = render::cellAt(s, x_m, y_m);
    return cell && *cell < s.cells.size() ? static_cast<int>(*cell) : -1;
}

void drawCellTooltip(const Snapshot& s, int cell) {
    if (cell < 0 || static_cast<std::size_t>(cell) >= s.cells.size()) return;
    const Snapshot::CellReadout& c = s.cells[static_cast<std::size_t>(cell)];
    ImGui::BeginTooltip();
    ImGui::Text("cell %d, %s", cell, c.surface ? "surface (an exposed wall)" : "inner");
    ImGui::Text("water X/X0  %.3f", c.moisture_ratio);
    ImGui::Text("turgor P    %.1f kPa", c.turgor_Pa * 1e-3);
    ImGui::Text("osmotic Π   %.1f kPa", c.osmotic_Pa * 1e-3);
    ImGui::Text("area A      %.0f µm²", c.area_m2 * 1e12);
    ImGui::EndTooltip();
}

}  // namespace cellsim::app::gui
