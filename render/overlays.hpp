#pragma once
// Annotations drawn over the scene: header text, colour bar with unit, scale bar.
#include "engine/snapshot.hpp"
#include "render/colour_scale.hpp"
#include "render/draw_list.hpp"
#include "render/view_transform.hpp"

namespace cellsim::render {

// Title line (panel label, scene name) and readouts (time in µs, turgor in kPa, X/X₀) in the
// header strip; an "unhealthy" warning at the bottom right of the plot area.  (header_text.cpp)
void appendHeaderText(const Snapshot& snapshot, const RenderOptions& options, const FrameLayout& layout,
                      FontCache& fonts, DrawLayer& out);

// Vertical bar in the right-hand column: quantity and unit on top, ticks at round values. (colour_bar.cpp)
void appendColourBar(const RenderOptions& options, const FrameLayout& layout, const ColourScale& scale,
                     FontCache& fonts, DrawLayer& out);

// A bar of a round length in µm at the bottom left of the plot area, labelled. (scale_bar.cpp)
void appendScaleBar(const RenderOptions& options, const FrameLayout& layout, const ViewTransform& view,
                    FontCache& fonts, DrawLayer& out);

}  // namespace cellsim::render
