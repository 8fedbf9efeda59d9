// Headless renders of hand-made snapshots, checked against the renderer's own view transform
// (computeViewTransform), which the tests use to know where things must land.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "render/colour_map.hpp"
#include "render/colour_scale.hpp"
#include "render/frame_layout.hpp"
#include "render/headless_renderer.hpp"
#include "render/view_transform.hpp"
#include "test_snapshots.hpp"

using namespace cellsim;
using namespace cellsim::render;
using namespace cellsim::render::test;

namespace {

// One context per test process (ctest runs each TEST_CASE in its own process).
HeadlessRenderer& renderer() {
    static HeadlessRenderer instance;
    return instance;
}

RenderOptions squareOptions(int size = 1024) {
    RenderOptions options;
    options.width_px = size;
    options.height_px = size;
    return options;
}

// A folded wall: a thin triangle of three beads, 6 um thick, whose corner at bead 1 is only 9.5 degrees wide.
Snapshot foldedWall() {
    Snapshot s;
    s.wall_thickness_m = 6e-6;
    s.wall_x_m = {-60e-6, 60e-6, -60e-6};
    s.wall_y_m = {-10e-6, 0.0, 10e-6};
    return s;
}
RenderOptions foldedWallOptions() {
    RenderOptions options = squareOptions();
    options.auto_centre = false;
    options.half_extent_m = 80e-6;
    return options;
}

// Pixels of `colour` (tolerance 1: the exact byte colour, blended only at rims) within reach_px of a point.
int pixelsOfColourNear(const RgbaImage& image, PixelPoint p, double reach_px, Rgb8 colour) {
    int count = 0;
    for (int y = static_cast<int>(p.y_px - reach_px); y <= static_cast<int>(p.y_px + reach_px); ++y)
        for (int x = static_cast<int>(p.x_px - reach_px); x <= static_cast<int>(p.x_px + reach_px); ++x)
            count += maxChannelDifference(pixelAt(image, x, y), colour) <= 1;
    return count;
}

}  // namespace

TEST_CASE("the wall band is drawn at the wall radius with the wall thickness") {
    const double radius_m = 75e-6;
    Snapshot s = ringSnapshot(radius_m, 100);
    addParticle(s, 0.0, 0.0, 1e5);  // fluid well inside, so the band's inner side faces background
    const RenderOptions options = squareOptions();
    const RgbaImage image = renderer().render(s, options);
    const ViewTransform view = computeViewTransform(s, options);
    const FrameLayout layout = computeFrameLayout(options);
    const double radius_px = radius_m * view.pixels_per_m;
    const double thickness_px = s.wall_thickness_m * view.pixels_per_m;
    REQUIRE(thickness_px > 10.0);  // the test's precision argument assumes a band many pixels wide

    // Beads sit exactly on the four axes (bead 0, 25, 50, 75), so there the band centre is at the
    // wall radius. Tolerance 1 px: the coverage-weighted centre of an anti-aliased edge is exact to
    // ~1/4 px (4x MSAA quantises coverage), and the chord/arc difference of 100 beads is
    // R (1 - cos(pi/100)) = 0.19 px at this scale; a misplaced, mis-scaled or flipped band is
    // off by many pixels. Width: two such edges, so 2 px.
    const PixelPoint c = view.toPixel(0.0, 0.0);
    const int row = static_cast<int>(c.y_px), column = static_cast<int>(c.x_px);
    const Rgb8 bg = options.style.background, wall = options.style.wall;
    const BandCrossing right = crossBandAlongRow(image, row, static_cast<int>(layout.plot.right()) - 1, column, bg, wall);
    const BandCrossing left = crossBandAlongRow(image, row, 0, column, bg, wall);
    const BandCrossing top = crossBandAlongColumn(image, column, static_cast<int>(layout.plot.y), row, bg, wall);
    const BandCrossing bottom = crossBandAlongColumn(image, column, options.height_px - 1, row, bg, wall);
    // Pixel centres are at i + 0.5, and the continuous centre is c.x_px: compare distances.
    CHECK(std::abs((right.centre_px - c.x_px) - radius_px) <= 1.0);
    CHECK(std::abs((c.x_px - left.centre_px) - radius_px) <= 1.0);
    CHECK(std::abs((c.y_px - top.centre_px) - radius_px) <= 1.0);
    CHECK(std::abs((bottom.centre_px - c.y_px) - radius_px) <= 1.0);
    for (const BandCrossing& b : {right, left, top, bottom}) {
        CHECK(std::abs(b.width_px - thickness_px) <= 2.0);
    }
}

