#pragma once
// Placing rendered panels next to each other (the paper's figure 3).
#include "render/colour.hpp"
#include "render/image.hpp"

namespace cellsim::render {

// left | gap | right, top-aligned; output width = left + gap + right, height = the taller one;
// the gap and any space under the shorter panel are filled with `fill`.
// Labels such as "(a)" belong in the panels (RenderOptions::panel_label), where the layout
// keeps them clear of the title; renderSideBySide() does both.
RgbaImage composeSideBySide(const RgbaImage& left, const RgbaImage& right, int gap_px, Rgb8 fill);

}  // namespace cellsim::render
