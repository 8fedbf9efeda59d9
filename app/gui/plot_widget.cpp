#include "app/gui/plot_widget.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "app/gui/gui_style.hpp"

namespace cellsim::app::gui {
namespace {

struct Range {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    void add(double v) {
        if (!std::isfinite(v)) return;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    bool empty() const { return !(lo <= hi); }
};

// The smallest 1, 2 or 5 times a power of ten that gives at most target_ticks ticks over span.
double niceStep(double span, int target_ticks) {
    const double raw = span / target_ticks;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / magnitude;
    return (f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 5.0 ? 5.0 : 10.0) * magnitude;
}

// Pads the range a little and widens it to the minimum span; ticks fall at multiples of `step` inside it,
// about `ticks` of them (fewer on a small plot, so the labels never touch).
Range finish(Range r, double min_span, bool include, double include_value, int ticks, double& step) {
    if (include) r.add(include_value);
    if (r.empty()) r = {0.0, 1.0};
    const double span = r.hi - r.lo;
    double want = std::max(min_span, 1e-9 * std::max(std::abs(r.lo), std::abs(r.hi)));
    if (!(want > 0)) want = 1.0;  // a single point at 0 with no minimum span
    if (span < want) {
        const double mid = 0.5 * (r.lo + r.hi);
        r.lo = mid - 0.5 * want;
        r.hi = mid + 0.5 * want;
    } else {
        r.lo -= 0.05 * span;
        r.hi += 0.05 * span;
    }
    step = niceStep(r.hi - r.lo, ticks);
    return r;
}

std::string tickText(double v, double step) {
    char text[32];
    const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
    if (std::abs(v) < 0.5 * step) v = 0.0;  // no "-0"
    std::snprintf(text, sizeof text, "%.*f", std::min(decimals, 6), v);
    return text;
}

}  // namespace

void plotXY(const char* id, const PlotAxes& axes, const std::vector<PlotSeries>& series, ImVec2 size,
            const char* empty_message) {
    ImGui::PushID(id);
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("##plot", size);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float line = ImGui::GetTextLineHeight();
    const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text);

    dl->AddText(origin, text, axes.title.c_str());
    bool any = false;
    Range xr, yr;
    for (const PlotSeries& s : series)
        for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
            if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
            xr.add(s.x[i]);
            yr.add(s.y[i]);
            any = true;
        }
    // One tick label per ~2 lines of height and per ~6 characters of width.
    const int y_ticks = std::clamp(static_cast<int>((size.y - 3.3f * line) / (1.8f * line)), 2, 5);
    const int x_ticks = std::clamp(static_cast<int>(size.x / (6.0f * ImGui::CalcTextSize("0").x)), 2, 6);
    double x_step = 1, y_step = 1;
    xr = finish(xr, axes.min_x_span, axes.include_x, axes.include_x_value, x_ticks, x_step);
    yr = finish(yr, axes.min_y_span, axes.include_y, axes.include_y_value, y_ticks, y_step);

    // Margins: y tick labels on the left, x tick labels and the x title below, the title above.
    float y_label_width = 0;
    const double x_first = std::ceil(xr.lo / x_step) * x_step, y_first = std::ceil(yr.lo / y_step) * y_step;
    for (double v = y_first; v <= yr.hi; v += y_step)
        y_label_width = std::max(y_label_width, ImGui::CalcTextSize(tickText(v, y_step).c_str()).x);
    const ImVec2 p0(origin.x + y_label_width + 6.0f, origin.y + line * 1.2f);
    const ImVec2 p1(origin.x + size.x - 0.6f * ImGui::CalcTextSize("000").x, origin.y + size.y - line * 2.1f);
    if (p1.x - p0.x < 20 || p1.y - p0.y < 20) {
        ImGui::PopID();
        return;
    }
    dl->AddRectFilled(p0, p1, IM_COL32(255, 255, 255, 255));
    if (!any) {  // no axes for no data: just the frame and why it is empty
        dl->AddRect(p0, p1, IM_COL32(90, 90, 90, 255));
        const float wrap = p1.x - p0.x - 12.0f;
        const ImVec2 t = ImGui::CalcTextSize(empty_message, nullptr, false, wrap);
        dl->PushClipRect(p0, p1, true);  // a message taller than a small frame stays inside it
        dl->AddText(nullptr, 0.0f, ImVec2(0.5f * (p0.x + p1.x - t.x), std::max(p0.y, 0.5f * (p0.y + p1.y - t.y))),
                    IM_COL32(70, 70, 70, 255), empty_message, nullptr, wrap);
        dl->PopClipRect();
        ImGui::PopID();
        return;
    }
    auto toScreen = [&](double x, double y) {
        return ImVec2(static_cast<float>(p0.x + (x - xr.lo) / (xr.hi - xr.lo) * (p1.x - p0.x)),
                      static_cast<float>(p1.y - (y - yr.lo) / (yr.hi - yr.lo) * (p1.y - p0.y)));
    };
    for (double v = x_first; v <= xr.hi; v += x_step) {
        const float sx = toScreen(v, yr.lo).x;
        dl->AddLine(ImVec2(sx, p0.y), ImVec2(sx, p1.y), kPlotGridColour);
        const std::string t = tickText(v, x_step);
        dl->AddText(ImVec2(sx - 0.5f * ImGui::CalcTextSize(t.c_str()).x, p1.y + 2.0f), text, t.c_str());
    }
    for (double v = y_first; v <= yr.hi; v += y_step) {
        const float sy = toScreen(xr.lo, v).y;
        dl->AddLine(ImVec2(p0.x, sy), ImVec2(p1.x, sy), kPlotGridColour);
        const std::string t = tickText(v, y_step);
        dl->AddText(ImVec2(p0.x - 4.0f - ImGui::CalcTextSize(t.c_str()).x, sy - 0.5f * line), text, t.c_str());
    }
    dl->AddRect(p0, p1, IM_COL32(90, 90, 90, 255));
    const ImVec2 xl = ImGui::CalcTextSize(axes.x_label.c_str());
    dl->AddText(ImVec2(0.5f * (p0.x + p1.x - xl.x), p1.y + line * 1.1f), text, axes.x_label.c_str());

