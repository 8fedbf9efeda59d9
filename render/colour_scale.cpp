#include "render/colour_scale.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace cellsim::render {

ColourScale resolveColourScale(const std::vector<double>& values_si, const RenderOptions& options) {
    ColourScale scale;
    scale.map = options.colour_map;
    double lo = options.range.min, hi = options.range.max;
    if (options.range.automatic) {
        lo = 0.0;
        hi = 0.0;
        bool any = false;
        for (double v : values_si) {
            if (!std::isfinite(v)) continue;  // a blown-up particle must not wash out the others
            lo = any ? std::min(lo, v) : v;
            hi = any ? std::max(hi, v) : v;
            any = true;
        }
        if (options.colour_map == ColourMapKind::BlueWhiteRed) {
            const double reach = std::max(std::abs(lo), std::abs(hi));
            lo = -reach;
            hi = reach;
        }
    }
    if (lo > hi) std::swap(lo, hi);
    if (!(hi - lo > 1e-12 * std::max(std::abs(lo), std::abs(hi)))) {
        const double mid = 0.5 * (lo + hi);
        const double widen = mid != 0.0 ? 0.01 * std::abs(mid) : 1.0;
        lo = mid - widen;
        hi = mid + widen;
    }
    scale.min_si = lo;
    scale.max_si = hi;
    return scale;
}

}  // namespace cellsim::render
