#include "render/view_transform.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "render/frame_layout.hpp"

namespace cellsim::render {
namespace {

WorldPoint meanOf(const std::vector<double>& xs, const std::vector<double>& ys) {
    const std::size_t n = std::min(xs.size(), ys.size());
    WorldPoint mean;
    if (n == 0) return mean;
    for (std::size_t i = 0; i < n; ++i) {
        mean.x_m += xs[i];
        mean.y_m += ys[i];
    }
    mean.x_m /= static_cast<double>(n);
    mean.y_m /= static_cast<double>(n);
    return mean;
}

}  // namespace

WorldPoint wallCentroid(const Snapshot& s) {
    const std::size_t n = std::min(s.wall_x_m.size(), s.wall_y_m.size());
    if (n == 0) return meanOf(s.fluid_x_m, s.fluid_y_m);
    // Shoelace centroid, taken relative to the first bead to keep the products well conditioned.
    const double x0 = s.wall_x_m[0], y0 = s.wall_y_m[0];
    double twice_area = 0.0, cx = 0.0, cy = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t next = s.wallNext(k) % n;
        const double xa = s.wall_x_m[k] - x0, ya = s.wall_y_m[k] - y0;
        const double xb = s.wall_x_m[next] - x0, yb = s.wall_y_m[next] - y0;
        const double cross = xa * yb - xb * ya;
        twice_area += cross;
        cx += (xa + xb) * cross;
        cy += (ya + yb) * cross;
    }
    // A collapsed or self-cancelling polygon has no meaningful area centroid.
    const WorldPoint mean = meanOf(s.wall_x_m, s.wall_y_m);
    double extent = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        extent = std::max(extent, std::hypot(s.wall_x_m[k] - mean.x_m, s.wall_y_m[k] - mean.y_m));
    }
    if (std::abs(twice_area) <= 1e-9 * extent * extent) return mean;
    return {x0 + cx / (3.0 * twice_area), y0 + cy / (3.0 * twice_area)};
}

double fitHalfExtent_m(const Snapshot& s, WorldPoint centre) {
    double reach = 0.0;
    auto include = [&](const std::vector<double>& xs, const std::vector<double>& ys, double pad) {
        const std::size_t n = std::min(xs.size(), ys.size());
        for (std::size_t i = 0; i < n; ++i) {
            reach = std::max({reach, std::abs(xs[i] - centre.x_m) + pad,
                              std::abs(ys[i] - centre.y_m) + pad});
        }
    };
    if (!s.wall_x_m.empty()) {
        include(s.wall_x_m, s.wall_y_m, 0.5 * s.wall_thickness_m);
    } else {
        include(s.fluid_x_m, s.fluid_y_m, 0.0);
    }
    if (!(reach > 0.0)) reach = 100e-6;  // empty snapshot: a plant-cell-sized window
    return 1.1 * reach;
}

ViewTransform computeViewTransform(const Snapshot& snapshot, const RenderOptions& options) {
    const FrameLayout layout = computeFrameLayout(options);
    ViewTransform view;
    view.centre = options.auto_centre ? wallCentroid(snapshot)
                                      : WorldPoint{options.centre_x_m, options.centre_y_m};
    const double half_extent_m = options.half_extent_m > 0.0
                                     ? options.half_extent_m
                                     : fitHalfExtent_m(snapshot, view.centre);
    const double half_side_px = 0.5 * std::min(layout.plot.width, layout.plot.height);
    view.pixels_per_m = half_side_px / half_extent_m;
    view.centre_px = {layout.plot.x + 0.5 * layout.plot.width, layout.plot.y + 0.5 * layout.plot.height};
    return view;
}

}  // namespace cellsim::render
