#include "render/wall_band.hpp"

#include <cstddef>

namespace cellsim::render {

void appendWallBand(const std::vector<PixelPoint>& beads_px, float thickness_px, Rgba colour,
                    DrawLayer& layer) {
    const std::size_t n = beads_px.size();
    if (n == 0 || !(thickness_px > 0.0f)) return;
    const double half = 0.5 * thickness_px;
    // Coincident beads give no segment: the join disc covers them. The segments' ends lie under the join discs,
    // so only their long edges are smoothed.
    if (n >= 2)
        for (std::size_t k = 0; k < n; ++k)
            appendSegment(layer, beads_px[k], beads_px[(k + 1) % n], static_cast<float>(half), colour, false);
    for (const PixelPoint& p : beads_px) {
        layer.discs.push_back({static_cast<float>(p.x_px), static_cast<float>(p.y_px),
                               static_cast<float>(half), 0.0f, colour});
    }
}

}  // namespace cellsim::render