TEST_CASE("the wall band is continuous all around the ring") {
    const double radius_m = 75e-6;
    const Snapshot s = ringSnapshot(radius_m, 100);
    const RenderOptions options = squareOptions();
    const RgbaImage image = renderer().render(s, options);
    const ViewTransform view = computeViewTransform(s, options);
    // On the wall's centre line the band is 15 px from either edge: every pixel there must be
    // exactly the wall colour (tolerance 0: fully covered, no blending), a gap would show background.
    int wrong = 0;
    for (int i = 0; i < 3600; ++i) {
        const double angle = 2.0 * k_pi * i / 3600.0;
        const PixelPoint p = view.toPixel(radius_m * std::cos(angle), radius_m * std::sin(angle));
        if (!(pixelAt(image, static_cast<int>(p.x_px), static_cast<int>(p.y_px)) == options.style.wall)) ++wrong;
    }
    CHECK(wrong == 0);
}

TEST_CASE("sharp wall corners have round joins: no gap outside the corner, no miter spike") {
    const Snapshot s = foldedWall();  // the corner at bead 1 is 9.5 degrees wide
    const RenderOptions options = foldedWallOptions();
    const RgbaImage image = renderer().render(s, options);
    const ViewTransform view = computeViewTransform(s, options);
    const double half_px = 0.5 * s.wall_thickness_m * view.pixels_per_m;
    const PixelPoint corner = view.toPixel(60e-6, 0.0);
    // Just inside the join's radius (half - 2 px, 2 px clear of the anti-aliased edge) in every
    // direction around the corner bead: wall colour exactly.
    for (int i = 0; i < 72; ++i) {
        const double a = 2.0 * k_pi * i / 72.0;
        const int x = static_cast<int>(corner.x_px + (half_px - 2.0) * std::cos(a));
        const int y = static_cast<int>(corner.y_px + (half_px - 2.0) * std::sin(a));
        CHECK(pixelAt(image, x, y) == options.style.wall);
    }
    // A miter join there would reach half / sin(4.76 deg) = 12 half-widths beyond the corner;
    // a round join stops at one. 2 half-widths out along the bisector must be background.
    const int spike_x = static_cast<int>(corner.x_px + 2.0 * half_px);
    CHECK(pixelAt(image, spike_x, static_cast<int>(corner.y_px)) == options.style.background);
}

TEST_CASE("wall band edges are anti-aliased in the shader: an edge pixel's coverage is 1/2 + half width - distance") {
    // The folded wall's long side from bead 0 to bead 1, crossed by the image column at its middle (x = 0,
    // 60 um from either join disc). Without multisampling (the renderer's default) the only smoothing is the
    // flat shader's coverage: clamp(w/2 + 1/2 - d, 0, 1) at a pixel centre d from the wall's centre line. An
    // aliased edge has no pixel between wall and background; 0.04 allows the 8-bit rounding of the blend (1/255
    // of the 215 levels between the two colours) and float positions.
    const Snapshot s = foldedWall();
    const RenderOptions options = foldedWallOptions();
    const RgbaImage image = renderer().render(s, options);
    const ViewTransform view = computeViewTransform(s, options);
    const PixelPoint a = view.toPixel(-60e-6, -10e-6), b = view.toPixel(60e-6, 0.0);
    const double half_px = 0.5 * s.wall_thickness_m * view.pixels_per_m;
    const double length = std::hypot(b.x_px - a.x_px, b.y_px - a.y_px);
    const int column = static_cast<int>(view.toPixel(0.0, 0.0).x_px);
    const PixelPoint mid = view.toPixel(0.0, -5e-6);
    int edge_pixels = 0;
    for (int y = static_cast<int>(mid.y_px - half_px - 3); y <= static_cast<int>(mid.y_px + half_px + 3); ++y) {
        const double px = column + 0.5 - a.x_px, py = y + 0.5 - a.y_px;
        const double d = std::abs(px * (b.y_px - a.y_px) - py * (b.x_px - a.x_px)) / length;
        const double expected = std::clamp(half_px + 0.5 - d, 0.0, 1.0);
        const double measured = wallCoverage(image, column, y, options.style.background, options.style.wall);
        CAPTURE(y);
        CHECK(std::abs(measured - expected) <= 0.04);
        if (expected > 0.0 && expected < 1.0) ++edge_pixels;
    }
    CHECK(edge_pixels >= 2);  // one at each edge of the band, at least
}

