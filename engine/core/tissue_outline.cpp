#include "engine/core/tissue_outline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace cellsim {

TissueOutline measureTissueOutline(const World& world, double band_m, double pixel_m) {
    const WallState& w = world.wall;
    TissueOutline out;
    if (w.size() < 3 || pixel_m <= 0) return out;
    double x0 = w.x[0], x1 = w.x[0], y0 = w.y[0], y1 = w.y[0];
    for (std::size_t k = 0; k < w.size(); ++k) {
        x0 = std::min(x0, w.x[k]);
        x1 = std::max(x1, w.x[k]);
        y0 = std::min(y0, w.y[k]);
        y1 = std::max(y1, w.y[k]);
    }
    // Two empty pixels beyond the band on every side: the flood from the border reaches all of the outside.
    const double margin = band_m + 2 * pixel_m;
    x0 -= margin;
    y0 -= margin;
    const std::size_t nx = static_cast<std::size_t>(std::ceil((x1 + margin - x0) / pixel_m));
    const std::size_t ny = static_cast<std::size_t>(std::ceil((y1 + margin - y0) / pixel_m));
    enum : std::uint8_t { kEmpty = 0, kMaterial = 1, kOutside = 2 };
    std::vector<std::uint8_t> grid(nx * ny, kEmpty);
    auto px = [&](std::size_t i) { return x0 + (static_cast<double>(i) + 0.5) * pixel_m; };
    auto py = [&](std::size_t j) { return y0 + (static_cast<double>(j) + 0.5) * pixel_m; };

    // Each cell's polygon, by scanlines through the pixel centres (even-odd crossings).
    std::vector<double> cross;
    for (std::size_t r = 0; r < w.rings(); ++r) {
        const std::size_t b = w.ringBegin(r), e = w.ringEnd(r);
        double ylo = w.y[b], yhi = w.y[b];
        for (std::size_t k = b; k < e; ++k) {
            ylo = std::min(ylo, w.y[k]);
            yhi = std::max(yhi, w.y[k]);
        }
        const auto j0 = static_cast<std::size_t>(std::max(0.0, std::floor((ylo - y0) / pixel_m)));
        const auto j1 = std::min(ny, static_cast<std::size_t>(std::ceil((yhi - y0) / pixel_m)) + 1);
        for (std::size_t j = j0; j < j1; ++j) {
            const double y = py(j);
            cross.clear();
            for (std::size_t k = b; k < e; ++k) {
                const std::size_t n = w.next(k);
                const double ya = w.y[k], yb = w.y[n];
                if ((ya <= y) == (yb <= y)) continue;
                cross.push_back(w.x[k] + (y - ya) / (yb - ya) * (w.x[n] - w.x[k]));
            }
            std::sort(cross.begin(), cross.end());
            for (std::size_t c = 0; c + 1 < cross.size(); c += 2) {
                // Pixel centres x0 + (i + 1/2) pixel inside [cross[c], cross[c + 1]].
                const double lo = std::max(0.0, std::ceil((cross[c] - x0) / pixel_m - 0.5));
                const double hi = std::min(static_cast<double>(nx) - 1, std::floor((cross[c + 1] - x0) / pixel_m - 0.5));
                for (double i = lo; i <= hi; ++i) grid[j * nx + static_cast<std::size_t>(i)] = kMaterial;
            }
        }
    }
    // The wall bands: every pixel centre within band_m of a wall element (a capsule round each segment).
    const double band2 = band_m * band_m;
    for (std::size_t k = 0; k < w.size(); ++k) {
        const std::size_t n = w.next(k);
        const double ax = w.x[k], ay = w.y[k], ex = w.x[n] - ax, ey = w.y[n] - ay;
        const double len2 = ex * ex + ey * ey;
        const auto lo_i = static_cast<std::size_t>(std::max(0.0, std::floor((std::min(ax, ax + ex) - band_m - x0) / pixel_m)));
        const auto hi_i = std::min(nx - 1, static_cast<std::size_t>(std::floor((std::max(ax, ax + ex) + band_m - x0) / pixel_m)));
        const auto lo_j = static_cast<std::size_t>(std::max(0.0, std::floor((std::min(ay, ay + ey) - band_m - y0) / pixel_m)));
        const auto hi_j = std::min(ny - 1, static_cast<std::size_t>(std::floor((std::max(ay, ay + ey) + band_m - y0) / pixel_m)));
        for (std::size_t j = lo_j; j <= hi_j; ++j)
            for (std::size_t i = lo_i; i <= hi_i; ++i) {
                const double qx = px(i) - ax, qy = py(j) - ay;
                const double t = len2 > 0 ? std::clamp((qx * ex + qy * ey) / len2, 0.0, 1.0) : 0.0;
                const double dx = qx - t * ex, dy = qy - t * ey;
                if (dx * dx + dy * dy <= band2) grid[j * nx + i] = kMaterial;
            }
    }
    // The outside: every empty pixel 4-connected to the border (a diagonal step does not pass between two
    // material pixels that touch at a corner).
    std::vector<std::size_t> stack;
    auto push = [&](std::size_t p) {
        if (grid[p] == kEmpty) {
            grid[p] = kOutside;
            stack.push_back(p);
        }
    };
    for (std::size_t i = 0; i < nx; ++i) {
        push(i);
        push((ny - 1) * nx + i);
    }
    for (std::size_t j = 0; j < ny; ++j) {
        push(j * nx);
        push(j * nx + nx - 1);
    }
    while (!stack.empty()) {
        const std::size_t p = stack.back();
        stack.pop_back();
        const std::size_t i = p % nx, j = p / nx;
        if (i > 0) push(p - 1);
        if (i + 1 < nx) push(p + 1);
        if (j > 0) push(p - nx);
        if (j + 1 < ny) push(p + nx);
    }
    std::size_t inside = 0, space = 0;
    for (std::uint8_t g : grid) {
        if (g != kOutside) ++inside;
        if (g == kEmpty) ++space;
    }
    const double pixel_area = pixel_m * pixel_m;
    out.outline_area_m2 = static_cast<double>(inside) * pixel_area;
    out.space_area_m2 = static_cast<double>(space) * pixel_area;
    return out;
}

TissueOutline measureTissueOutline(const World& world) {
    const double g = world.wall_thickness_m + world.lamella_thickness_m;
    const double thinnest = world.lamella_thickness_m > 0 ? std::min(world.lamella_thickness_m, world.wall_thickness_m)
                                                          : world.wall_thickness_m;
    // At most kMaxRasterSide pixels across the tissue: a tissue of millimetre cells coarsens the raster (its
    // thin bands then count less exactly) rather than ask for gigabytes each measurement.
    constexpr double kMaxRasterSide = 4096;
    const auto& w = world.wall;
    double extent_m = 0;
    if (w.size() > 0) {
        const auto [x_lo, x_hi] = std::minmax_element(w.x.begin(), w.x.end());
        const auto [y_lo, y_hi] = std::minmax_element(w.y.begin(), w.y.end());
        extent_m = std::max(*x_hi - *x_lo, *y_hi - *y_lo);
    }
    const double pixel_m = std::max(0.5 * thinnest, extent_m / kMaxRasterSide);
    return measureTissueOutline(world, 0.5 * 1.05 * g, pixel_m);
}

}  // namespace cellsim
