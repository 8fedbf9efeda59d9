#pragma once
// An 8-bit RGBA image in memory, rows top-down (row 0 is the top of the picture).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace cellsim::render {

struct RgbaImage {
    int width_px = 0;
    int height_px = 0;
    std::vector<std::uint8_t> rgba;  // width_px * height_px * 4 bytes

    const std::uint8_t* pixel(int x, int y) const {
        return rgba.data() + (static_cast<std::size_t>(y) * width_px + x) * 4;
    }
    std::uint8_t* pixel(int x, int y) { return rgba.data() + (static_cast<std::size_t>(y) * width_px + x) * 4; }
};

}  // namespace cellsim::render
