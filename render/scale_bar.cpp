#include "render/overlays.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/nice_numbers.hpp"

namespace cellsim::render {

void appendScaleBar(const RenderOptions& options, const FrameLayout& layout, const ViewTransform& view,
                    FontCache& fonts, DrawLayer& out) {
    if (!options.show_scale_bar) return;
    // A round length no longer than 30 % of the plot width: long enough to judge sizes by eye.
    const double length_m = niceLengthAtMost(0.3 * layout.plot.width / view.pixels_per_m);
    if (!(length_m > 0.0)) return;
    const float length_px = static_cast<float>(length_m * view.pixels_per_m);
    const float m = layout.margin_px;
    const float thickness = std::max(4.0f, std::round(0.3f * layout.font_px));
    const PixelRect bar{std::round(layout.plot.x + 1.5f * m), std::round(layout.plot.bottom() - 1.5f * m - thickness),
                        std::round(length_px), thickness};
    const Rgba ink = withAlpha(options.style.text);
    appendRect(out, bar, ink);

    char label[64];
    if (length_m >= 1e-6) {
        std::snprintf(label, sizeof label, "%g µm", length_m * 1e6);
    } else {
        std::snprintf(label, sizeof label, "%g nm", length_m * 1e9);
    }
    const FontAtlas& font = fonts.get(FontFace::Bold, layout.font_px);
    appendText(out, font, label, bar.x + 0.5f * bar.width, bar.y - 0.35f * layout.font_px, ink, TextAlign::Centre);
}

}  // namespace cellsim::render