TEST_CASE("particle colours at their centres are the colour map at their values") {
    Snapshot s = ringSnapshot();
    const double pressures[] = {0.0, 250.0, 500.0, 750.0, 1000.0};
    for (int i = 0; i < 5; ++i) addParticle(s, (i - 2) * 20e-6, 10e-6, pressures[i]);
    RenderOptions options = squareOptions();
    options.range = {false, 0.0, 1000.0};  // fixed: the expected colour is the map at p / 1000
    const RgbaImage image = renderer().render(s, options);
    const ViewTransform view = computeViewTransform(s, options);

    std::set<std::tuple<int, int, int>> distinct;
    for (int i = 0; i < 5; ++i) {
        const Rgb8 expected = toRgb8(colourMap(ColourMapKind::Viridis, pressures[i] / 1000.0));
        distinct.insert({expected.r, expected.g, expected.b});
        const PixelPoint p = view.toPixel(s.fluid_x_m[i], s.fluid_y_m[i]);
        const Rgb8 got = pixelAt(image, static_cast<int>(p.x_px), static_cast<int>(p.y_px));
        // Tolerance 1 per channel: the colour goes to GL as floats and GL's float -> 8-bit
        // conversion may round either way; the disc centre is fully covered, so nothing is blended.
        INFO("particle " << i << " expected " << describe(expected) << " got " << describe(got));
        CHECK(maxChannelDifference(got, expected) <= 1);
    }
    REQUIRE(distinct.size() == 5);  // the five expectations differ, so a swap or a constant colour fails
}

TEST_CASE("viridis ends are matplotlib's published values") {
    // Independent data: matplotlib's _viridis_data[0], [128] and [255]; tolerance 0 after 8-bit rounding.
    CHECK(toRgb8(colourMap(ColourMapKind::Viridis, 0.0)) == Rgb8{68, 1, 84});
    CHECK(toRgb8(colourMap(ColourMapKind::Viridis, 1.0)) == Rgb8{253, 231, 37});
    CHECK(toRgb8(colourMap(ColourMapKind::Viridis, 128.0 / 255.0)) == Rgb8{33, 145, 140});  // entry 128
}

TEST_CASE("an automatic colour range maps the lowest particle to the bottom of the map and the highest to the top") {
    // Density: the 2nd to 98th percentile of three values is their min..max.
    Snapshot s = ringSnapshot();
    addParticle(s, -20e-6, 0.0, 0.0, 990.0);
    addParticle(s, 0.0, 0.0, 0.0, 1000.0);
    addParticle(s, 20e-6, 0.0, 0.0, 1060.0);
    RenderOptions options = squareOptions();  // range.automatic by default
    options.field = Field::Density;
    const RgbaImage image = renderer().render(s, options);
    const ViewTransform view = computeViewTransform(s, options);
    auto at = [&](int i) {
        const PixelPoint p = view.toPixel(s.fluid_x_m[i], s.fluid_y_m[i]);
        return pixelAt(image, static_cast<int>(p.x_px), static_cast<int>(p.y_px));
    };
    // Tolerance 1: float -> 8-bit rounding, as above.
    CHECK(maxChannelDifference(at(0), toRgb8(colourMap(ColourMapKind::Viridis, 0.0))) <= 1);
    CHECK(maxChannelDifference(at(1), toRgb8(colourMap(ColourMapKind::Viridis, 10.0 / 70.0))) <= 1);
    CHECK(maxChannelDifference(at(2), toRgb8(colourMap(ColourMapKind::Viridis, 1.0))) <= 1);
}

