#include "render/wall_band.hpp"

#include <cmath>
#include <cstddef>

namespace cellsim::render {

void appendWallBand(const std::vector<PixelPoint>& beads_px, float thickness_px, Rgba colour,
                    DrawLayer& layer) {
    const std::size_t n = beads_px.size();
    if (n == 0 || !(thickness_px > 0.0f)) return;
    const double half = 0.5 * thickness_px;
    if (n >= 2) {
        for (std::size_t k = 0; k < n; ++k) {
            const PixelPoint& a = beads_px[k];
            const PixelPoint& b = beads_px[(k + 1) % n];
            const double dx = b.x_px - a.x_px, dy = b.y_px - a.y_px;
            const double length = std::hypot(dx, dy);
            if (!(length > 0.0)) continue;  // coincident beads: the join disc covers them
            const double nx = -dy / length * half, ny = dx / length * half;
            appendQuad(layer,
                       static_cast<float>(a.x_px + nx), static_cast<float>(a.y_px + ny),
                       static_cast<float>(b.x_px + nx), static_cast<float>(b.y_px + ny),
                       static_cast<float>(b.x_px - nx), static_cast<float>(b.y_px - ny),
                       static_cast<float>(a.x_px - nx), static_cast<float>(a.y_px - ny), colour);
        }
    }
    for (const PixelPoint& p : beads_px) {
        layer.discs.push_back({static_cast<float>(p.x_px), static_cast<float>(p.y_px),
                               static_cast<float>(half), 0.0f, colour});
    }
}

}  // namespace cellsim::render
