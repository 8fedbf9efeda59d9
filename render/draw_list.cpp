#include "render/draw_list.hpp"

#include <cmath>

namespace cellsim::render {

void appendQuad(DrawLayer& layer, float x0, float y0, float x1, float y1, float x2, float y2, float x3,
                float y3, Rgba colour) {
    auto& t = layer.triangles;
    t.push_back({x0, y0, colour});
    t.push_back({x1, y1, colour});
    t.push_back({x2, y2, colour});
    t.push_back({x0, y0, colour});
    t.push_back({x2, y2, colour});
    t.push_back({x3, y3, colour});
}

void appendRect(DrawLayer& layer, const PixelRect& r, Rgba colour) {
    appendQuad(layer, r.x, r.y, r.right(), r.y, r.right(), r.bottom(), r.x, r.bottom(), colour);
}

void appendSegment(DrawLayer& layer, PixelPoint a, PixelPoint b, float half_width_px, Rgba colour,
                   bool smooth_ends) {
    const double dx = b.x_px - a.x_px, dy = b.y_px - a.y_px, length = std::hypot(dx, dy);
    if (!(length > 0.0) || !(half_width_px > 0.0f)) return;
    const double ux = dx / length, uy = dy / length, nx = -uy, ny = ux;  // along and across
    const double cx = 0.5 * (a.x_px + b.x_px), cy = 0.5 * (a.y_px + b.y_px);
    // One pixel beyond each smoothed edge leaves room for its fringe.
    const float half_length = static_cast<float>(0.5 * length);
    const float across = half_width_px + 1.0f, along = half_length + (smooth_ends ? 1.0f : 0.0f);
    const float half_along = smooth_ends ? half_length : kNoEdge_px;
    auto corner = [&](float s_along, float s_across) {
        const double o_along = s_along * along, o_across = s_across * across;
        return FlatVertex{static_cast<float>(cx + o_along * ux + o_across * nx),
                          static_cast<float>(cy + o_along * uy + o_across * ny),
                          colour,
                          s_across * across,
                          s_along * along,
                          half_width_px,
                          half_along};
    };
    const FlatVertex v0 = corner(-1, -1), v1 = corner(1, -1), v2 = corner(1, 1), v3 = corner(-1, 1);
    auto& t = layer.triangles;
    t.insert(t.end(), {v0, v1, v2, v0, v2, v3});
}

float appendText(DrawLayer& layer, const FontAtlas& atlas, std::string_view utf8, float x_px,
                 float baseline_y_px, Rgba colour, TextAlign align) {
    if (align != TextAlign::Left) {
        const float width = atlas.measure_px(utf8);
        x_px -= align == TextAlign::Centre ? 0.5f * width : width;
    }
    TextRun run;
    run.atlas = &atlas;
    run.colour = colour;
    const float end = atlas.layout(utf8, x_px, baseline_y_px, run.quads);
    layer.text.push_back(std::move(run));
    return end;
}

}  // namespace cellsim::render
