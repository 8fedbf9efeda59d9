#include "render/font_atlas.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "embedded_resources.hpp"
#include <stb/stb_truetype.h>  // implementation: libstb (pkg-config stb)

namespace cellsim::render {
namespace {

// Codepoints in the atlas, sorted (looked up by binary search).
std::vector<int> atlasCodepoints() {
    std::vector<int> codepoints;
    for (int c = 32; c <= 126; ++c) codepoints.push_back(c);
    const int extras[] = {0x00B0, 0x00B2, 0x00B3, 0x00B5, 0x00B7, 0x00D7, 0x0394, 0x03A0, 0x03A8,
                          0x03BC, 0x03C1, 0x2013, 0x2014, 0x2026, 0x2212};
    codepoints.insert(codepoints.end(), std::begin(extras), std::end(extras));
    for (int c = 0x2080; c <= 0x2089; ++c) codepoints.push_back(c);  // subscript digits
    std::sort(codepoints.begin(), codepoints.end());
    return codepoints;
}

// Decodes the next UTF-8 codepoint at text[i] and advances i; malformed bytes give U+FFFD.
int nextCodepoint(std::string_view text, std::size_t& i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = byte(i);
    int length = lead < 0x80 ? 1 : (lead >> 5) == 0x6 ? 2 : (lead >> 4) == 0xE ? 3 : (lead >> 3) == 0x1E ? 4 : 0;
    if (length == 0 || i + length > text.size()) {
        ++i;
        return 0xFFFD;
    }
    int codepoint = length == 1 ? lead : lead & (0x7F >> length);
    for (int k = 1; k < length; ++k) {
        const unsigned char continuation = byte(i + k);
        if ((continuation >> 6) != 0x2) {
            ++i;
            return 0xFFFD;
        }
        codepoint = (codepoint << 6) | (continuation & 0x3F);
    }
    i += length;
    return codepoint;
}

std::string_view fontData(FontFace face) {
    return face == FontFace::Bold ? embedded::DejaVuSans_Bold_ttf : embedded::DejaVuSans_ttf;
}

}  // namespace

bool atlasHasCodepoint(int codepoint) {
    static const std::vector<int> codepoints = atlasCodepoints();
    return std::binary_search(codepoints.begin(), codepoints.end(), codepoint);
}

struct FontAtlas::Impl {
    stbtt_fontinfo info{};
    float scale = 1.0f;
    std::vector<int> codepoints;
    std::vector<stbtt_packedchar> packed;
    int fallback_index = 0;

    int indexOf(int codepoint) const {
        const auto it = std::lower_bound(codepoints.begin(), codepoints.end(), codepoint);
        if (it == codepoints.end() || *it != codepoint) return fallback_index;
        return static_cast<int>(it - codepoints.begin());
    }
};

FontAtlas::FontAtlas(FontFace face, int pixel_height) : impl_(std::make_unique<Impl>()), pixel_height_(pixel_height) {
    if (pixel_height < 4 || pixel_height > 1024) {
        throw std::invalid_argument("FontAtlas: pixel height " + std::to_string(pixel_height) + " out of range");
    }
    const auto* data = reinterpret_cast<const unsigned char*>(fontData(face).data());
    if (!stbtt_InitFont(&impl_->info, data, stbtt_GetFontOffsetForIndex(data, 0))) {
        throw std::runtime_error("FontAtlas: the embedded font does not parse");
    }
    impl_->scale = stbtt_ScaleForPixelHeight(&impl_->info, static_cast<float>(pixel_height));
    int ascent = 0, descent = 0, line_gap = 0;
    stbtt_GetFontVMetrics(&impl_->info, &ascent, &descent, &line_gap);
    ascent_px_ = ascent * impl_->scale;
    descent_px_ = -descent * impl_->scale;
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    stbtt_GetCodepointBox(&impl_->info, 'H', &x0, &y0, &x1, &y1);
    cap_height_px_ = y1 * impl_->scale;

    impl_->codepoints = atlasCodepoints();
    impl_->fallback_index = impl_->indexOf('?');
    impl_->packed.resize(impl_->codepoints.size());

    // Start from a square that holds the glyphs at ~60 % packing efficiency; grow until they fit.
    const double glyph_area = 0.7 * pixel_height * 1.2 * pixel_height;
    int side = 64;
    while (static_cast<double>(side) * side < 1.6 * glyph_area * impl_->codepoints.size()) side *= 2;
    for (;; side *= 2) {
        coverage_.assign(static_cast<std::size_t>(side) * side, 0);
        stbtt_pack_context pack{};
        if (!stbtt_PackBegin(&pack, coverage_.data(), side, side, 0, 1, nullptr)) {
            throw std::runtime_error("FontAtlas: stbtt_PackBegin failed");
        }
        stbtt_pack_range range{};
        range.font_size = static_cast<float>(pixel_height);
        range.array_of_unicode_codepoints = impl_->codepoints.data();
        range.num_chars = static_cast<int>(impl_->codepoints.size());
        range.chardata_for_range = impl_->packed.data();
        const int ok = stbtt_PackFontRanges(&pack, data, 0, &range, 1);
        stbtt_PackEnd(&pack);
        if (ok) break;
        if (side >= 8192) throw std::runtime_error("FontAtlas: glyphs do not fit an 8192 atlas");
    }
    atlas_width_ = side;
    atlas_height_ = side;
}

FontAtlas::~FontAtlas() = default;

float FontAtlas::measure_px(std::string_view utf8) const {
    std::vector<GlyphQuad> ignored;
    return layout(utf8, 0.0f, 0.0f, ignored);
}

float FontAtlas::layout(std::string_view utf8, float x_px, float baseline_y_px, std::vector<GlyphQuad>& out) const {
    float x = x_px, y = baseline_y_px;
    int previous = 0;
    for (std::size_t i = 0; i < utf8.size();) {
        const int codepoint = nextCodepoint(utf8, i);
        const int index = impl_->indexOf(codepoint);
        const int drawn = impl_->codepoints[index];
        if (previous != 0) x += impl_->scale * stbtt_GetCodepointKernAdvance(&impl_->info, previous, drawn);
        stbtt_aligned_quad q{};
        // align_to_integer = 1: quads on whole pixels, so texels map 1:1 to pixels (crisp text).
        stbtt_GetPackedQuad(impl_->packed.data(), atlas_width_, atlas_height_, index, &x, &y, &q, 1);
        if (drawn != ' ') out.push_back({q.x0, q.y0, q.x1, q.y1, q.s0, q.t0, q.s1, q.t1});
        previous = drawn;
    }
    return x;
}

const FontAtlas& FontCache::get(FontFace face, int pixel_height) {
    auto& slot = atlases_[{face, pixel_height}];
    if (!slot) slot = std::make_unique<FontAtlas>(face, pixel_height);
    return *slot;
}

}  // namespace cellsim::render
