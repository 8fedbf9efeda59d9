#include "render/overlays.hpp"

#include <cstdio>
#include <string>

namespace cellsim::render {
namespace {

std::string formatTime(double time_s) {
    const double time_us = time_s * 1e6;
    const int decimals = time_us < 10.0 ? 2 : (time_us < 1000.0 ? 1 : 0);
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "t = %.*f µs", decimals, time_us);
    return buffer;
}

// Drops characters from the end (adding "…") until text fits max_width_px.
std::string fitted(const FontAtlas& font, std::string text, float max_width_px) {
    if (font.measure_px(text) <= max_width_px) return text;
    while (!text.empty()) {
        // One whole UTF-8 character: its continuation bytes (10xxxxxx), then its lead byte.
        while (!text.empty() && (static_cast<unsigned char>(text.back()) & 0xC0) == 0x80) text.pop_back();
        if (!text.empty()) text.pop_back();
        if (font.measure_px(text + "…") <= max_width_px) return text + "…";
    }
    return text;
}

}  // namespace

void appendHeaderText(const Snapshot& s, const RenderOptions& options, const FrameLayout& layout,
                      FontCache& fonts, DrawLayer& out) {
    const Rgba ink = withAlpha(options.style.text);
    const float left = layout.margin_px;
    const float available = layout.header.width - 2.0f * layout.margin_px;

    if (options.show_labels) {
        const FontAtlas& title = fonts.get(FontFace::Bold, layout.title_font_px);
        const float title_baseline = layout.header.y + layout.margin_px + title.ascent_px();
        float x = left;
        if (!options.panel_label.empty()) {
            x = appendText(out, title, options.panel_label, x, title_baseline, ink);
            x += 0.6f * layout.title_font_px;
        }
        if (!s.scene_name.empty()) {
            appendText(out, title, fitted(title, s.scene_name, available - (x - left)), x, title_baseline, ink);
        }

        char turgor[64], moisture[64];
        std::snprintf(turgor, sizeof turgor, "turgor = %.1f kPa", s.turgor_Pa / 1e3);
        std::snprintf(moisture, sizeof moisture, "X/X₀ = %.3f", s.moisture_ratio);
        std::string readout = formatTime(s.time_s) + "     " + turgor + "     " + moisture;
        if (!s.bond_broken.empty()) {  // a tissue with lamella bonds: how many have torn
            std::size_t broken = 0;
            for (std::uint8_t b : s.bond_broken) broken += b ? 1 : 0;
            readout += "     bonds broken " + std::to_string(broken) + " of " + std::to_string(s.bond_broken.size());
        }
        // Narrow frames: fall back to the smaller size rather than run off the edge.
        const FontAtlas* body = &fonts.get(FontFace::Regular, layout.font_px);
        if (body->measure_px(readout) > available) body = &fonts.get(FontFace::Regular, layout.small_font_px);
        const float readout_baseline = title_baseline + title.descent_px() + 0.25f * layout.font_px + body->ascent_px();
        appendText(out, *body, readout, left, readout_baseline, ink);
    }

    if (!s.healthy) {
        const FontAtlas& font = fonts.get(FontFace::Bold, layout.small_font_px);
        const std::string message = s.health_message.empty() ? "unhealthy" : "unhealthy: " + s.health_message;
        appendText(out, font, fitted(font, message, layout.plot.width - 2.0f * layout.margin_px),
                   layout.plot.right() - layout.margin_px, layout.plot.bottom() - layout.margin_px - font.descent_px(),
                   withAlpha(options.style.warning), TextAlign::Right);
    }
}

}  // namespace cellsim::render
