#include "app/gui/plots_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/gui/gui_style.hpp"
#include "app/gui/plot_widget.hpp"

namespace cellsim::app::gui {
namespace {

// Okabe-Ito colours, distinguishable with colour-vision deficiencies, for reference data sets.
constexpr ImU32 kReferenceColours[] = {IM_COL32(213, 94, 0, 255), IM_COL32(0, 158, 115, 255),
                                       IM_COL32(204, 121, 167, 255), IM_COL32(230, 159, 0, 255)};

std::string format(const char* fmt, double v) {
    char text[96];
    std::snprintf(text, sizeof text, fmt, v);
    return text;
}

}  // namespace

void drawPlots(const EngineFrame& f, const std::vector<ReferenceCurve>& references, float min_height_px) {
    const RunHistory& h = f.history;
    // Three plots, each followed by one item spacing; what is left is shared 30/30/40 (and the panel scrolls
    // once the plots are at their smallest readable height).
    const float avail = ImGui::GetContentRegionAvail().y - 3.0f * ImGui::GetStyle().ItemSpacing.y - 2.0f;
    // The shrinkage plot is the one to read closely (its own legend, two ratio axes): it gets 40 %.
    const float width = ImGui::GetContentRegionAvail().x;
    const ImVec2 size(width, std::max(min_height_px, 0.3f * avail));
    const ImVec2 shrink_size(width, std::max(min_height_px, 0.4f * avail));

    PlotSeries turgor;
    turgor.colour = kPlotLineColour;
    turgor.mark_last = true;
    for (std::size_t i = 0; i < h.size(); ++i) {
        turgor.x.push_back(h.time_s[i] * 1e6);
        turgor.y.push_back(h.turgor_Pa[i] * 1e-3);
    }
    PlotAxes turgor_axes;
    turgor_axes.title = "Turgor pressure P [kPa]   now " + format("%.0f", f.measurements.turgor_Pa * 1e-3);
    turgor_axes.x_label = "time t [µs]";
    turgor_axes.min_x_span = 1.0;
    turgor_axes.min_y_span = 20.0;
    turgor_axes.include_y = true;  // zero turgor (the cell is flaccid) always in view
    plotXY("turgor", turgor_axes, {turgor}, size);

    const bool fresh = f.fresh.valid && f.fresh.mass_kg > 0 && f.fresh.area_m2 > 0;
    // Short enough for one line of the smallest plot: X/X0 and A/A0 are relative to the fresh steady state.
    const char* waiting = "starts when the fresh stage is steady";
    PlotSeries moisture, area_vs_moisture;
    moisture.colour = area_vs_moisture.colour = kPlotLineColour;
    moisture.mark_last = area_vs_moisture.mark_last = true;
    if (fresh) {
        for (std::size_t i = 0; i < h.size(); ++i) {
            const double x = h.mass_kg[i] / f.fresh.mass_kg;
            moisture.x.push_back(h.time_s[i] * 1e6);
            moisture.y.push_back(x);
            area_vs_moisture.x.push_back(x);
            area_vs_moisture.y.push_back(h.area_m2[i] / f.fresh.area_m2);
        }
    }
    // A tissue: the mean X_i/X0_i of its surface cells and of its inner cells (they part in surface drying).
    std::vector<PlotSeries> moisture_lines;
    if (fresh && h.surface_moisture.size() == h.size()) {
        PlotSeries surface, inner;
        surface.colour = kReferenceColours[0];
        inner.colour = kReferenceColours[1];
        surface.label = "surface";
        inner.label = "inner";
        for (std::size_t i = 0; i < h.size(); ++i) {
            if (std::isfinite(h.surface_moisture[i])) {
                surface.x.push_back(h.time_s[i] * 1e6);
                surface.y.push_back(h.surface_moisture[i]);
            }
            if (std::isfinite(h.inner_moisture[i])) {
                inner.x.push_back(h.time_s[i] * 1e6);
                inner.y.push_back(h.inner_moisture[i]);
            }
        }
        moisture.label = "all";
        if (!surface.x.empty()) moisture_lines.push_back(std::move(surface));
        if (!inner.x.empty()) moisture_lines.push_back(std::move(inner));
    }
    moisture_lines.push_back(moisture);
    PlotAxes moisture_axes;
    // A tissue's legend shares the title line: the title is shorter there.
    moisture_axes.title = std::string(moisture_lines.size() > 1 ? "Water X/X0" : "Water content X/X0") +
                          (fresh ? "  now " + format("%.3f", f.moisture_ratio) : "");
    moisture_axes.x_label = "time t [µs]";
    moisture_axes.min_x_span = 1.0;
    moisture_axes.min_y_span = 0.1;
    moisture_axes.include_y = true;
    moisture_axes.include_y_value = 1.0;
    moisture_axes.legend_in_title = true;
    plotXY("moisture", moisture_axes, moisture_lines, size, waiting);

    std::vector<PlotSeries> shrinkage;
    PlotSeries equal;  // A/A0 = X/X0: the cell would shrink exactly as much water as it loses
    equal.colour = IM_COL32(150, 150, 150, 255);
    equal.x = {0.0, 1.0};
    equal.y = {0.0, 1.0};
    if (fresh) shrinkage.push_back(equal);
    for (std::size_t i = 0; i < references.size(); ++i) {
        PlotSeries r;
        r.x = references[i].moisture_ratio;
        r.y = references[i].area_ratio;
        r.markers = true;
        r.colour = kReferenceColours[i % std::size(kReferenceColours)];
        r.label = references[i].label;
        shrinkage.push_back(std::move(r));
    }
    shrinkage.push_back(area_vs_moisture);
    PlotAxes shrink_axes;
    shrink_axes.title = "Shrinkage: area A/A0" + (fresh ? "   now " + format("%.3f", f.area_ratio) : "");
    shrink_axes.x_label = "water content X/X0";
    shrink_axes.legend_top_left = true;  // a drying cell runs from (1, 1) down and left, near the diagonal
    shrink_axes.min_x_span = shrink_axes.min_y_span = 0.1;
    shrink_axes.include_x = shrink_axes.include_y = true;
    shrink_axes.include_x_value = shrink_axes.include_y_value = 1.0;
    // The equality line spans 0..1 and would always zoom the plot out: leave it out of the autoscale by
    // drawing it clipped, i.e. only once the cell's own range reaches it.
    if (fresh && !area_vs_moisture.x.empty()) {
        const double lo = std::min(*std::min_element(area_vs_moisture.x.begin(), area_vs_moisture.x.end()),
                                   *std::min_element(area_vs_moisture.y.begin(), area_vs_moisture.y.end()));
        shrinkage.front().x = shrinkage.front().y = {std::max(0.0, lo - 0.05), 1.0};
    }
    plotXY("shrinkage", shrink_axes, shrinkage, shrink_size, waiting);
    if (ImGui::IsItemHovered()) {
        ImGui::BeginTooltip();
        ImGui::TextUnformatted("Blue: this cell, from the fresh state (1, 1) on.\n"
                               "Grey: A/A0 = X/X0, area lost exactly as fast as water.\n"
                               "Circles: reference data, assets/reference/*.csv (named in the legend).");
        ImGui::EndTooltip();
    }
}

}  // namespace cellsim::app::gui