TEST_CASE("the automatic pressure range is centred on the turgor, twice the 75th percentile of the deviation each side") {
    // Turgor 300 kPa; particles at 200, 300, 600 kPa: deviations 100, 0, 300 kPa, their 75th percentile (index
    // ceil(0.75 * 2) = 2 of the sorted three) 300 kPa, so the range is 300 -+ 600 kPa = -300 ... 900 kPa and
    // the particles sit at t = 500/1200, 600/1200, 900/1200.
    Snapshot s = ringSnapshot();
    s.turgor_Pa = 3e5;
    addParticle(s, -20e-6, 0.0, 2.0e5);
    addParticle(s, 0.0, 0.0, 3.0e5);
    addParticle(s, 20e-6, 0.0, 6.0e5);
    const RenderOptions options = squareOptions();
    const RgbaImage image = renderer().render(s, options);
    const ViewTransform view = computeViewTransform(s, options);
    auto at = [&](int i) {
        const PixelPoint p = view.toPixel(s.fluid_x_m[i], s.fluid_y_m[i]);
        return pixelAt(image, static_cast<int>(p.x_px), static_cast<int>(p.y_px));
    };
    CHECK(maxChannelDifference(at(0), toRgb8(colourMap(ColourMapKind::Viridis, 500.0 / 1200.0))) <= 1);
    CHECK(maxChannelDifference(at(1), toRgb8(colourMap(ColourMapKind::Viridis, 0.5))) <= 1);
    CHECK(maxChannelDifference(at(2), toRgb8(colourMap(ColourMapKind::Viridis, 900.0 / 1200.0))) <= 1);
}

TEST_CASE("the turgor-centred range keeps a wall layer from washing out the interior") {
    // 400 interior particles spread +-5 kPa about a 300 kPa turgor, 80 rim particles (a sixth, as next to a
    // wall) from 0 to 900 kPa: the range stays within the interior's spread, not 0 ... 900 kPa.
    std::vector<double> values;
    for (int i = 0; i < 400; ++i) values.push_back(3e5 + 5e3 * std::sin(0.37 * i));
    for (int i = 0; i < 80; ++i) values.push_back(9e5 * i / 79.0);
    RenderOptions options;
    const ColourScale centred = resolveColourScale(values, options, 3e5);
    const ColourScale percentile = resolveColourScale(values, options);
    MESSAGE("centred " << centred.min_si << " ... " << centred.max_si << " Pa; 2-98 percentile " << percentile.min_si
                       << " ... " << percentile.max_si << " Pa");
    CHECK(centred.min_si == doctest::Approx(3e5 - (centred.max_si - 3e5)));
    CHECK(centred.max_si - centred.min_si < 0.1 * (percentile.max_si - percentile.min_si));
    CHECK(centred.max_si - 3e5 >= 5e3);  // the interior's spread itself stays inside the bar
}

TEST_CASE("no vertical flip: a particle at +y appears in the upper half of the image") {
    Snapshot s = ringSnapshot();
    s.smoothing_length_m = 1.2 * 8e-6;    // 8 µm spacing: discs of 4 µm radius, far apart
    addParticle(s, 0.0, 50e-6, 1000.0);   // top: high end of the map (yellow)
    addParticle(s, 0.0, -50e-6, 0.0);     // bottom: low end (dark purple)
    RenderOptions options = squareOptions();
    options.show_colour_bar = false;  // the bar holds both colours too; keep them out of the search
    options.range = {false, 0.0, 1000.0};
    const RgbaImage image = renderer().render(s, options);
    const Rgb8 high = toRgb8(colourMap(ColourMapKind::Viridis, 1.0));
    const Rgb8 low = toRgb8(colourMap(ColourMapKind::Viridis, 0.0));
    // Centroids of the pixels of each colour, searched over the whole image (no transform used),
    // tolerance 1 per channel as above.
    double high_y = 0, low_y = 0;
    int high_n = 0, low_n = 0;
    for (int y = 0; y < image.height_px; ++y) {
        for (int x = 0; x < image.width_px; ++x) {
            const Rgb8 c = pixelAt(image, x, y);
            if (maxChannelDifference(c, high) <= 1) high_y += y, ++high_n;
            if (maxChannelDifference(c, low) <= 1) low_y += y, ++low_n;
        }
    }
    REQUIRE(high_n > 50);
    REQUIRE(low_n > 50);
    high_y /= high_n;
    low_y /= low_n;
    CHECK(high_y < 0.5 * image.height_px);
    CHECK(low_y > 0.5 * image.height_px);
    // And where the transform says: 50 µm above / below the centre.
    const ViewTransform view = computeViewTransform(s, options);
    CHECK(std::abs(high_y + 0.5 - view.toPixel(0.0, 50e-6).y_px) <= 1.0);
    CHECK(std::abs(low_y + 0.5 - view.toPixel(0.0, -50e-6).y_px) <= 1.0);
}

