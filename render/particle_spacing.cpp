#include "render/particle_spacing.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace cellsim::render {

double particleSpacing_m(const Snapshot& s) {
    if (s.particle_spacing_m > 0.0) return s.particle_spacing_m;
    if (s.smoothing_length_m > 0.0) return s.smoothing_length_m / 1.2;

    const std::size_t n = std::min(s.fluid_x_m.size(), s.fluid_y_m.size());
    if (n >= 2) {
        const std::size_t samples = std::min<std::size_t>(n, 256);
        const std::size_t stride = n / samples;
        std::vector<double> nearest;
        nearest.reserve(samples);
        for (std::size_t k = 0; k < samples; ++k) {
            const std::size_t i = k * stride;
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t j = 0; j < n; ++j) {
                if (j == i) continue;
                const double d = std::hypot(s.fluid_x_m[j] - s.fluid_x_m[i], s.fluid_y_m[j] - s.fluid_y_m[i]);
                if (d > 0.0) best = std::min(best, d);  // coincident particles say nothing about spacing
            }
            if (std::isfinite(best)) nearest.push_back(best);
        }
        if (!nearest.empty()) {
            std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
            return nearest[nearest.size() / 2];
        }
    }

    const std::size_t beads = std::min(s.wall_x_m.size(), s.wall_y_m.size());
    if (beads >= 2) {
        double total = 0.0;
        for (std::size_t k = 0; k < beads; ++k) {
            const std::size_t next = s.wallNext(k) % beads;
            total += std::hypot(s.wall_x_m[next] - s.wall_x_m[k], s.wall_y_m[next] - s.wall_y_m[k]);
        }
        if (total > 0.0) return total / static_cast<double>(beads);
    }
    return 1e-6;
}

}  // namespace cellsim::render
