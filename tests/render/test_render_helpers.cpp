// CPU-side pieces of the renderer: ticks, units, colour ranges, spacing, view, layout, fonts.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "render/cell_pick.hpp"
#include "render/colour_scale.hpp"
#include "render/field.hpp"
#include "render/font_atlas.hpp"
#include "render/frame_layout.hpp"
#include "render/nice_numbers.hpp"
#include "render/particle_spacing.hpp"
#include "render/view_transform.hpp"
#include "test_snapshots.hpp"
#include "../si_approx.hpp"

using namespace cellsim;
using namespace cellsim::render;
using namespace cellsim::render::test;
using cellsim::test::rel;

TEST_CASE("niceTicks: round values inside the range, at most the count asked") {
    const std::vector<double> ticks = niceTicks(312.0, 587.0, 6);
    CHECK(ticks == std::vector<double>{350.0, 400.0, 450.0, 500.0, 550.0});
    CHECK(tickStep(ticks) == 50.0);
    const std::vector<double> signed_ticks = niceTicks(-1.0, 1.0, 5);
    CHECK(signed_ticks == std::vector<double>{-1.0, -0.5, 0.0, 0.5, 1.0});
    CHECK(niceTicks(1.0, 1.0, 5).empty());
}

TEST_CASE("formatTick: decimals from the step, typographic minus, no negative zero") {
    CHECK(formatTick(350.0, 50.0) == "350");
    CHECK(formatTick(0.25, 0.05) == "0.25");
    CHECK(formatTick(-0.5, 0.5) == "\u22120.5");
    CHECK(formatTick(-0.0001, 0.5) == "0.0");
}

TEST_CASE("niceLengthAtMost picks 1, 2 or 5 x 10^k") {
    CHECK(niceLengthAtMost(55e-6) == rel(50e-6, 1e-5));
    CHECK(niceLengthAtMost(49e-6) == rel(20e-6, 1e-5));
    CHECK(niceLengthAtMost(10e-6) == rel(10e-6, 1e-5));
}

TEST_CASE("field units: kPa for pressure, SI prefixes fitted to the range for speed and mass") {
    CHECK(fieldUnit(Field::Pressure, 5e5).unit == "kPa");
    CHECK(fieldUnit(Field::Pressure, 5e5).si_per_unit == 1e3);
    CHECK(fieldUnit(Field::Density, 1000.0).unit == "kg/m³");
    CHECK(fieldUnit(Field::Speed, 3e-3).unit == "mm/s");
    CHECK(fieldUnit(Field::Speed, 2.5e-7).unit == "nm/s");
    CHECK(fieldUnit(Field::Mass, 3.4e-15).unit == "pg");
    CHECK(fieldUnit(Field::Mass, 3.4e-15).si_per_unit == 1e-15);
}

TEST_CASE("fieldValues: speed is the velocity magnitude") {
    Snapshot s;
    addParticle(s, 0, 0, 7.0, 999.0, 3e-3, 4e-3, 2e-15);
    CHECK(fieldValues(s, Field::Speed)[0] == rel(5e-3, 1e-5));
    CHECK(fieldValues(s, Field::Pressure)[0] == 7.0);
    CHECK(fieldValues(s, Field::Density)[0] == 999.0);
    CHECK(fieldValues(s, Field::Mass)[0] == 2e-15);
}

TEST_CASE("fieldValues: cell water and cell turgor give each particle its own cell's readout") {
    Snapshot s;
    for (int i = 0; i < 5; ++i) addParticle(s, 1e-6 * i, 0, 1e5 * i);
    s.fluid_cell_start = {0, 3, 5};  // particles 0-2 in cell 0, 3-4 in cell 1
    s.cells.resize(2);
    s.cells[0].moisture_ratio = 0.8;
    s.cells[0].turgor_Pa = 2.5e5;
    s.cells[1].moisture_ratio = 0.6;
    s.cells[1].turgor_Pa = 1.0e5;
    CHECK(fieldValues(s, Field::CellWater) == std::vector<double>{0.8, 0.8, 0.8, 0.6, 0.6});
    CHECK(fieldValues(s, Field::CellTurgor) == std::vector<double>{2.5e5, 2.5e5, 2.5e5, 1.0e5, 1.0e5});
    CHECK(fieldUnit(Field::CellTurgor, 3e5).unit == "kPa");
    // A single cell (no per-cell readouts): every particle shows the cell's own X/X0 and turgor.
    Snapshot one;
    addParticle(one, 0, 0, 9e5);
    addParticle(one, 1e-6, 0, 1e5);
    one.moisture_ratio = 0.45;
    one.turgor_Pa = 3e5;
    CHECK(fieldValues(one, Field::CellWater) == std::vector<double>{0.45, 0.45});
    CHECK(fieldValues(one, Field::CellTurgor) == std::vector<double>{3e5, 3e5});
}