TEST_CASE("the background colour shows where nothing is drawn, and the image is opaque") {
    Snapshot s = ringSnapshot();
    addParticle(s, 0.0, 0.0, 1e5);
    const RenderOptions options = squareOptions();
    const RgbaImage image = renderer().render(s, options);
    const ViewTransform view = computeViewTransform(s, options);
    const FrameLayout layout = computeFrameLayout(options);
    // Tolerance 0: the clear colour is a byte value (n/255), which GL stores exactly.
    // Inside the cell between particle and wall, outside the wall, and the plot's top-right corner.
    const PixelPoint inside = view.toPixel(0.0, -40e-6), outside = view.toPixel(0.0, -82e-6);
    CHECK(pixelAt(image, static_cast<int>(inside.x_px), static_cast<int>(inside.y_px)) == options.style.background);
    CHECK(pixelAt(image, static_cast<int>(outside.x_px), static_cast<int>(outside.y_px)) == options.style.background);
    CHECK(pixelAt(image, static_cast<int>(layout.plot.right()) - 3, static_cast<int>(layout.plot.y) + 3) ==
          options.style.background);
    int translucent = 0;
    for (std::size_t i = 3; i < image.rgba.size(); i += 4) translucent += image.rgba[i] != 255;
    CHECK(translucent == 0);
}

TEST_CASE("discs have radius half the particle spacing, with or without a smoothing length") {
    for (const bool with_h : {true, false}) {
        CAPTURE(with_h);
        Snapshot s = ringSnapshot();
        const double spacing = 8e-6;
        if (with_h) {
            s.smoothing_length_m = 1.2 * spacing;  // spacing = h / 1.2
            addParticle(s, 0.0, 0.0, 1e5);         // an isolated particle: nothing to measure it against
        } else {
            addParticle(s, 0.0, 0.0, 1e5);         // spacing from the nearest neighbour
            addParticle(s, -spacing, 0.0, 1e5);
        }
        const RenderOptions options = squareOptions();
        const RgbaImage image = renderer().render(s, options);
        const ViewTransform view = computeViewTransform(s, options);
        const double r_px = 0.5 * spacing * view.pixels_per_m;
        REQUIRE(r_px > 10.0);
        const PixelPoint c = view.toPixel(0.0, 0.0);
        const Rgb8 fill = pixelAt(image, static_cast<int>(c.x_px), static_cast<int>(c.y_px));
        // The shader's coverage is exactly 1 up to r - 0.5 and 0 from r + 0.5 (evaluated at pixel
        // centres). The pixel containing c + (r - 1) has its centre within (r - 1.5, r - 0.5] of c:
        // pure fill; the one containing c + (r + 1) is within [r + 0.5, r + 1.5): pure background.
        // So tolerance 0 on the colours and +-1 px on the radius; a disc 1 px too small or too big fails.
        CHECK(pixelAt(image, static_cast<int>(c.x_px + r_px - 1), static_cast<int>(c.y_px)) == fill);
        CHECK(pixelAt(image, static_cast<int>(c.x_px + r_px + 1), static_cast<int>(c.y_px)) == options.style.background);
        CHECK(pixelAt(image, static_cast<int>(c.x_px), static_cast<int>(std::floor(c.y_px - r_px + 1))) == fill);
        CHECK(pixelAt(image, static_cast<int>(c.x_px), static_cast<int>(std::floor(c.y_px - r_px - 1))) ==
              options.style.background);
    }
}

TEST_CASE("disc edges are anti-aliased: intermediate colours at the rim") {
    Snapshot s = ringSnapshot();
    s.smoothing_length_m = 1.2 * 8e-6;
    addParticle(s, 0.0, 0.0, 0.0);
    RenderOptions options = squareOptions();
    options.range = {false, 0.0, 1.0};  // the particle is the dark end of viridis: strong contrast
    const RgbaImage image = renderer().render(s, options);
    const ViewTransform view = computeViewTransform(s, options);
    const PixelPoint c = view.toPixel(0.0, 0.0);
    const double r_px = 0.5 * 8e-6 * view.pixels_per_m;
    const Rgb8 fill = toRgb8(colourMap(ColourMapKind::Viridis, 0.0)), bg = options.style.background;
    // Around the rim, count pixels that are neither fill nor background (tolerance 3 per channel):
    // an aliased disc has none; a smooth one has about one per pixel of circumference.
    int blended = 0;
    for (int i = 0; i < 360; ++i) {
        const double a = 2.0 * k_pi * i / 360.0;
        for (double d = r_px - 1.5; d <= r_px + 1.5; d += 0.25) {
            const Rgb8 p = pixelAt(image, static_cast<int>(c.x_px + d * std::cos(a)), static_cast<int>(c.y_px + d * std::sin(a)));
            if (maxChannelDifference(p, fill) > 3 && maxChannelDifference(p, bg) > 3) {
                ++blended;
                break;
            }
        }
    }
    CHECK(blended > 300);  // of 360 directions
}

