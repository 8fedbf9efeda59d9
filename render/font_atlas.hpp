#pragma once
// Glyph atlases rasterised with stb_truetype from the DejaVu fonts embedded in the binary,
// and text layout in image pixels. CPU only: the GL side uploads coverage() as a texture.
#include <cstdint>
#include <map>
#include <memory>
#include <string_view>
#include <utility>
#include <vector>

namespace cellsim::render {

enum class FontFace { Regular, Bold };

// True when the atlases hold this codepoint (anything else is drawn as '?').
bool atlasHasCodepoint(int codepoint);

// A glyph's screen rectangle (image pixels, y down) and its atlas texture coordinates.
struct GlyphQuad {
    float x0, y0, x1, y1;
    float u0, v0, u1, v1;
};

// One face at one pixel size: printable ASCII plus the few symbols the labels need
// (µ ² ³ ° · × − ₀-₉ and a few Greek letters); anything else is drawn as '?'.
class FontAtlas {
public:
    FontAtlas(FontFace face, int pixel_height);
    ~FontAtlas();
    FontAtlas(const FontAtlas&) = delete;
    FontAtlas& operator=(const FontAtlas&) = delete;

    int pixelHeight() const { return pixel_height_; }
    float ascent_px() const { return ascent_px_; }     // baseline to top of tallest glyphs
    float descent_px() const { return descent_px_; }   // baseline to bottom (positive)
    float capHeight_px() const { return cap_height_px_; }

    // Advance width of a UTF-8 string [px], kerning included.
    float measure_px(std::string_view utf8) const;
    // Appends one quad per visible glyph, the pen starting at (x, baseline_y); returns the pen's x.
    float layout(std::string_view utf8, float x_px, float baseline_y_px, std::vector<GlyphQuad>& out) const;

    int atlasWidth() const { return atlas_width_; }
    int atlasHeight() const { return atlas_height_; }
    const std::vector<std::uint8_t>& coverage() const { return coverage_; }  // one byte per texel, rows top-down

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    int pixel_height_ = 0;
    float ascent_px_ = 0.0f, descent_px_ = 0.0f, cap_height_px_ = 0.0f;
    int atlas_width_ = 0, atlas_height_ = 0;
    std::vector<std::uint8_t> coverage_;
};

// Atlases by (face, pixel size), built on first use and kept: sizes follow the image height,
// so a program uses a handful. References stay valid for the cache's lifetime.
class FontCache {
public:
    const FontAtlas& get(FontFace face, int pixel_height);

private:
    std::map<std::pair<FontFace, int>, std::unique_ptr<FontAtlas>> atlases_;
};

}  // namespace cellsim::render
