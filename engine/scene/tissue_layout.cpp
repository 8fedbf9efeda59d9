#include "engine/scene/tissue_layout.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cellsim {

namespace {

constexpr double kSixty = std::numbers::pi / 3.0;

Point rotated(const Point& p, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return {c * p.first - s * p.second, s * p.first + c * p.second};
}

}  // namespace

double RoundedHexagon::flat_m() const { return (perimeter_m - 2.0 * std::numbers::pi * corner_m) / 6.0; }

double RoundedHexagon::apothem_m() const { return flat_m() * std::sqrt(3.0) / 2.0 + corner_m; }

std::vector<Point> RoundedHexagon::beads(std::size_t n) const {
    // One side is the upper half of flat 0, the corner arc of 60 degrees about the inner hexagon's vertex
    // (F sqrt(3)/2, F/2), and the lower half of flat 1; the other five sides are it rotated by 60 degrees.
    const double flat = flat_m(), side = flat + corner_m * kSixty;
    const double inner = flat * std::sqrt(3.0) / 2.0, a = inner + corner_m;
    std::vector<Point> out;
    out.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
        const double s = perimeter_m * static_cast<double>(k) / static_cast<double>(n);
        const double j = std::min(5.0, std::floor(s / side));
        const double u = s - j * side;
        Point p;
        if (u < 0.5 * flat) {
            p = {a, u};
        } else if (u < 0.5 * flat + corner_m * kSixty) {
            const double alpha = (u - 0.5 * flat) / corner_m;
            p = {inner + corner_m * std::cos(alpha), 0.5 * flat + corner_m * std::sin(alpha)};
        } else {
            p = rotated({a, -0.5 * flat + (u - 0.5 * flat - corner_m * kSixty)}, kSixty);
        }
        out.push_back(rotated(p, j * kSixty));
    }
    return out;
}

bool RoundedHexagon::contains(double x, double y, double inset_m) const {
    // The rounded hexagon is the inner hexagon (side F) grown by r_c: a point is inside the inset outline when
    // its distance to the inner hexagon is at most r_c - inset (zero inside it).
    const double flat = flat_m(), inner = flat * std::sqrt(3.0) / 2.0;
    const double reach = corner_m - inset_m;
    bool inside = true;
    double outside = 1e300;  // distance to the inner hexagon: the nearest of its six sides
    for (int j = 0; j < 6; ++j) {
        const double c = std::cos(j * kSixty), s = std::sin(j * kSixty);
        const double along = c * x + s * y, across = -s * x + c * y;  // in the frame of flat j
        inside = inside && along <= inner;
        const double t = std::clamp(across, -0.5 * flat, 0.5 * flat);
        outside = std::min(outside, std::hypot(along - inner, across - t));
    }
    if (inside) outside = 0;
    return reach >= 0 && outside <= reach;
}

std::vector<Point> hexagonalCentres(int rings, double spacing_m) {
    std::vector<Point> out{{0.0, 0.0}};
    for (int r = 1; r <= rings; ++r) {
        // Ring r: start r steps along direction 0, then walk r steps along each of the six edge directions.
        Point p{r * spacing_m, 0.0};
        for (int side = 0; side < 6; ++side) {
            const double angle = (side + 2) * kSixty;  // the walk direction along this side of the ring
            for (int step = 0; step < r; ++step) {
                out.push_back(p);
                p = {p.first + spacing_m * std::cos(angle), p.second + spacing_m * std::sin(angle)};
            }
        }
    }
    return out;
}

}  // namespace cellsim
