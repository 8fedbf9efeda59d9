// The dried tissue's measuring tools: the check that no ring crosses another (TISSUE §T2) against rings moved
// by hand, and the per-cell sweep statistics (mean and SD over the cells of each cell's own ratio to its fresh
// state) against hand-computed values.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/core/ring_crossing.hpp"
#include "engine/scene/scene.hpp"
#include "engine/step/simulation.hpp"
#include "engine/study/tissue_sweep.hpp"
#include "si_approx.hpp"

using namespace cellsim;
using cellsim::test::rel;

namespace {

World sevenCells() {
    const Scene s = parseScene(
        "name = \"t\"\neffects = [\"leapfrog\"]\n[geometry]\nwall_beads = 102\nfluid_particles = 50\n[tissue]\n"
        "rings = 1\noutline = \"rounded_hexagon\"\ncorner_radius_m = 15e-6\nlamella_thickness_m = 1e-6\n",
        "tissue.toml");
    Simulation sim(s);
    return sim.world();
}

// Ring r's bead centroid.
std::pair<double, double> centre(const WallState& w, std::size_t r) {
    double x = 0, y = 0;
    const double n = static_cast<double>(w.ringEnd(r) - w.ringBegin(r));
    for (std::size_t k = w.ringBegin(r); k < w.ringEnd(r); ++k) x += w.x[k] / n, y += w.y[k] / n;
    return {x, y};
}

// Ring r moved by (dx, dy) and scaled by s about its centroid.
void moveRing(WallState& w, std::size_t r, double dx, double dy, double s = 1) {
    const auto [cx, cy] = centre(w, r);
    for (std::size_t k = w.ringBegin(r); k < w.ringEnd(r); ++k) {
        w.x[k] = cx + s * (w.x[k] - cx) + dx;
        w.y[k] = cy + s * (w.y[k] - cy) + dy;
    }
}

}  // namespace

TEST_CASE("crossingRings: none in a fresh tissue, a ring pushed into its neighbour, or lying inside it, is found") {
    World w = sevenCells();
    REQUIRE(w.wall.rings() == 7);
    CHECK(crossingRings(w).empty());
    // The bead lines of neighbours are g = 7 um apart: ring 1 moved 3 um towards the centre stays clear, 10 um
    // crosses the centre cell's wall (and only that one).
    const auto [c0x, c0y] = centre(w.wall, 0);
    const auto [c1x, c1y] = centre(w.wall, 1);
    const double d = std::hypot(c1x - c0x, c1y - c0y), ux = (c0x - c1x) / d, uy = (c0y - c1y) / d;
    World near = w;
    moveRing(near.wall, 1, 3e-6 * ux, 3e-6 * uy);
    CHECK(crossingRings(near).empty());
    World into = w;
    moveRing(into.wall, 1, 10e-6 * ux, 10e-6 * uy);
    const auto pairs = crossingRings(into);
    REQUIRE(pairs.size() == 1);
    CHECK(pairs[0] == std::pair<std::size_t, std::size_t>{0, 1});
    // Ring 1 shrunk to a fifth and placed at the centre cell's centre: no element crosses, but it lies inside.
    World inside = w;
    moveRing(inside.wall, 1, c0x - c1x, c0y - c1y, 0.2);
    const auto in_pairs = crossingRings(inside);
    REQUIRE(in_pairs.size() == 1);
    CHECK(in_pairs[0] == std::pair<std::size_t, std::size_t>{0, 1});
}

TEST_CASE("tissueSweepRows: each cell against its own fresh state, mean and sample SD over the cells") {
    // Two cells, fresh water 1 and 2 (kg, any unit cancels), areas 4 and 8; at the state 0.5 and 0.6 of their
    // water, areas 2 and 4 (A/A0 0.5 both); perimeters 10 -> 8 and 20 -> 14 (0.8, 0.7).
    std::vector<Measurements> fresh(2), state(2);
    fresh[0].mass_kg = 1, fresh[1].mass_kg = 2;
    fresh[0].area_m2 = 4, fresh[1].area_m2 = 8;
    fresh[0].perimeter_m = 10, fresh[1].perimeter_m = 20;
    for (auto* m : {&fresh[0], &fresh[1]}) m->d_eq_m = m->d_feret_m = m->roundness = m->elongation = 1;
    state = fresh;
    state[0].mass_kg = 0.5, state[1].mass_kg = 1.2;
    state[0].area_m2 = 2, state[1].area_m2 = 4;
    state[0].perimeter_m = 8, state[1].perimeter_m = 14;
    // Soundness metrics as they are: void fractions 0 and 0.02, lobes 500 and 12.
    std::vector<ShapeMetrics> sound(2), dried(2);
    dried[1].void_fraction = 0.02;
    dried[0].min_lobe_particles = 500, dried[1].min_lobe_particles = 12;
    const auto rows = tissueSweepRows(fresh, {fresh, state}, {sound, dried}, {"fresh", "dried"});
    REQUIRE(rows.size() == 2);
    CHECK(rows[0].get("X_over_X0").mean == rel(1.0));
    CHECK(rows[0].get("X_over_X0").sd == 0.0);
    // X/X0 0.5 and 0.6: mean 0.55, SD sqrt((0.05^2 + 0.05^2) / 1) = 0.0707107.
    CHECK(rows[1].get("X_over_X0").mean == rel(0.55));
    CHECK(rows[1].get("X_over_X0").sd == rel(std::sqrt(0.005)));
    CHECK(rows[1].get("X_over_X0").min == rel(0.5));
    CHECK(rows[1].get("X_over_X0").max == rel(0.6));
    CHECK(rows[1].get("A_over_A0").mean == rel(0.5));
    CHECK(rows[1].get("A_over_A0").sd == 0.0);
    CHECK(rows[1].get("P_over_P0").mean == rel(0.75));
    CHECK(rows[1].get("P_over_P0").sd == rel(std::sqrt(0.005)));
    CHECK(rows[1].get("void_fraction").max == rel(0.02));
    CHECK(rows[1].get("min_lobe_particles").min == 12);
    // The CSV: a header with the four columns of each quantity, one line per state.
    const std::string csv = tissueFigure4Csv(rows);
    CHECK(csv.find("label,cells,X_over_X0_mean,X_over_X0_sd,X_over_X0_min,X_over_X0_max,A_over_A0_mean") == 0);
    CHECK(csv.find("\ndried,2,0.55,") != std::string::npos);
    // A state with another cell count is refused.
    CHECK_THROWS(tissueSweepRows(fresh, {std::vector<Measurements>(3, fresh[0])}, {std::vector<ShapeMetrics>(3)}, {"x"}));
}
