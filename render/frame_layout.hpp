#pragma once
// Where things go in a frame: header strip, plot area, colour-bar column, font sizes.
// Depends on the options only (never on the snapshot), so equal options give equal layouts,
// which is what makes two frames drawn with the same half_extent_m share one scale.
#include "render/render_options.hpp"

namespace cellsim::render {

// Image pixels, origin top-left, y down.
struct PixelRect {
    float x = 0.0f, y = 0.0f, width = 0.0f, height = 0.0f;
    float right() const { return x + width; }
    float bottom() const { return y + height; }
};

struct FrameLayout {
    int font_px = 0;        // body text height (ascent + descent), about 1/30 of the image height
    int title_font_px = 0;  // scene name and panel label (bold)
    int small_font_px = 0;  // colour-bar tick labels
    float margin_px = 0.0f;
    PixelRect header;       // zero height when !show_labels
    PixelRect plot;         // where the cell is drawn
    PixelRect colour_bar;   // right-hand column; zero width when !show_colour_bar
};

FrameLayout computeFrameLayout(const RenderOptions& options);

}  // namespace cellsim::render
