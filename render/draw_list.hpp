#pragma once
// What a frame draws, as plain data in image pixels (origin top-left, y down): built on the CPU
// from a Snapshot, then submitted to GL by GlPrimitiveRenderer. Keeping the geometry on the CPU
// makes it testable and lets one tiny set of shaders draw everything.
#include <string_view>
#include <vector>

#include "render/colour.hpp"
#include "render/font_atlas.hpp"
#include "render/frame_layout.hpp"
#include "render/view_transform.hpp"

namespace cellsim::render {

// Half extent of a triangle's edges that need no smoothing: far beyond any offset, so its coverage is 1.
inline constexpr float kNoEdge_px = 1e9f;

struct FlatVertex {           // triangle-list vertex
    float x_px, y_px;
    Rgba colour;
    // Shader anti-aliasing of a segment (appendSegment): this vertex's offset from the segment's middle across and
    // along it, and the segment's half width and half length [px]; coverage falls from 1 to 0 across the pixel
    // centred on each edge, as for the discs. Plain triangles keep the defaults (no edge to smooth).
    float across_px = 0.0f, along_px = 0.0f, half_across_px = kNoEdge_px, half_along_px = kNoEdge_px;
};

struct DiscInstance {         // an anti-aliased disc, or a ring when inner_radius_px > 0
    float x_px, y_px;
    float outer_radius_px, inner_radius_px;
    Rgba colour;
};

struct TextRun {              // glyph quads of one atlas in one colour
    const FontAtlas* atlas = nullptr;
    Rgba colour;
    std::vector<GlyphQuad> quads;
};

// Drawn in member order: triangles, then discs, then text.
struct DrawLayer {
    std::vector<FlatVertex> triangles;
    std::vector<DiscInstance> discs;
    std::vector<TextRun> text;
};

// Drawn in member order, over a background cleared to `background`.
struct DrawList {
    Rgb8 background;
    DrawLayer fluid;     // particle discs
    DrawLayer wall;      // wall band, joins, beads, highlight rings
    DrawLayer overlay;   // colour bar, scale bar, labels
};

void appendQuad(DrawLayer& layer, float x0, float y0, float x1, float y1, float x2, float y2, float x3,
                float y3, Rgba colour);  // corners in order around the quad
void appendRect(DrawLayer& layer, const PixelRect& rect, Rgba colour);
// A bar of half width half_width_px from a to b with anti-aliased long edges (and ends, if smooth_ends; a bar
// whose ends a join disc covers leaves them hard, so neighbouring bars leave no seam): no multisampling needed.
void appendSegment(DrawLayer& layer, PixelPoint a, PixelPoint b, float half_width_px, Rgba colour,
                   bool smooth_ends);

enum class TextAlign { Left, Centre, Right };
// Lays out utf8 with its baseline at baseline_y_px, x_px being its left/centre/right end;
// returns the pen's x after the text.
float appendText(DrawLayer& layer, const FontAtlas& atlas, std::string_view utf8, float x_px,
                 float baseline_y_px, Rgba colour, TextAlign align = TextAlign::Left);

}  // namespace cellsim::render
