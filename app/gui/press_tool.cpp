#include "app/gui/press_tool.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "app/gui/gui_style.hpp"
#include "app/gui/plot_widget.hpp"
#include "app/gui/ui_probe.hpp"

namespace cellsim::app::gui {
namespace {

bool lists(const EngineFrame& f, const char* effect) {
    return std::find(f.effects.begin(), f.effects.end(), effect) != f.effects.end();
}

// rigid_plates modes (engine/effects/rigid_plates.cpp): off, gap, force.
constexpr double kOff = 0, kGap = 1, kForce = 2;

}  // namespace

bool PressTool::available(const EngineFrame& f) { return lists(f, "rigid_plates") || lists(f, "probe"); }

void PressTool::record(const EngineFrame& f) {
    if (f.run_id != run_id_) {
        run_id_ = f.run_id;
        strain_pct_.clear();
        force_mN_.clear();
        dragging_ = false;
    }
    if (f.serial == serial_) return;
    serial_ = f.serial;
    const Snapshot& s = f.snapshot;
    if (!s.plates_engaged) return;
    // One point per published frame while the plates are on the cell; a long run keeps every other point.
    strain_pct_.push_back(100 * s.plate_strain);
    force_mN_.push_back(1e3 * s.plate_force_N);
    if (strain_pct_.size() > 4000) {
        for (std::size_t i = 0; 2 * i < strain_pct_.size(); ++i) {
            strain_pct_[i] = strain_pct_[2 * i];
            force_mN_[i] = force_mN_[2 * i];
        }
        strain_pct_.resize((strain_pct_.size() + 1) / 2);
        force_mN_.resize(strain_pct_.size());
    }
}

void PressTool::draw(const EngineFrame& f, GuiActions& actions, float plot_height_px) {
    if (!available(f)) return;
    record(f);
    const Snapshot& s = f.snapshot;
    auto& rects = actions.ui().item_rects;  // where the controls are, for the input tests (--probe)
    ImGui::Spacing();
    ImGui::TextUnformatted("Press");
    ImGui::Separator();
    if (lists(f, "rigid_plates")) {
        ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);
        ImGui::SliderFloat("speed [m/s]", &speed_m_s_, 0.01f, 2.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
        ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);
        ImGui::SliderFloat("to strain", &target_strain_, 0.05f, 0.9f, "%.2f");
        auto set = [&](const char* key, double v) { actions.setParameter("rigid_plates", key, v); };
        if (ImGui::Button("Close plates")) {
            set("speed_m_s", speed_m_s_);
            set("target_gap_m", 0.0);
            set("target_strain", target_strain_);
            set("mode", kGap);
        }
        rects["press.close"] = lastItemRect();
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("Plates touch the cell, then close at the speed to the strain");
        ImGui::SameLine();
        if (ImGui::Button("Hold") && s.plates_engaged) {
            set("target_strain", s.plate_strain);
            set("mode", kGap);
        }
        rects["press.hold"] = lastItemRect();
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("Keep the gap where it is now: watch the force relax as water leaves");
        ImGui::SameLine();
        if (ImGui::Button("Open")) {
            set("speed_m_s", speed_m_s_);
            set("target_strain", -0.1);
        }
        rects["press.open"] = lastItemRect();
        ImGui::SameLine();
        if (ImGui::Button("Remove")) set("mode", kOff);
        rects["press.remove"] = lastItemRect();
        ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);
        ImGui::SliderFloat("force [mN]", &target_force_mN_, 0.1f, 10.0f, "%.1f", ImGuiSliderFlags_Logarithmic);
        ImGui::SameLine();
        if (ImGui::Button("Hold force")) {
            set("speed_m_s", speed_m_s_);
            set("target_force_N", 1e-3 * target_force_mN_);
            set("mode", kForce);
        }
        rects["press.hold_force"] = lastItemRect();
        if (s.plates_engaged)
            ImGui::Text("gap %.1f µm  strain %.1f %%  force %.3f mN", 1e6 * s.plate_gap_m, 100 * s.plate_strain,
                        1e3 * s.plate_force_N);
        else
            ImGui::TextDisabled("plates off");
    }
    if (lists(f, "probe")) {
        if (ImGui::Checkbox("Probe: drag in the picture", &probe_on_) && !probe_on_)
            actions.setParameter("probe", "enabled", 0);
        rects["press.probe"] = lastItemRect();
        if (s.probe_engaged)
            ImGui::Text("probe force %.3f mN", 1e3 * s.probe_force_N);
    }
    PlotSeries curve;
    curve.x = strain_pct_;
    curve.y = force_mN_;
    curve.colour = kPlotLineColour;
    curve.mark_last = true;
    PlotAxes axes;
    char title[96];
    std::snprintf(title, sizeof title, "Plate force [mN]: %.3f", s.plates_engaged ? 1e3 * s.plate_force_N : 0.0);
    axes.title = title;
    axes.x_label = "strain 1 - d/d_contact [%]";
    axes.min_x_span = 5;
    axes.min_y_span = 0.1;
    axes.include_x = axes.include_y = true;
    plotXY("##press_plot", axes, {curve}, ImVec2(ImGui::GetContentRegionAvail().x, plot_height_px),
           "close the plates to see force against strain");
}

void PressTool::handleMouse(const EngineFrame& f, GuiActions& actions, const render::ViewTransform& view,
                            double x_px, double y_px, bool inside, bool left_down) {
    if (!probe_on_ || !lists(f, "probe")) {
        dragging_ = false;
        return;
    }
    if (left_down && (inside || dragging_)) {
        const render::WorldPoint p = view.toWorld(x_px, y_px);
        actions.setParameter("probe", "target_x_m", p.x_m);
        actions.setParameter("probe", "target_y_m", p.y_m);
        if (!dragging_) actions.setParameter("probe", "enabled", 1);
        dragging_ = true;
    } else {
        dragging_ = false;
    }
}

}  // namespace cellsim::app::gui
