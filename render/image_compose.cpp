#include "render/image_compose.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace cellsim::render {
namespace {

void checkImage(const RgbaImage& image, const char* which) {
    if (image.width_px <= 0 || image.height_px <= 0 ||
        image.rgba.size() != static_cast<std::size_t>(image.width_px) * image.height_px * 4) {
        throw std::invalid_argument(std::string("composeSideBySide: ") + which + " image is malformed");
    }
}

void blit(const RgbaImage& source, RgbaImage& target, int x0) {
    const std::size_t row_bytes = static_cast<std::size_t>(source.width_px) * 4;
    for (int y = 0; y < source.height_px; ++y) {
        std::memcpy(target.pixel(x0, y), source.pixel(0, y), row_bytes);
    }
}

}  // namespace

RgbaImage composeSideBySide(const RgbaImage& left, const RgbaImage& right, int gap_px, Rgb8 fill) {
    checkImage(left, "left");
    checkImage(right, "right");
    gap_px = std::max(0, gap_px);
    RgbaImage out;
    out.width_px = left.width_px + gap_px + right.width_px;
    out.height_px = std::max(left.height_px, right.height_px);
    out.rgba.resize(static_cast<std::size_t>(out.width_px) * out.height_px * 4);
    for (std::size_t i = 0; i < out.rgba.size(); i += 4) {
        out.rgba[i] = fill.r;
        out.rgba[i + 1] = fill.g;
        out.rgba[i + 2] = fill.b;
        out.rgba[i + 3] = 255;
    }
    blit(left, out, 0);
    blit(right, out, left.width_px + gap_px);
    return out;
}

}  // namespace cellsim::render
