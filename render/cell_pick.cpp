#include "render/cell_pick.hpp"

#include <algorithm>

namespace cellsim::render {

std::optional<std::size_t> cellAt(const Snapshot& s, double x_m, double y_m) {
    const std::size_t beads = std::min(s.wall_x_m.size(), s.wall_y_m.size());
    for (std::size_t r = 0; r < s.wallRings(); ++r) {
        const std::size_t begin = std::min(s.wallRingBegin(r), beads), end = std::min(s.wallRingEnd(r), beads);
        if (end - begin < 3) continue;
        bool inside = false;
        for (std::size_t k = begin, j = end - 1; k < end; j = k++) {
            const double xk = s.wall_x_m[k], yk = s.wall_y_m[k], xj = s.wall_x_m[j], yj = s.wall_y_m[j];
            // Crossing of the horizontal ray to +x by edge j-k (half-open in y, so a vertex counts once).
            if ((yk > y_m) != (yj > y_m) && x_m < xk + (y_m - yk) * (xj - xk) / (yj - yk)) inside = !inside;
        }
        if (inside) return r;
    }
    return std::nullopt;
}

}  // namespace cellsim::render
