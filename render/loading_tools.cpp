#include "render/loading_tools.hpp"

#include <algorithm>
#include <cmath>

namespace cellsim::render {

namespace {
const Rgba kSteel{0.42f, 0.47f, 0.55f, 1.0f};

void appendPlates(const Snapshot& s, const ViewTransform& view, DrawLayer& out) {
    if (!s.plates_engaged) return;
    const double ax = s.plate_axis_x, ay = s.plate_axis_y, tx = -ay, ty = ax;  // axis and the plates' direction
    double reach_m = 0;  // the cell's half extent along the plates
    for (std::size_t k = 0; k < s.wall_x_m.size() && k < s.wall_y_m.size(); ++k)
        reach_m = std::max(reach_m, std::abs(tx * (s.wall_x_m[k] - s.plate_centre_x_m) + ty * (s.wall_y_m[k] - s.plate_centre_y_m)));
    const double half_len_m = 1.25 * std::max(reach_m, 0.5 * s.plate_separation_m);
    const double thick_m = std::max(0.06 * half_len_m, 6.0 / view.pixels_per_m);  // at least 6 px thick
    for (int side : {1, -1}) {
        const double fx = s.plate_centre_x_m + side * 0.5 * s.plate_separation_m * ax;
        const double fy = s.plate_centre_y_m + side * 0.5 * s.plate_separation_m * ay;
        const double ox = side * thick_m * ax, oy = side * thick_m * ay;
        const PixelPoint a = view.toPixel(fx - half_len_m * tx, fy - half_len_m * ty);
        const PixelPoint b = view.toPixel(fx + half_len_m * tx, fy + half_len_m * ty);
        const PixelPoint d = view.toPixel(fx - half_len_m * tx + ox, fy - half_len_m * ty + oy);
        // The plate as a bar along its mid-line, every edge smoothed.
        const PixelPoint mid_a{0.5 * (a.x_px + d.x_px), 0.5 * (a.y_px + d.y_px)};
        const PixelPoint mid_b{b.x_px + 0.5 * (d.x_px - a.x_px), b.y_px + 0.5 * (d.y_px - a.y_px)};
        const float half_thick_px = static_cast<float>(0.5 * std::hypot(d.x_px - a.x_px, d.y_px - a.y_px));
        appendSegment(out, mid_a, mid_b, half_thick_px, kSteel, true);
    }
}

}  // namespace

void appendLoadingTools(const Snapshot& s, const ViewTransform& view, DrawLayer& out) {
    appendPlates(s, view, out);
    if (s.probe_engaged) {
        const PixelPoint c = view.toPixel(s.probe_x_m, s.probe_y_m);
        out.discs.push_back({static_cast<float>(c.x_px), static_cast<float>(c.y_px),
                             std::max(3.0f, static_cast<float>(s.probe_radius_m * view.pixels_per_m)), 0.0f, kSteel});
    }
}

}  // namespace cellsim::render
