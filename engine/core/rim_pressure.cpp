#include "engine/core/rim_pressure.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/core/turgor.hpp"

namespace cellsim {
namespace {

double distanceToSegment(double px, double py, double ax, double ay, double bx, double by) {
    const double dx = bx - ax, dy = by - ay;
    const double len2 = dx * dx + dy * dy;
    const double t = len2 > 0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / len2, 0.0, 1.0) : 0.0;
    return std::hypot(px - (ax + t * dx), py - (ay + t * dy));
}

PressureGroup summarise(const std::vector<double>& p) {
    PressureGroup g;
    g.count = static_cast<int>(p.size());
    if (p.empty()) return g;
    double sum = 0;
    for (double v : p) sum += v;
    g.mean_Pa = sum / static_cast<double>(p.size());
    double ss = 0;
    for (double v : p) ss += (v - g.mean_Pa) * (v - g.mean_Pa);
    g.sd_Pa = p.size() > 1 ? std::sqrt(ss / static_cast<double>(p.size() - 1)) : 0.0;
    g.min_Pa = *std::min_element(p.begin(), p.end());
    g.max_Pa = *std::max_element(p.begin(), p.end());
    return g;
}

}  // namespace

RimPressure measureRimPressure(const World& world) {
    RimPressure r;
    const auto& f = world.fluid;
    const auto& w = world.wall;
    r.smoothing_length_m = world.smoothing_length_m;
    r.turgor_Pa = interiorTurgor(world);
    std::vector<double> rim, interior;
    for (std::size_t a = 0; a < f.size(); ++a) {
        double d = INFINITY;
        for (std::size_t k = 0; k < w.size(); ++k) {
            const std::size_t k1 = w.next(k);
            d = std::min(d, distanceToSegment(f.x[a], f.y[a], w.x[k], w.y[k], w.x[k1], w.y[k1]));
        }
        (d < r.smoothing_length_m ? rim : interior).push_back(f.pressure[a]);
    }
    r.rim = summarise(rim);
    r.interior = summarise(interior);
    return r;
}

}  // namespace cellsim
