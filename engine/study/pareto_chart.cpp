#include "engine/study/pareto_chart.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace cellsim {

namespace {

// The plot area is pinned to fixed screen pixels, so each label's box can be computed from its point: a label
// takes the first of eight places round its point that overlaps no marker, no earlier label and not the key.
constexpr double kWidth = 1400, kHeight = 900;                              // pngcairo size [px]
constexpr double kLeft = 0.08, kRight = 0.98, kBottom = 0.09, kTop = 0.91;  // plot area [screen fraction]
constexpr double kCharW = 7.5, kCharH = 15;                                 // a character of the 11-pt label font [px]

struct Box {
    double x0, y0, x1, y1;
    bool hits(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

double decadeBelow(double v) { return std::pow(10.0, std::floor(std::log10(v))); }
double decadeAbove(double v) { return std::pow(10.0, std::ceil(std::log10(v) + 1e-9)); }

struct Axes {
    double x0, x1, y0, y1;  // log-axis ranges
    double px(double x) const {
        return kWidth * (kLeft + (kRight - kLeft) * std::log10(x / x0) / std::log10(x1 / x0));
    }
    double py(double y) const {
        return kHeight * (kBottom + (kTop - kBottom) * std::log10(y / y0) / std::log10(y1 / y0));
    }
};

struct Placed {
    double dx, dy;  // offset of the anchor from the point [px]
    const char* align;
};

// The label places tried, nearest first: right, left, above, below, then the four diagonals.
Placed place(double px, double py, double text_w, double gap, const std::vector<Box>& taken, const Box& area,
             Box& out) {
    const double h = kCharH;
    const Placed tries[] = {{gap, 0, "left"},
                            {-gap, 0, "right"},
                            {0, gap + h / 2, "center"},
                            {0, -gap - h / 2, "center"},
                            {gap * 0.7, gap * 0.9, "left"},
                            {gap * 0.7, -gap * 0.9, "left"},
                            {-gap * 0.7, gap * 0.9, "right"},
                            {-gap * 0.7, -gap * 0.9, "right"}};
    for (const Placed& t : tries) {
        const double ax = px + t.dx, ay = py + t.dy;
        const std::string align = t.align;
        const double x0 = align == "left" ? ax : align == "right" ? ax - text_w : ax - text_w / 2;
        const Box b{x0, ay - h / 2, x0 + text_w, ay + h / 2};
        if (b.x0 < area.x0 || b.x1 > area.x1 || b.y0 < area.y0 || b.y1 > area.y1) continue;
        if (std::none_of(taken.begin(), taken.end(), [&](const Box& o) { return b.hits(o); })) {
            out = b;
            return t;
        }
    }
    const double x0 = px + gap;
    out = {x0, py - h / 2, x0 + text_w, py + h / 2};
    return tries[0];  // nowhere free: to the right, as gnuplot would
}

}  // namespace

std::string paretoGnuplotScript(const ParetoChart& chart) {
    std::vector<const ChartPoint*> shown, front;
    for (const ChartPoint& p : chart.points)
        if (std::isfinite(p.y) && p.y > 0 && p.x > 0) shown.push_back(&p);
    for (const ChartPoint* p : shown)
        if (p->on_front) front.push_back(p);
    std::sort(front.begin(), front.end(), [](const ChartPoint* a, const ChartPoint* b) { return a->x < b->x; });
    Axes ax{1, 10, 1, 10};
    if (!shown.empty()) {
        ax = {1e300, 0, 1e300, 0};
        for (const ChartPoint* p : shown) {
            ax.x0 = std::min(ax.x0, p->x);
            ax.x1 = std::max(ax.x1, p->x);
            ax.y0 = std::min(ax.y0, p->y);
            ax.y1 = std::max(ax.y1, p->y);
        }
        ax = {decadeBelow(ax.x0), decadeAbove(ax.x1), decadeBelow(ax.y0), decadeAbove(ax.y1)};
    }
    auto colourOf = [&](const ChartPoint& p) {
        for (const ChartGroup& g : chart.groups)
            if (p.group == g.name) return g.colour;
        return std::string("#000000");
    };

    std::ostringstream g;
    g << "# " << chart.comment << "\n"
         "set terminal pngcairo size " << kWidth << "," << kHeight << " font 'DejaVu Sans,15' linewidth 2\n"
         "set output '" << chart.png_file << "'\n"
         "set datafile separator ','\n"
         "set termoption noenhanced\n"
         "set logscale xy\nset grid xtics ytics mxtics mytics\n"
         "set lmargin at screen " << kLeft << "\nset rmargin at screen " << kRight << "\n"
         "set bmargin at screen " << kBottom << "\nset tmargin at screen " << kTop << "\n"
         "set xrange [" << ax.x0 << ":" << ax.x1 << "]\nset yrange [" << ax.y0 << ":" << ax.y1 << "]\n"
         "set key top left font ',13' box opaque\n"
         "set title \"" << chart.title << "\" font ',14'\n"
         "set xlabel '" << chart.x_label << "'\n"
         "set ylabel '" << chart.y_label << "'\n";
    // Labels: front points first, then by priority; the key (top left) is kept clear.
    const Box area{kLeft * kWidth, kBottom * kHeight, kRight * kWidth, kTop * kHeight};
    std::vector<Box> taken = {{area.x0, area.y1 - 175, area.x0 + 230, area.y1}};  // the key
    for (const ChartPoint* p : shown) {
        const double px = ax.px(p->x), py = ax.py(p->y), m = p->on_front ? 15 : 9;
        taken.push_back({px - m, py - m, px + m, py + m});
    }
    std::vector<const ChartPoint*> order = shown;
    std::stable_sort(order.begin(), order.end(), [](const ChartPoint* a, const ChartPoint* b) {
        if (a->on_front != b->on_front) return a->on_front;
        return !a->on_front && a->label_priority < b->label_priority;
    });
    int tag = 1;
    for (const ChartPoint* p : order) {
        const double px = ax.px(p->x), py = ax.py(p->y);
        Box b{};
        const Placed at =
            place(px, py, kCharW * static_cast<double>(p->label.size()), p->on_front ? 19 : 12, taken, area, b);
        taken.push_back(b);
        g << "set label " << ++tag << " '" << p->label << "' at " << p->x << "," << p->y << " " << at.align
          << " offset screen " << at.dx / kWidth << "," << at.dy / kHeight << " font ',11' tc rgb '" << colourOf(*p)
          << "' front\n";
    }
    g << "$front << EOD\n";
    for (const ChartPoint* p : front) g << p->x << "," << p->y << "\n";  // the separator is ','
    g << "EOD\n";
    g << "plot $front using 1:2 with lines lw 3 lc rgb '#aaaaaa' title 'Pareto front', \\\n"
         "     $front using 1:2 with points pt 6 ps 3.2 lw 2 lc rgb '#c0392b' title 'on the front'";
    for (const ChartGroup& grp : chart.groups) {
        g << ", \\\n     '" << chart.csv_file << "' using (strcol('" << chart.group_column << "') eq '" << grp.name
          << "' ? column('" << chart.x_column << "') : 1/0):'" << chart.y_column << "' with points pt "
          << grp.point_type << " ps 1.8 lc rgb '" << grp.colour << "' title '" << grp.name << "'";
    }
    g << "\n";
    return g.str();
}

}  // namespace cellsim
