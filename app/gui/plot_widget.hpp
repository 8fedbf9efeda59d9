#pragma once
// A small x-y line plot drawn with ImGui's draw list: axes with rounded tick labels, axis titles, lines and
// point markers, a legend. ImGui::PlotLines has no x axis and no labels, which a class needs to read a plot.
#include <imgui.h>

#include <string>
#include <vector>

namespace cellsim::app::gui {

struct PlotSeries {
    std::vector<double> x, y;
    ImU32 colour = IM_COL32(0, 90, 180, 255);
    bool markers = false;      // points (reference data) instead of a line
    bool mark_last = false;    // a dot on the newest point of a line (where the cell is now)
    std::string label;         // in the legend when not empty
};

struct PlotAxes {
    std::string title;                 // above the plot, with the y quantity and unit: "Turgor P [kPa]: 298"
    std::string x_label;               // below the plot, with its unit
    double min_x_span = 0, min_y_span = 0;   // autoscale never zooms in further than this (noise is not news)
    bool include_x = false, include_y = false;  // autoscale keeps this value in view (e.g. 1 for ratios)
    double include_x_value = 0, include_y_value = 0;
    bool legend_top_left = false;      // else bottom right: put it where the curves are not
    bool legend_in_title = false;      // the legend in one row at the right of the title line (small plots)
};

// Draws at the cursor, `size` in pixels including labels. With no data, shows `empty_message` instead.
void plotXY(const char* id, const PlotAxes& axes, const std::vector<PlotSeries>& series, ImVec2 size,
            const char* empty_message = "no data yet");

}  // namespace cellsim::app::gui
