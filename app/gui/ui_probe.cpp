#include "app/gui/ui_probe.hpp"

#include <imgui.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace cellsim::app::gui {

ItemRect lastItemRect() {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    return {a.x, a.y, b.x, b.y};
}

namespace {

std::string oneLine(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    return s;
}

}  // namespace

void writeProbe(const std::string& path, const EngineFrame& f, const UiState& ui, const ProbeWindow& w) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::trunc);
        if (!out) return;  // a probe is for tests; the window goes on without it
        out.precision(17);
        out << "frame " << w.frame << "\n"
            << "window " << w.x << " " << w.y << " " << w.width << " " << w.height << "\n"
            << "scene " << f.scene_name << "\n"
            << "run_id " << f.run_id << "\n"
            << "has_scene " << f.has_scene << "\n"
            << "running " << f.running << "\n"
            << "healthy " << f.healthy << "\n"
            << "failed_check " << f.failed_check << "\n"
            << "health_message " << oneLine(f.health_message) << "\n"
            << "step " << f.snapshot.step << "\n"
            << "time_s " << f.measurements.time_s << "\n"
            << "moisture_ratio " << f.moisture_ratio << "\n"
            << "turgor_Pa " << f.measurements.turgor_Pa << "\n"
            << "mass_kg " << f.measurements.mass_kg << "\n"
            << "osmotic_Pa " << f.measurements.osmotic_Pa << "\n"
            << "potential_gap_Pa " << f.measurements.potential_gap_Pa << "\n"
            << "stage " << f.stage_index << " " << f.stage_count << "\n"
            << "grab_min_size " << ImGui::GetStyle().GrabMinSize << "\n"
            << "panel_scroll_max " << ui.panel_scroll_max_px << "\n"
            << "hovered_cell " << ui.hovered_cell << "\n"
            << "cells " << f.snapshot.cells.size() << "\n"
            << "fluid_particles " << f.snapshot.fluid_x_m.size() << "\n"
            << "plates_engaged " << f.snapshot.plates_engaged << "\n"
            << "plate_gap_m " << f.snapshot.plate_gap_m << "\n"
            << "plate_force_N " << f.snapshot.plate_force_N << "\n"
            << "probe_engaged " << f.snapshot.probe_engaged << "\n"
            << "probe_x_m " << f.snapshot.probe_x_m << "\n"
            << "probe_y_m " << f.snapshot.probe_y_m << "\n"
            << "probe_force_N " << f.snapshot.probe_force_N << "\n"
            << "pointer_over_picture " << ui.pointer_over_picture << "\n"
            << "pointer_x_m " << ui.pointer_x_m << "\n"
            << "pointer_y_m " << ui.pointer_y_m << "\n"
            << "accuracy_preset " << f.accuracy_preset << "\n"
            << "field " << static_cast<int>(ui.field) << "\n"
            << "large_font " << ui.large_font << "\n"
            << "hide_ui " << ui.hide_ui << "\n"
            << "show_shortcuts " << ui.show_shortcuts << "\n"
            << "recording " << w.recording << "\n"
            << "notice " << oneLine(ui.notice) << "\n"
            << "note " << oneLine(f.notes.empty() ? "" : f.notes.back()) << "\n"
            << "error " << oneLine(f.error) << "\n";
        for (const LiveParameter& p : f.live_parameters) out << "param " << p.table << "." << p.key << " " << p.value << "\n";
        for (const auto& [id, r] : ui.item_rects) out << "rect " << id << " " << r.x0 << " " << r.y0 << " " << r.x1 << " " << r.y1 << "\n";
        for (std::size_t c = 0; c < ui.cell_centres.size(); ++c)
            out << "rect cell." << c << " " << ui.cell_centres[c].x0 << " " << ui.cell_centres[c].y0 << " "
                << ui.cell_centres[c].x1 << " " << ui.cell_centres[c].y1 << "\n";
        for (const auto& [id, v] : ui.editing) out << "editing " << id << " " << v << "\n";
        if (const EngineFrame* b = w.compare_frame) {
            out << "compare 1\n"
                << "selected_cell " << w.selected_cell << "\n"
                << "b_scene " << b->scene_name << "\n"
                << "b_running " << b->running << "\n"
                << "b_healthy " << b->healthy << "\n"
                << "b_time_s " << b->snapshot.time_s << "\n"
                << "b_step " << b->snapshot.step << "\n"
                << "b_run_id " << b->run_id << "\n";
            for (const LiveParameter& p : b->live_parameters)
                out << "param b:" << p.table << "." << p.key << " " << p.value << "\n";
        } else {
            out << "compare 0\n";
        }
        out << "end\n";
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
}

}  // namespace cellsim::app::gui