TEST_CASE("flagged particles and beads get a magenta ring") {
    Snapshot s = ringSnapshot();
    s.smoothing_length_m = 1.2 * 4e-6;
    addParticle(s, -30e-6, 0.0, 1e5);
    addParticle(s, 30e-6, 0.0, 1e5);
    s.flagged_fluid = {1};
    s.flagged_wall = {25};  // the bead on +y
    const RenderOptions options = squareOptions();
    const RgbaImage image = renderer().render(s, options);
    const ViewTransform view = computeViewTransform(s, options);
    const Rgb8 magenta = options.style.highlight;
    auto magentaNear = [&](double x_m, double y_m, double reach_px) {
        return pixelsOfColourNear(image, view.toPixel(x_m, y_m), reach_px, magenta);
    };
    const double wall_reach_px = s.wall_thickness_m * view.pixels_per_m + 15.0;
    CHECK(magentaNear(30e-6, 0.0, 30.0) > 50);       // flagged particle
    CHECK(magentaNear(-30e-6, 0.0, 30.0) == 0);      // its unflagged twin
    CHECK(magentaNear(0.0, 75e-6, wall_reach_px) > 50);   // flagged bead 25
    CHECK(magentaNear(0.0, -75e-6, wall_reach_px) == 0);  // bead 75, unflagged
}

TEST_CASE("broken lamella bonds are drawn in the warning colour across the gap, intact ones not at all") {
    // Two rings of radius 40 um, 90 um apart: a 10 um gap between bead 0 of the left ring (on +x) and bead 50 of
    // the right one (on -x); a second bond joins their beads 25 (on +y), far from the gap.
    Snapshot s = ringSnapshot(40e-6, 100, -45e-6, 0.0);
    const Snapshot right = ringSnapshot(40e-6, 100, 45e-6, 0.0);
    s.wall_x_m.insert(s.wall_x_m.end(), right.wall_x_m.begin(), right.wall_x_m.end());
    s.wall_y_m.insert(s.wall_y_m.end(), right.wall_y_m.begin(), right.wall_y_m.end());
    s.wall_tension_N.insert(s.wall_tension_N.end(), right.wall_tension_N.begin(), right.wall_tension_N.end());
    s.wall_ring_start = {0, 100, 200};
    s.bond_bead_a = {0, 25};
    s.bond_bead_b = {150, 125};
    s.bond_broken = {1, 0};
    RenderOptions options = squareOptions();
    const RgbaImage image = renderer().render(s, options);
    const ViewTransform view = computeViewTransform(s, options);
    const Rgb8 red = options.style.warning;
    auto redNear = [&](double x_m, double y_m, double reach_px) {
        return pixelsOfColourNear(image, view.toPixel(x_m, y_m), reach_px, red);
    };
    // The gap's middle, 5 um from either wall's centre line and clear of both bands (3 um half-thickness):
    // only the torn bond's bar can colour it.
    CHECK(redNear(0.0, 0.0, 3.0) > 10);
    // The intact bond between the two tops: nothing red anywhere near it.
    CHECK(redNear(0.0, 40e-6, 40.0) == 0);
    // Unbroken, the first bond is not drawn either.
    s.bond_broken = {0, 0};
    const RgbaImage intact = renderer().render(s, options);
    int red_pixels = 0;
    for (int y = 0; y < intact.height_px; ++y)
        for (int x = 0; x < intact.width_px; ++x) red_pixels += maxChannelDifference(pixelAt(intact, x, y), red) <= 1;
    CHECK(red_pixels == 0);
}

