// Figure 3: two snapshots side by side, same scale, each labelled.
#include <doctest/doctest.h>

#include <cmath>
#include <set>

#include "render/frame_layout.hpp"
#include "render/headless_renderer.hpp"
#include "render/image_compose.hpp"
#include "render/side_by_side.hpp"
#include "render/view_transform.hpp"
#include "test_snapshots.hpp"

using namespace cellsim;
using namespace cellsim::render;
using namespace cellsim::render::test;

namespace {

std::size_t distinctColours(const RgbaImage& image, int x0, int x1) {
    std::set<std::uint32_t> colours;
    for (int y = 0; y < image.height_px; ++y) {
        for (int x = x0; x < x1; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
        }
    }
    return colours.size();
}

RgbaImage solid(int w, int h, Rgb8 c) {
    RgbaImage image{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4)};
    for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
        image.rgba[i] = c.r, image.rgba[i + 1] = c.g, image.rgba[i + 2] = c.b, image.rgba[i + 3] = 255;
    }
    return image;
}

}  // namespace

TEST_CASE("composeSideBySide places left | gap | right, top-aligned") {
    const RgbaImage left = solid(30, 20, {255, 0, 0}), right = solid(40, 10, {0, 0, 255});
    const RgbaImage out = composeSideBySide(left, right, 5, {9, 9, 9});
    REQUIRE(out.width_px == 75);
    REQUIRE(out.height_px == 20);
    REQUIRE(out.rgba.size() == 75u * 20u * 4u);
    CHECK(pixelAt(out, 0, 0) == Rgb8{255, 0, 0});
    CHECK(pixelAt(out, 29, 19) == Rgb8{255, 0, 0});
    CHECK(pixelAt(out, 32, 5) == Rgb8{9, 9, 9});     // gap
    CHECK(pixelAt(out, 35, 0) == Rgb8{0, 0, 255});
    CHECK(pixelAt(out, 74, 9) == Rgb8{0, 0, 255});
    CHECK(pixelAt(out, 74, 10) == Rgb8{9, 9, 9});    // under the shorter panel
    CHECK_THROWS_AS(composeSideBySide(RgbaImage{}, right, 5, {}), std::invalid_argument);
}

TEST_CASE("renderSideBySide: output size, both halves drawn, and the same scale in both panels") {
    // A fresh cell (75 µm) and a dried, shrunken one (50 µm), off-centre to show each panel is
    // centred on its own wall.
    Snapshot fresh = ringSnapshot(75e-6, 100);
    Snapshot dried = ringSnapshot(50e-6, 100, 10e-6, -5e-6);
    addParticle(fresh, 0.0, 0.0, 4e5);
    addParticle(dried, 10e-6, -5e-6, 1e5);
    fresh.scene_name = "fresh";
    dried.scene_name = "dried";
    RenderOptions options;
    options.width_px = 800;
    options.height_px = 800;
    HeadlessRenderer renderer;
    const RgbaImage figure = renderSideBySide(renderer, fresh, dried, options, "(a)", "(b)");

    const int gap = sideBySideGap_px(options);
    REQUIRE(figure.width_px == 2 * 800 + gap);
    REQUIRE(figure.height_px == 800);
    // Each half holds a scene (wall, particles, text, colour bar): hundreds of distinct colours;
    // a blank or uniform half has one or two.
    CHECK(distinctColours(figure, 0, 800) > 50);
    CHECK(distinctColours(figure, 800 + gap, figure.width_px) > 50);
    CHECK(distinctColours(figure, 800, 800 + gap) == 1);  // the gap is uniform

    // Same scale: measure each wall's pixel radius along the row through its centre. With one
    // shared half_extent the radii keep the cells' 75 : 50 ratio. Tolerance 2 px on the ratio's
    // numerator (each crossing is exact to ~1 px, see the wall-band test); with per-panel auto
    // extents both would be ~the same size and the ratio ~1.0, far outside.
    const RenderOptions shared = sharedPanelOptions(fresh, dried, options);
    const FrameLayout layout = computeFrameLayout(shared);
    const Rgb8 bg = options.style.background, wall = options.style.wall;
    auto measuredRadius = [&](const Snapshot& s, int x_offset) {
        const ViewTransform view = computeViewTransform(s, shared);
        const PixelPoint c = view.toPixel(wallCentroid(s).x_m, wallCentroid(s).y_m);
        const int right_edge = x_offset + static_cast<int>(layout.plot.right()) - 1;
        const BandCrossing b = crossBandAlongRow(figure, static_cast<int>(c.y_px), right_edge,
                                                 x_offset + static_cast<int>(c.x_px), bg, wall);
        return b.centre_px - (x_offset + c.x_px);
    };
    const double r_fresh = measuredRadius(fresh, 0), r_dried = measuredRadius(dried, 800 + gap);
    CHECK(r_fresh > 100.0);
    CHECK(std::abs(r_fresh - 1.5 * r_dried) <= 2.0);
    CHECK(computeViewTransform(fresh, shared).pixels_per_m == computeViewTransform(dried, shared).pixels_per_m);
}

TEST_CASE("sharedPanelOptions: one colour range covering both snapshots") {
    // Each panel's own range, centred on its turgor: (a) 150 kPa -+ 2 x 50 kPa = 50 ... 250 kPa; (b) one
    // particle at its turgor, 500 kPa, widened by 1 % to 495 ... 505 kPa. The shared range is their union.
    Snapshot a = ringSnapshot(), b = ringSnapshot();
    a.turgor_Pa = 1.5e5;
    b.turgor_Pa = 5e5;
    addParticle(a, 0.0, 0.0, 1e5);
    addParticle(a, 1e-5, 0.0, 2e5);
    addParticle(b, 0.0, 0.0, 5e5);
    const RenderOptions shared = sharedPanelOptions(a, b, RenderOptions{});
    CHECK_FALSE(shared.range.automatic);
    CHECK(shared.range.min == doctest::Approx(5e4));
    CHECK(shared.range.max == doctest::Approx(5.05e5));
    CHECK(shared.half_extent_m > 0.0);
}
