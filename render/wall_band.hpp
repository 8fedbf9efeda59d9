#pragma once
// The cell wall drawn as a band of its real thickness along the closed bead polygon.
#include <vector>

#include "render/draw_list.hpp"
#include "render/view_transform.hpp"

namespace cellsim::render {

// One rectangle per bond (bead k to k+1, the last to the first) plus a disc of the band's width
// at every bead: round joins, so the band has neither gaps at convex corners nor miter spikes at
// sharp folds of a drying, buckling wall, whatever the angle.
void appendWallBand(const std::vector<PixelPoint>& beads_px, float thickness_px, Rgba colour,
                    DrawLayer& layer);

}  // namespace cellsim::render