TEST_CASE("labels draw dark text in the header, and without labels the header strip is background") {
    Snapshot s = ringSnapshot();
    addParticle(s, 0.0, 0.0, 1e5);
    RenderOptions options = squareOptions();
    const FrameLayout layout = computeFrameLayout(options);
    REQUIRE(layout.header.height > 0.0f);
    // Left of the colour-bar column, whose own labels move up when the header goes.
    auto darkPixelsInTopStrip = [&](const RgbaImage& image) {
        int dark = 0;
        for (int y = 0; y < static_cast<int>(layout.header.height); ++y) {
            for (int x = 0; x < static_cast<int>(layout.colour_bar.x); ++x) dark += image.pixel(x, y)[1] < 100;
        }
        return dark;
    };
    const int with_labels = darkPixelsInTopStrip(renderer().render(s, options));
    options.show_labels = false;
    const int without_labels = darkPixelsInTopStrip(renderer().render(s, options));
    // Two lines of 34-px text cover thousands of pixels; the cell is then drawn lower, and with
    // no header nothing dark but the wall could reach the strip (it is fitted with a margin).
    CHECK(with_labels > 2000);
    CHECK(without_labels == 0);
}

TEST_CASE("the colour bar runs from the low end of the map at the bottom to the high end at the top") {
    Snapshot s = ringSnapshot();
    addParticle(s, 0.0, 0.0, 0.0);
    const RenderOptions options = squareOptions();
    const RgbaImage image = renderer().render(s, options);
    const FrameLayout layout = computeFrameLayout(options);
    const Rgb8 high = toRgb8(colourMap(ColourMapKind::Viridis, 1.0));
    const Rgb8 low = toRgb8(colourMap(ColourMapKind::Viridis, 0.0));
    // In the colour-bar column only: rows holding the map's two ends (tolerance 3: the bar's end
    // bands interpolate 1/128 of the map, less than 3 levels for viridis).
    int high_top = image.height_px, low_bottom = -1, high_rows = 0, low_rows = 0;
    for (int y = 0; y < image.height_px; ++y) {
        bool has_high = false, has_low = false;
        for (int x = static_cast<int>(layout.colour_bar.x); x < image.width_px; ++x) {
            const Rgb8 c = pixelAt(image, x, y);
            has_high |= maxChannelDifference(c, high) <= 3;
            has_low |= maxChannelDifference(c, low) <= 3;
        }
        if (has_high) high_top = std::min(high_top, y), ++high_rows;
        if (has_low) low_bottom = std::max(low_bottom, y), ++low_rows;
    }
    REQUIRE(high_rows > 0);
    REQUIRE(low_rows > 0);
    CHECK(high_top < low_bottom - image.height_px / 2);  // the bar spans most of the height
}

TEST_CASE("two headless renderers on two threads at once give the same image as one thread") {
    Snapshot s = ringSnapshot();
    s.smoothing_length_m = 1.2 * 6e-6;
    for (int i = 0; i < 20; ++i) addParticle(s, (i % 5 - 2) * 12e-6, (i / 5 - 2) * 12e-6, 1e4 * i);
    RenderOptions options = squareOptions(512);
    const std::vector<std::uint8_t> reference = renderer().renderRGBA(s, options);
    std::vector<std::uint8_t> a, b;
    std::string error;
    std::mutex error_mutex;
    auto work = [&](std::vector<std::uint8_t>& out) {
        try {
            HeadlessRenderer own;  // its own OSMesa context, current on this thread
            for (int i = 0; i < 3; ++i) out = own.renderRGBA(s, options);
        } catch (const std::exception& e) {
            std::lock_guard lock(error_mutex);
            error = e.what();
        }
    };
    std::thread first(work, std::ref(a)), second(work, std::ref(b));
    first.join();
    second.join();
    REQUIRE(error.empty());
    // Tolerance 0: same inputs, same deterministic rasteriser.
    CHECK(a == reference);
    CHECK(b == reference);
}

TEST_CASE("a scene name too long for the header is cut, leaving the right margin clear") {
    Snapshot s = ringSnapshot();
    s.scene_name = std::string(200, 'W') + " µ";  // far wider than any frame
    RenderOptions options = squareOptions(512);
    options.show_colour_bar = false;  // the header then spans the full width
    const RgbaImage image = renderer().render(s, options);
    const FrameLayout layout = computeFrameLayout(options);
    // The title line's band of rows; the last margin_px - 1 columns must stay background
    // (tolerance 0: nothing else is drawn there). Uncut, the W's would reach the edge.
    int ink_in_margin = 0, ink_in_title = 0;
    for (int y = 0; y < static_cast<int>(layout.header.height); ++y) {
        for (int x = 0; x < image.width_px; ++x) {
            const bool ink = !(pixelAt(image, x, y) == options.style.background);
            if (x >= image.width_px - static_cast<int>(layout.margin_px) + 1) ink_in_margin += ink;
            else ink_in_title += ink;
        }
    }
    CHECK(ink_in_margin == 0);
    CHECK(ink_in_title > 1000);  // the title was drawn
}

