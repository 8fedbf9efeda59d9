#include "render/scene_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "render/particle_spacing.hpp"
#include "render/loading_tools.hpp"
#include "render/wall_band.hpp"

namespace cellsim::render {

float highlightRingWidth_px(const FrameLayout& layout) { return std::max(3.0f, 0.14f * layout.font_px); }

void appendScene(const Snapshot& s, const RenderOptions& options, const FrameLayout& layout,
                 const ViewTransform& view, const ColourScale& scale, const std::vector<double>& values_si,
                 DrawList& out) {
    const float width = static_cast<float>(options.width_px), height = static_cast<float>(options.height_px);
    const float ring_px = highlightRingWidth_px(layout);

    // Fluid: discs of radius half the particle spacing, so neighbours just touch.
    const float disc_radius_px = static_cast<float>(0.5 * particleSpacing_m(s) * view.pixels_per_m);
    const std::size_t fluid_count = std::min(s.fluid_x_m.size(), s.fluid_y_m.size());
    out.fluid.discs.reserve(fluid_count);
    for (std::size_t i = 0; i < fluid_count; ++i) {
        const PixelPoint p = view.toPixel(s.fluid_x_m[i], s.fluid_y_m[i]);
        const float x = static_cast<float>(p.x_px), y = static_cast<float>(p.y_px);
        const float reach = disc_radius_px + 1.0f;
        if (x < -reach || y < -reach || x > width + reach || y > height + reach) continue;  // off screen
        const double value = i < values_si.size() ? values_si[i] : 0.0;
        out.fluid.discs.push_back({x, y, disc_radius_px, 0.0f, withAlpha(scale.colourOf(value))});
    }

    // Wall: a band of the real wall thickness.
    const std::size_t bead_count = std::min(s.wall_x_m.size(), s.wall_y_m.size());
    std::vector<PixelPoint> beads_px(bead_count);
    for (std::size_t k = 0; k < bead_count; ++k) beads_px[k] = view.toPixel(s.wall_x_m[k], s.wall_y_m[k]);
    const float band_px = static_cast<float>(s.wall_thickness_m * view.pixels_per_m);
    for (std::size_t r = 0; r < s.wallRings(); ++r) {  // each ring of a tissue closed on itself
        const auto b = beads_px.begin() + static_cast<std::ptrdiff_t>(std::min(s.wallRingBegin(r), bead_count));
        const auto e = beads_px.begin() + static_cast<std::ptrdiff_t>(std::min(s.wallRingEnd(r), bead_count));
        appendWallBand(std::vector<PixelPoint>(b, e), band_px, withAlpha(options.style.wall), out.wall);
    }
    appendLoadingTools(s, view, out.wall);  // plates or probe pressing the cell, when a scene has them

    // Broken lamella bonds: a warning-coloured bar from one bead to the other, across the torn gap. Intact bonds
    // span the lamella, thinner than a pixel at classroom scales, and are left out.
    const float bond_px = std::max(2.0f, 0.35f * band_px);
    const Rgba torn = withAlpha(options.style.warning);
    for (std::size_t q = 0; q < std::min({s.bond_bead_a.size(), s.bond_bead_b.size(), s.bond_broken.size()}); ++q) {
        if (!s.bond_broken[q] || s.bond_bead_a[q] >= bead_count || s.bond_bead_b[q] >= bead_count) continue;
        const PixelPoint a = beads_px[s.bond_bead_a[q]], b = beads_px[s.bond_bead_b[q]];
        const float ax = static_cast<float>(a.x_px), ay = static_cast<float>(a.y_px);
        const float bx = static_cast<float>(b.x_px), by = static_cast<float>(b.y_px);
        appendSegment(out.wall, a, b, 0.5f * bond_px, torn, false);
        out.wall.discs.push_back({ax, ay, 0.5f * bond_px + 1.0f, 0.0f, torn});  // the torn ends, seen even when
        out.wall.discs.push_back({bx, by, 0.5f * bond_px + 1.0f, 0.0f, torn});  // the two beads still touch
    }

    if (options.show_beads) {
        const float bead_radius_px = std::max(1.5f, 0.22f * band_px);
        for (const PixelPoint& p : beads_px) {
            out.wall.discs.push_back({static_cast<float>(p.x_px), static_cast<float>(p.y_px), bead_radius_px,
                                      0.0f, withAlpha(options.style.bead)});
        }
    }

    // Flagged particles: rings just outside the disc (fluid) or the band (wall), drawn last.
    const Rgba highlight = withAlpha(options.style.highlight);
    auto ring = [&](PixelPoint p, float inside_px) {
        const float inner = std::max(inside_px + 0.5f, 1.5f * ring_px);
        out.wall.discs.push_back({static_cast<float>(p.x_px), static_cast<float>(p.y_px), inner + ring_px, inner,
                                  highlight});
    };
    for (std::uint32_t i : s.flagged_fluid) {
        if (i < fluid_count) ring(view.toPixel(s.fluid_x_m[i], s.fluid_y_m[i]), disc_radius_px);
    }
    for (std::uint32_t k : s.flagged_wall) {
        if (k < bead_count) ring(beads_px[k], 0.5f * band_px);
    }
}

}  // namespace cellsim::render
