#include "render/draw_list.hpp"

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
