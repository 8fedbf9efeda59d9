#pragma once
// Colour value types shared by the renderer, its options and its tests.
#include <array>
#include <cmath>
#include <cstdint>

namespace cellsim::render {

// Display (sRGB-encoded) colour, channels in [0, 1]: what goes into the 8-bit framebuffer.
struct Rgb {
    float r = 0.0f, g = 0.0f, b = 0.0f;
};

// An exact 8-bit colour, for style colours: choosing them in bytes makes "background pixel ==
// style.background" an exact comparison, with no float-to-byte rounding in between.
struct Rgb8 {
    std::uint8_t r = 0, g = 0, b = 0;
    constexpr Rgb toFloat() const { return {r / 255.0f, g / 255.0f, b / 255.0f}; }
    friend constexpr bool operator==(Rgb8, Rgb8) = default;
};

// Rounds like GL's float -> unsigned normalised 8-bit conversion (nearest).
inline Rgb8 toRgb8(Rgb c) {
    auto byte = [](float v) {
        const float clamped = v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v);
        return static_cast<std::uint8_t>(std::lround(clamped * 255.0f));
    };
    return {byte(c.r), byte(c.g), byte(c.b)};
}

// Straight (non-premultiplied) colour with alpha, as sent to the shaders.
struct Rgba {
    float r = 0.0f, g = 0.0f, b = 0.0f, a = 1.0f;
};

inline Rgba withAlpha(Rgb c, float a = 1.0f) { return {c.r, c.g, c.b, a}; }
inline Rgba withAlpha(Rgb8 c, float a = 1.0f) { return withAlpha(c.toFloat(), a); }

}  // namespace cellsim::render
