#include "render/overlays.hpp"

#include <algorithm>
#include <cmath>

#include "render/field.hpp"
#include "render/nice_numbers.hpp"

namespace cellsim::render {

void appendColourBar(const RenderOptions& options, const FrameLayout& layout, const ColourScale& scale,
                     FontCache& fonts, DrawLayer& out) {
    if (!options.show_colour_bar) return;
    const PixelRect& column = layout.colour_bar;
    const Rgba ink = withAlpha(options.style.text);
    const FontAtlas& label_font = fonts.get(FontFace::Regular, layout.small_font_px);
    const float m = layout.margin_px;

    // Quantity and unit, two centred lines at the top of the column: "pressure" / "[kPa]".
    const FieldUnit unit = fieldUnit(options.field, std::max(std::abs(scale.min_si), std::abs(scale.max_si)));
    const float centre_x = column.x + 0.5f * column.width;
    float baseline = column.y + m + label_font.ascent_px();
    appendText(out, label_font, unit.quantity, centre_x, baseline, ink, TextAlign::Centre);
    baseline += 1.2f * layout.small_font_px;
    appendText(out, label_font, "[" + unit.unit + "]", centre_x, baseline, ink, TextAlign::Centre);

    // The bar, framed in ink so its ends read against the background.
    const float bar_width = std::round(0.8f * layout.font_px);
    const float frame = std::max(1.0f, std::round(0.06f * layout.font_px));
    const PixelRect bar{std::round(column.x + 0.7f * m), std::round(baseline + label_font.descent_px() + 1.2f * m),
                        bar_width, 0.0f};
    const float bar_bottom = std::round(column.bottom() - 2.0f * m);
    const PixelRect bar_rect{bar.x, bar.y, bar.width, std::max(1.0f, bar_bottom - bar.y)};
    appendRect(out, {bar_rect.x - frame, bar_rect.y - frame, bar_rect.width + 2 * frame, bar_rect.height + 2 * frame},
               ink);
    // Stacked bands with per-vertex colours: each band is exact at its edges and linear inside,
    // and 128 bands keep the linear pieces far below one 8-bit step of the colour map.
    const int bands = 128;
    for (int i = 0; i < bands; ++i) {
        const double t0 = static_cast<double>(i) / bands, t1 = static_cast<double>(i + 1) / bands;
        const float y0 = bar_rect.bottom() - static_cast<float>(t0) * bar_rect.height;  // y grows downwards
        const float y1 = bar_rect.bottom() - static_cast<float>(t1) * bar_rect.height;
        const Rgba c0 = withAlpha(colourMap(scale.map, t0)), c1 = withAlpha(colourMap(scale.map, t1));
        auto& t = out.triangles;
        t.push_back({bar_rect.x, y0, c0});
        t.push_back({bar_rect.right(), y0, c0});
        t.push_back({bar_rect.right(), y1, c1});
        t.push_back({bar_rect.x, y0, c0});
        t.push_back({bar_rect.right(), y1, c1});
        t.push_back({bar_rect.x, y1, c1});
    }

    // Ticks at round values of the shown unit.
    const double lo = scale.min_si / unit.si_per_unit, hi = scale.max_si / unit.si_per_unit;
    const int max_ticks = std::clamp(static_cast<int>(bar_rect.height / (2.2f * layout.small_font_px)), 2, 7);
    const std::vector<double> ticks = niceTicks(lo, hi, max_ticks);
    const double step = tickStep(ticks);
    const float tick_length = std::round(0.3f * layout.font_px);
    const float tick_thickness = std::max(2.0f, std::round(0.07f * layout.font_px));
    for (double tick : ticks) {
        const float y = bar_rect.bottom() - static_cast<float>((tick - lo) / (hi - lo)) * bar_rect.height;
        appendRect(out, {bar_rect.right(), y - 0.5f * tick_thickness, frame + tick_length, tick_thickness}, ink);
        appendText(out, label_font, formatTick(tick, step), bar_rect.right() + frame + tick_length + 0.25f * m,
                   std::round(y + 0.5f * label_font.capHeight_px()), ink);
    }
}

}  // namespace cellsim::render
