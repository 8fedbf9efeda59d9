#pragma once
// The simulated cell in the draw list: particle discs, wall band, beads, highlight rings.
#include <vector>

#include "engine/snapshot.hpp"
#include "render/colour_scale.hpp"
#include "render/draw_list.hpp"
#include "render/view_transform.hpp"

namespace cellsim::render {

// values_si: one field value per fluid particle (fieldValues()).
void appendScene(const Snapshot& snapshot, const RenderOptions& options, const FrameLayout& layout,
                 const ViewTransform& view, const ColourScale& scale, const std::vector<double>& values_si,
                 DrawList& out);

// Width of the highlight rings [px]: visible from the back of a room, grows with the image.
float highlightRingWidth_px(const FrameLayout& layout);

}  // namespace cellsim::render
