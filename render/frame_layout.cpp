#include "render/frame_layout.hpp"

#include <algorithm>
#include <cmath>

namespace cellsim::render {

FrameLayout computeFrameLayout(const RenderOptions& options) {
    const float width = static_cast<float>(options.width_px);
    const float height = static_cast<float>(options.height_px);

    FrameLayout layout;
    // 1/30 of the height reads from the back of a classroom (about 34 px at 1024 px); the width
    // bound keeps very wide-and-low windows from overflowing the header line.
    const float scale = std::clamp(options.text_scale, 0.25f, 4.0f);
    layout.font_px = std::max(10, static_cast<int>(std::lround(scale * std::min(height, width) / 30.0f)));
    // The colour-bar column (5.4 font sizes) may take at most a third of the width, however large the text.
    layout.font_px = std::min(layout.font_px, std::max(10, static_cast<int>(width / (3.0f * 5.4f))));
    layout.title_font_px = static_cast<int>(std::lround(layout.font_px * 1.1f));
    layout.small_font_px = std::max(9, static_cast<int>(std::lround(layout.font_px * 0.85f)));
    layout.margin_px = std::round(layout.font_px * 0.5f);

    // Header: a title line and a readout line.
    const float header_height =
        options.show_labels ? std::round(layout.margin_px + 1.3f * layout.title_font_px +
                                         1.3f * layout.font_px + 0.5f * layout.margin_px)
                            : 0.0f;
    // Colour-bar column: bar, tick marks and labels of up to about six characters.
    const float column_width = options.show_colour_bar ? std::round(5.4f * layout.font_px) : 0.0f;

    layout.header = {0.0f, 0.0f, width, header_height};
    layout.colour_bar = {width - column_width, header_height, column_width, height - header_height};
    layout.plot = {0.0f, header_height, width - column_width, height - header_height};
    return layout;
}

}  // namespace cellsim::render
