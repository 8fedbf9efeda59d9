#include "engine/core/ring_crossing.hpp"

#include <algorithm>

#include "engine/core/geometry.hpp"

namespace cellsim {

namespace {

// Orientation of c against the line a -> b: > 0 left, < 0 right.
double orient(double ax, double ay, double bx, double by, double cx, double cy) {
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

bool segmentsCross(double ax, double ay, double bx, double by, double cx, double cy, double dx, double dy) {
    const double o1 = orient(ax, ay, bx, by, cx, cy), o2 = orient(ax, ay, bx, by, dx, dy);
    const double o3 = orient(cx, cy, dx, dy, ax, ay), o4 = orient(cx, cy, dx, dy, bx, by);
    return ((o1 > 0) != (o2 > 0)) && ((o3 > 0) != (o4 > 0)) && o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0;
}

struct Ring {
    std::vector<double> x, y;
    double xmin, xmax, ymin, ymax;
};

Ring ringOf(const WallState& w, std::size_t r) {
    Ring g;
    g.x.assign(w.x.begin() + static_cast<std::ptrdiff_t>(w.ringBegin(r)), w.x.begin() + static_cast<std::ptrdiff_t>(w.ringEnd(r)));
    g.y.assign(w.y.begin() + static_cast<std::ptrdiff_t>(w.ringBegin(r)), w.y.begin() + static_cast<std::ptrdiff_t>(w.ringEnd(r)));
    const auto [xlo, xhi] = std::minmax_element(g.x.begin(), g.x.end());
    const auto [ylo, yhi] = std::minmax_element(g.y.begin(), g.y.end());
    g.xmin = *xlo, g.xmax = *xhi, g.ymin = *ylo, g.ymax = *yhi;
    return g;
}

bool cross(const Ring& a, const Ring& b) {
    if (a.xmax < b.xmin || b.xmax < a.xmin || a.ymax < b.ymin || b.ymax < a.ymin) return false;
    const std::size_t na = a.x.size(), nb = b.x.size();
    for (std::size_t i = 0; i < na; ++i) {
        const std::size_t i1 = (i + 1) % na;
        for (std::size_t j = 0; j < nb; ++j) {
            const std::size_t j1 = (j + 1) % nb;
            if (segmentsCross(a.x[i], a.y[i], a.x[i1], a.y[i1], b.x[j], b.y[j], b.x[j1], b.y[j1])) return true;
        }
    }
    // No crossing element: one ring may still lie wholly inside the other.
    return pointInPolygon(Polygon{b.x, b.y}, a.x[0], a.y[0]) || pointInPolygon(Polygon{a.x, a.y}, b.x[0], b.y[0]);
}

}  // namespace

std::vector<std::pair<std::size_t, std::size_t>> crossingRings(const World& world) {
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    const std::size_t n = world.wall.rings();
    if (n < 2) return pairs;
    std::vector<Ring> rings;
    for (std::size_t r = 0; r < n; ++r) rings.push_back(ringOf(world.wall, r));
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j)
            if (cross(rings[i], rings[j])) pairs.emplace_back(i, j);
    return pairs;
}

}  // namespace cellsim