TEST_CASE("cellAt: the ring whose wall polygon holds the point, none in a gap or outside") {
    // Two rings: a square 0..10 um and, right of a 2 um gap, an L-shaped (concave) hexagon 12..22 um.
    Snapshot s;
    s.wall_x_m = {0, 10e-6, 10e-6, 0, /* L: */ 12e-6, 22e-6, 22e-6, 17e-6, 17e-6, 12e-6};
    s.wall_y_m = {0, 0, 10e-6, 10e-6, /* L: */ 0, 0, 5e-6, 5e-6, 10e-6, 10e-6};
    s.wall_ring_start = {0, 4, 10};
    CHECK(cellAt(s, 5e-6, 5e-6) == std::optional<std::size_t>(0));
    CHECK(cellAt(s, 14e-6, 8e-6) == std::optional<std::size_t>(1));   // the L's upright
    CHECK(cellAt(s, 20e-6, 2e-6) == std::optional<std::size_t>(1));   // the L's foot
    CHECK_FALSE(cellAt(s, 20e-6, 8e-6).has_value());                  // the L's notch: outside it
    CHECK_FALSE(cellAt(s, 11e-6, 5e-6).has_value());                  // the gap between the rings
    CHECK_FALSE(cellAt(s, -1e-6, 5e-6).has_value());                  // left of everything
    // One ring of all the beads (no ring starts): the square alone.
    Snapshot square;
    square.wall_x_m = {0, 10e-6, 10e-6, 0};
    square.wall_y_m = {0, 0, 10e-6, 10e-6};
    CHECK(cellAt(square, 9e-6, 9e-6) == std::optional<std::size_t>(0));
}

TEST_CASE("colour scale: automatic range, diverging range symmetric about zero, flat fields widened") {
    RenderOptions options;
    const ColourScale viridis = resolveColourScale({-2.0, 1.0, 3.0}, options);
    CHECK(viridis.min_si == -2.0);
    CHECK(viridis.max_si == 3.0);
    options.colour_map = ColourMapKind::BlueWhiteRed;
    const ColourScale diverging = resolveColourScale({-2.0, 1.0, 3.0}, options);
    CHECK(diverging.min_si == -3.0);
    CHECK(diverging.max_si == 3.0);
    CHECK(diverging.normalised(0.0) == 0.5);
    options.colour_map = ColourMapKind::Viridis;
    const ColourScale flat = resolveColourScale({1000.0, 1000.0}, options);
    CHECK(flat.min_si < 1000.0);
    CHECK(flat.max_si > 1000.0);
    const ColourScale nan_ignored = resolveColourScale({1.0, std::nan(""), 2.0}, options);
    CHECK(nan_ignored.max_si == 2.0);
}

TEST_CASE("particle spacing: h / 1.2 when given, else the nearest-neighbour distance") {
    Snapshot s;
    s.smoothing_length_m = 6e-6;
    CHECK(particleSpacing_m(s) == rel(5e-6, 1e-5));
    s.smoothing_length_m = 0.0;
    for (int i = 0; i < 10; ++i) {
        for (int j = 0; j < 10; ++j) addParticle(s, i * 3e-6, j * 3e-6, 0.0);
    }
    CHECK(particleSpacing_m(s) == rel(3e-6, 1e-5));
}

TEST_CASE("view: wall centroid, auto fit, and an explicit extent giving the same scale for different cells") {
    const Snapshot small = ringSnapshot(50e-6, 64, 20e-6, -10e-6), big = ringSnapshot(75e-6, 64);
    const WorldPoint c = wallCentroid(small);
    CHECK(c.x_m == rel(20e-6, 1e-9));
    CHECK(c.y_m == rel(-10e-6, 1e-9));
    // Auto fit: bead reach + half the wall thickness, plus 10 %.
    CHECK(fitHalfExtent_m(big, wallCentroid(big)) == rel(1.1 * (75e-6 + 3e-6), 1e-5));
    RenderOptions options;
    CHECK(computeViewTransform(small, options).pixels_per_m !=
          rel(computeViewTransform(big, options).pixels_per_m, 1e-5));
    options.half_extent_m = 100e-6;
    CHECK(computeViewTransform(small, options).pixels_per_m == computeViewTransform(big, options).pixels_per_m);
    // Round trip world -> pixel -> world.
    const ViewTransform view = computeViewTransform(small, options);
    const PixelPoint p = view.toPixel(1e-6, 2e-6);
    CHECK(view.toWorld(p.x_px, p.y_px).x_m == rel(1e-6, 1e-5));
    CHECK(view.toWorld(p.x_px, p.y_px).y_m == rel(2e-6, 1e-5));
    CHECK(view.toPixel(0.0, 10e-6).y_px < view.toPixel(0.0, 0.0).y_px);  // +y is up in the image
}

TEST_CASE("layout scales with the image height: fonts ~1/30 of it") {
    RenderOptions options;
    options.width_px = options.height_px = 1024;
    const FrameLayout small = computeFrameLayout(options);
    options.width_px = options.height_px = 2048;
    const FrameLayout large = computeFrameLayout(options);
    CHECK(small.font_px == 34);
    CHECK(large.font_px == 68);
    CHECK(large.header.height == rel(2.0 * small.header.height, 0.03));
    options.show_labels = false;
    options.show_colour_bar = false;
    const FrameLayout bare = computeFrameLayout(options);
    CHECK(bare.plot.width == 2048.0f);
    CHECK(bare.plot.height == 2048.0f);
}

TEST_CASE("font atlas: glyphs for the label symbols, width grows with text") {
    FontAtlas font(FontFace::Regular, 34);
    CHECK(font.ascent_px() > 20.0f);
    CHECK(font.measure_px("pressure [kPa]") > font.measure_px("[kPa]"));
    std::vector<GlyphQuad> quads;
    font.layout("µm X₀ m³", 0.0f, 40.0f, quads);
    CHECK(quads.size() == 6);  // µ m X ₀ m ³: spaces draw nothing
    // µ must not fall back to '?': its quad differs from the fallback glyph's.
    std::vector<GlyphQuad> mu, question;
    font.layout("µ", 0.0f, 40.0f, mu);
    font.layout("?", 0.0f, 40.0f, question);
    CHECK(mu[0].u0 != question[0].u0);
}