    dl->PushClipRect(p0, p1, true);
    int labelled = 0;
    float legend_w = 0;
    for (const PlotSeries& s : series)
        if (!s.label.empty()) {
            ++labelled;
            legend_w = std::max(legend_w, ImGui::CalcTextSize(s.label.c_str()).x);
        }
    float legend_y = axes.legend_top_left ? p0.y + 2.0f : p1.y - 2.0f - labelled * line;
    const float legend_x = axes.legend_top_left ? p0.x + 26.0f : p1.x - 6.0f - legend_w;
    for (const PlotSeries& s : series) {
        const std::size_t n = std::min(s.x.size(), s.y.size());
        if (s.markers) {
            for (std::size_t i = 0; i < n; ++i) {
                const ImVec2 p = toScreen(s.x[i], s.y[i]);
                dl->AddCircle(p, 3.5f, s.colour, 12, 1.5f);
            }
        } else if (n >= 2) {
            std::vector<ImVec2> points;
            points.reserve(n);
            for (std::size_t i = 0; i < n; ++i)
                if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) points.push_back(toScreen(s.x[i], s.y[i]));
            dl->AddPolyline(points.data(), static_cast<int>(points.size()), s.colour, ImDrawFlags_None, 2.0f);
        }
        if (s.mark_last && n > 0) dl->AddCircleFilled(toScreen(s.x[n - 1], s.y[n - 1]), 5.0f, s.colour);
        if (!s.label.empty() && !axes.legend_in_title) {
            const float x = legend_x;
            dl->AddRectFilled(ImVec2(x - 20.0f, legend_y), ImVec2(x + legend_w + 4.0f, legend_y + line),
                              IM_COL32(255, 255, 255, 220));
            if (s.markers)  // the legend shows the mark the data use
                dl->AddCircle(ImVec2(x - 11.0f, legend_y + 0.5f * line), 3.5f, s.colour, 12, 1.5f);
            else
                dl->AddRectFilled(ImVec2(x - 16.0f, legend_y + 0.5f * line - 2.0f),
                                  ImVec2(x - 6.0f, legend_y + 0.5f * line + 2.0f), s.colour);
            dl->AddText(ImVec2(x, legend_y), text, s.label.c_str());
            legend_y += line;
        }
    }
    dl->PopClipRect();
    if (axes.legend_in_title) {  // right-aligned on the title line: a swatch and the label of each series
        float x = origin.x + size.x;
        for (auto s = series.rbegin(); s != series.rend(); ++s) {
            if (s->label.empty()) continue;
            x -= ImGui::CalcTextSize(s->label.c_str()).x;
            dl->AddText(ImVec2(x, origin.y), text, s->label.c_str());
            const float mid = origin.y + 0.5f * line;
            dl->AddRectFilled(ImVec2(x - 14.0f, mid - 2.0f), ImVec2(x - 4.0f, mid + 2.0f), s->colour);
            x -= 24.0f;
        }
    }
    ImGui::PopID();
}

}  // namespace cellsim::app::gui