namespace {

// Rows of [x0, x1) x [y0, y1) that hold ink (the style's black text): the first and last such row.
std::pair<int, int> inkRows(const RgbaImage& image, int x0, int x1, int y0, int y1, bool first_run_only = false) {
    int top = -1, bottom = -1;
    for (int y = y0; y < y1; ++y) {
        bool ink = false;
        for (int x = x0; x < x1 && !ink; ++x) {
            const Rgb8 p = pixelAt(image, x, y);
            ink = p.r < 90 && p.g < 90 && p.b < 90;
        }
        if (ink) {
            if (top < 0) top = y;
            bottom = y;
        } else if (first_run_only && top >= 0) {
            break;
        }
    }
    return {top, bottom};
}

}  // namespace

TEST_CASE("projector text: header, colour bar and scale bar text grow with text_scale") {
    Snapshot s = ringSnapshot(75e-6, 100);
    s.scene_name = "fresh_cell";
    s.time_s = 12.5e-6;
    s.turgor_Pa = 3e5;
    for (int i = 0; i < 20; ++i) addParticle(s, 1e-6 * (i - 10), 0.0, 2.9e5 + 1e3 * i);
    struct Heights {
        int header, colour_label, scale_label;
    };
    const auto measure = [&](float scale) {
        RenderOptions options = squareOptions(1024);
        options.text_scale = scale;
        options.half_extent_m = 300e-6;  // the ring small in the middle, clear of the scale bar's corner
        const RgbaImage image = renderer().render(s, options);
        const FrameLayout layout = computeFrameLayout(options);
        Heights h{};
        // Header: its title line (the scene name, bold). The readout line below drops to the small size when it
        // would run off a narrow frame, so it is not proportional.
        const auto header = inkRows(image, 0, static_cast<int>(layout.header.width), 0, static_cast<int>(layout.header.height), true);
        h.header = header.second - header.first + 1;
        // Colour bar: its first text line ("pressure").
        const auto bar = inkRows(image, static_cast<int>(layout.colour_bar.x), static_cast<int>(layout.colour_bar.right()),
                                 static_cast<int>(layout.colour_bar.y), static_cast<int>(layout.colour_bar.bottom()), true);
        h.colour_label = bar.second - bar.first + 1;
        // Scale bar: bottom left of the plot, the label above the bar (first ink run from the top of that box).
        const int box_top = static_cast<int>(layout.plot.bottom() - 8.0f * layout.font_px);
        const auto label = inkRows(image, static_cast<int>(layout.plot.x), static_cast<int>(layout.plot.x + 0.3f * layout.plot.width),
                                   std::max(box_top, static_cast<int>(layout.plot.y)), static_cast<int>(layout.plot.bottom()), true);
        h.scale_label = label.second - label.first + 1;
        MESSAGE("text_scale " << scale << ": font " << layout.font_px << " px; ink heights header " << h.header
                              << " px, colour-bar label " << h.colour_label << " px, scale-bar label " << h.scale_label << " px");
        return h;
    };
    const Heights one = measure(1.0f);
    REQUIRE(one.header > 15);
    REQUIRE(one.colour_label > 10);
    REQUIRE(one.scale_label > 10);
    // 1.44: the window's large-font mode. Above ~1.85 the colour-bar column (5.4 font sizes) would pass a
    // third of a 1024 px frame and the font stops growing (frame_layout.cpp).
    for (float scale : {1.44f, 1.8f}) {
        const Heights h = measure(scale);
        // Fonts are rasterised at whole pixel sizes and glyphs placed on whole pixels: allow 3 px either way.
        CHECK(h.header == doctest::Approx(scale * one.header).epsilon(3.0 / (scale * one.header)));
        CHECK(h.colour_label == doctest::Approx(scale * one.colour_label).epsilon(3.0 / (scale * one.colour_label)));
        CHECK(h.scale_label == doctest::Approx(scale * one.scale_label).epsilon(3.0 / (scale * one.scale_label)));
    }
}
