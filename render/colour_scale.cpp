#include "render/colour_scale.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace cellsim::render {

double colourCentre(const Snapshot& snapshot, Field field) {
    return field == Field::Pressure && !snapshot.fluid_pressure_Pa.empty() ? snapshot.turgor_Pa : NAN;
}

ColourScale resolveColourScale(const std::vector<double>& values_si, const RenderOptions& options, double centre_si) {
    ColourScale scale;
    scale.map = options.colour_map;
    double lo = options.range.min, hi = options.range.max;
    if (options.range.automatic) {
        // The 2nd to 98th percentile of the finite values: the thin layer next to the wall carries the contact
        // load and sits far above the interior (MODEL §0.4 P1), and a min-max range would wash the interior
        // out to one colour. The few particles outside the range take the end colours.
        std::vector<double> finite;
        finite.reserve(values_si.size());
        for (double v : values_si)
            if (std::isfinite(v)) finite.push_back(v);  // a blown-up particle must not wash out the others
        std::sort(finite.begin(), finite.end());
        lo = hi = 0.0;
        if (!finite.empty()) {
            const double last = static_cast<double>(finite.size() - 1);
            lo = finite[static_cast<std::size_t>(std::floor(0.02 * last))];
            hi = finite[static_cast<std::size_t>(std::ceil(0.98 * last))];
        }
        if (std::isfinite(centre_si) && !finite.empty() && options.colour_map != ColourMapKind::BlueWhiteRed) {
            // Twice the 75th percentile of the deviation: about 2.3 standard deviations of a normal interior.
            std::vector<double> deviation;
            deviation.reserve(finite.size());
            for (double v : finite) deviation.push_back(std::abs(v - centre_si));
            const std::size_t q = static_cast<std::size_t>(std::ceil(0.75 * static_cast<double>(deviation.size() - 1)));
            std::nth_element(deviation.begin(), deviation.begin() + static_cast<std::ptrdiff_t>(q), deviation.end());
            const double span = 2.0 * deviation[q];
            lo = centre_si - span;
            hi = centre_si + span;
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
