#include "engine/core/shape_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/core/cell_view.hpp"
#include "engine/core/geometry.hpp"

namespace cellsim {

namespace {

// Union-find for the fluid's connected pieces.
std::size_t root(std::vector<std::size_t>& parent, std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
}

}  // namespace

WallLobes wallLobes(const World& world, double r0) {
    WallLobes lobes;
    const auto& f = world.fluid;
    const auto& w = world.wall;
    const std::size_t nf = f.size(), nw = w.size();
    lobes.min_lobe_particles = static_cast<int>(nf);
    if (nw < 3) return lobes;
    // Lobes: behind each neck (beads k, l at least 3 apart along the ring, closer than 2 r0), the smaller side
    // of the ring; count the fluid particles inside that sub-polygon. A lobe with no fluid at all is a fold of
    // wall on wall (a pleat of a crumpled wall), not a petal: it is counted apart (empty_lobes), and whatever
    // space it encloses beyond the contact standoff shows in the void fraction; min_lobe_particles is the
    // fewest particles over lobes that hold fluid (MODEL §4.4's criterion is aimed at single-particle petals). The smaller side must also be at least
    // three neck widths (6 r0) long, or it cannot close a loop: a wall whose rest length has shrunk (contraction,
    // turgor_law: 3 l0 = 5.7 um < 2 r0 at l0/l0,fresh = 0.4) would otherwise count every gentle bend as a neck.
    std::vector<double> arc(nw + 1, 0.0);  // arc[i]: wall length from bead 0 to bead i [m]
    for (std::size_t i = 0; i < nw; ++i) {
        const std::size_t i1 = (i + 1 == nw) ? 0 : i + 1;
        arc[i + 1] = arc[i] + std::hypot(w.x[i1] - w.x[i], w.y[i1] - w.y[i]);
    }
    for (std::size_t k = 0; k < nw; ++k)
        for (std::size_t l = k + 3; l < nw; ++l) {
            const std::size_t ring = std::min(l - k, nw - (l - k));
            if (ring < 3 || std::hypot(w.x[k] - w.x[l], w.y[k] - w.y[l]) >= 2 * r0) continue;
            const double inner = arc[l] - arc[k], side = std::min(inner, arc[nw] - inner);
            if (side < 6 * r0) continue;
            ++lobes.necks;
            std::vector<double> lx, ly;
            const bool inner_smaller = (l - k) <= nw / 2;
            const std::size_t start = inner_smaller ? k : l, count = inner_smaller ? l - k + 1 : nw - (l - k) + 1;
            for (std::size_t i = 0; i < count; ++i) {
                lx.push_back(w.x[(start + i) % nw]);
                ly.push_back(w.y[(start + i) % nw]);
            }
            const Polygon lobe{lx, ly};
            int n = 0;
            for (std::size_t a = 0; a < nf; ++a) n += pointInPolygon(lobe, f.x[a], f.y[a]);
            if (n == 0)
                ++lobes.empty_lobes;
            else if (n < lobes.min_lobe_particles || lobes.smallest_count == 0) {
                lobes.min_lobe_particles = std::min(lobes.min_lobe_particles, n);
                lobes.smallest_first = start;
                lobes.smallest_count = count;
            }
        }
    return lobes;
}

ShapeMetrics measureShape(const World& world, double r0) {
    ShapeMetrics s;
    const auto& f = world.fluid;
    const auto& w = world.wall;
    const std::size_t nf = f.size(), nw = w.size();
    if (nf == 0 || nw < 3) return s;
    if (isTissue(world)) return s;  // a tissue's cells are measured one by one (cellWorld)
    double mass = 0, vol = 0;
    for (std::size_t a = 0; a < nf; ++a) {
        mass += f.mass[a];
        vol += f.mass[a] / f.rho[a];
    }
    const double rho_mean = mass / vol;
    s.fluid_area_m2 = mass / (rho_mean * world.height_m);
    s.spacing_m = std::sqrt(s.fluid_area_m2 / static_cast<double>(nf));
    const double d = s.spacing_m;
    const Polygon poly{w.x, w.y};

    // Bucket the fluid on a grid of cell d for the nearest-particle queries below.
    double xmin = w.x[0], xmax = w.x[0], ymin = w.y[0], ymax = w.y[0];
    for (std::size_t k = 0; k < nw; ++k) {
        xmin = std::min(xmin, w.x[k]);
        xmax = std::max(xmax, w.x[k]);
        ymin = std::min(ymin, w.y[k]);
        ymax = std::max(ymax, w.y[k]);
    }
    const int gx = static_cast<int>((xmax - xmin) / d) + 3, gy = static_cast<int>((ymax - ymin) / d) + 3;
    std::vector<std::vector<std::uint32_t>> cells(static_cast<std::size_t>(gx) * static_cast<std::size_t>(gy));
    auto cellOf = [&](double x, double y, int& cx, int& cy) {
        cx = std::clamp(static_cast<int>((x - xmin) / d) + 1, 0, gx - 1);
        cy = std::clamp(static_cast<int>((y - ymin) / d) + 1, 0, gy - 1);
    };
    for (std::uint32_t a = 0; a < nf; ++a) {
        int cx, cy;
        cellOf(f.x[a], f.y[a], cx, cy);
        cells[static_cast<std::size_t>(cy) * gx + cx].push_back(a);
    }
    // Nearest fluid particle within `reach` cells (returns infinity beyond).
    auto nearestFluid = [&](double x, double y, int reach) {
        int cx, cy;
        cellOf(x, y, cx, cy);
        double best = INFINITY;
        for (int oy = std::max(0, cy - reach); oy <= std::min(gy - 1, cy + reach); ++oy)
            for (int ox = std::max(0, cx - reach); ox <= std::min(gx - 1, cx + reach); ++ox)
                for (std::uint32_t a : cells[static_cast<std::size_t>(oy) * gx + ox])
                    best = std::min(best, std::hypot(f.x[a] - x, f.y[a] - y));
        return best;
    };

    // Gap layer: per segment, the distance from its midpoint to the nearest particle, less the half spacing
    // that particle's own area reaches; times the segment length.
    const int gap_reach = static_cast<int>(std::ceil((r0 + 3 * d) / d));
    for (std::size_t k = 0; k < nw; ++k) {
        const std::size_t k1 = (k + 1) % nw;
        const double mx = 0.5 * (w.x[k] + w.x[k1]), my = 0.5 * (w.y[k] + w.y[k1]);
        const double gap = std::max(0.0, nearestFluid(mx, my, gap_reach) - 0.5 * d);
        if (std::isfinite(gap)) s.gap_layer_m2 += gap * std::hypot(w.x[k1] - w.x[k], w.y[k1] - w.y[k]);
    }
    s.area_balance = std::abs(signedArea(poly)) / (s.fluid_area_m2 + s.gap_layer_m2);

    // Void fraction: grid nodes (spacing d) inside the wall, farther than r0 + d/2 from every wall or virtual
    // bead (so the standoff layer does not count), with no fluid particle within d.
    std::size_t inside = 0, empty = 0;
    const double clear = r0 + 0.5 * d;
    for (double y = ymin + 0.5 * d; y < ymax; y += d)
        for (double x = xmin + 0.5 * d; x < xmax; x += d) {
            if (!pointInPolygon(poly, x, y)) continue;
            bool near_wall = false;
            for (std::size_t k = 0; k < nw && !near_wall; ++k) {
                const std::size_t k1 = (k + 1) % nw;
                near_wall = std::hypot(w.x[k] - x, w.y[k] - y) < clear ||
                            std::hypot(0.5 * (w.x[k] + w.x[k1]) - x, 0.5 * (w.y[k] + w.y[k1]) - y) < clear;
            }
            if (near_wall) continue;
            ++inside;
            if (!(nearestFluid(x, y, 2) <= d)) ++empty;
        }
    s.void_fraction = inside ? static_cast<double>(empty) / static_cast<double>(inside) : 0.0;

    // Connected pieces of the fluid at 1.5 d.
    std::vector<std::size_t> parent(nf);
    std::iota(parent.begin(), parent.end(), 0);
    for (std::uint32_t a = 0; a < nf; ++a) {
        int cx, cy;
        cellOf(f.x[a], f.y[a], cx, cy);
        for (int oy = std::max(0, cy - 2); oy <= std::min(gy - 1, cy + 2); ++oy)
            for (int ox = std::max(0, cx - 2); ox <= std::min(gx - 1, cx + 2); ++ox)
                for (std::uint32_t b : cells[static_cast<std::size_t>(oy) * gx + ox])
                    if (b > a && std::hypot(f.x[a] - f.x[b], f.y[a] - f.y[b]) < 1.5 * d)
                        parent[root(parent, a)] = root(parent, b);
    }
    s.fluid_pieces = 0;
    for (std::size_t a = 0; a < nf; ++a) s.fluid_pieces += root(parent, a) == a;

    const WallLobes lobes = wallLobes(world, r0);
    s.necks = lobes.necks;
    s.empty_lobes = lobes.empty_lobes;
    s.min_lobe_particles = lobes.min_lobe_particles;
    return s;
}

}  // namespace cellsim
