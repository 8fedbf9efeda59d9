// A tissue's readings and its lamella failure: the outline and intercellular space against hand geometry, each
// cell's X/X0 against its own fresh water, a bond that breaks exactly at its critical lamella strain and acts no
// more, broken flags through a state file, and the snapshot's cells and bonds.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "engine/core/tissue_outline.hpp"
#include "engine/core/tissue_readout.hpp"
#include "engine/core/world.hpp"
#include "engine/run/runner.hpp"
#include "engine/scene/scene.hpp"
#include "si_approx.hpp"

using namespace cellsim;
using cellsim::test::rel;

namespace {

constexpr double kPi = std::numbers::pi;

// Three rings of n beads, radius R, centred on an equilateral triangle of side D.
World threeDiscs(double radius_m, double side_m, std::size_t n) {
    World w;
    std::vector<std::uint32_t> starts;
    const double cx[3] = {0, side_m, 0.5 * side_m}, cy[3] = {0, 0, side_m * std::sqrt(3.0) / 2};
    for (int c = 0; c < 3; ++c) {
        starts.push_back(static_cast<std::uint32_t>(w.wall.x.size()));
        for (std::size_t k = 0; k < n; ++k) {
            const double a = 2 * kPi * static_cast<double>(k) / static_cast<double>(n);
            w.wall.x.push_back(cx[c] + radius_m * std::cos(a));
            w.wall.y.push_back(cy[c] + radius_m * std::sin(a));
        }
    }
    starts.push_back(static_cast<std::uint32_t>(w.wall.x.size()));
    w.wall.setRings(starts);
    return w;
}

// A 7-cell tissue with the given effects and a first stage that is the fresh reference.
Scene tissueScene(const std::string& effects, bool wall_fixed, const std::string& extra = "") {
    return parseScene("name = \"t\"\neffects = [" + effects +
                          "]\n[geometry]\nwall_beads = 102\nfluid_particles = 0" +
                          (wall_fixed ? "\nwall_fixed = true" : "") +
                          "\n[tissue]\nrings = 1\noutline = \"rounded_hexagon\"\ncorner_radius_m = 15e-6\n"
                          "lamella_thickness_m = 1e-6\n" + extra,
                      "tissue.toml");
}

}  // namespace

TEST_CASE("tissue outline: three overlapping wall bands enclose the void between three discs") {
    // Discs of radius R with bands of half width b: material discs of radius rho = R + b whose centres are
    // D = 2 rho - 1 um apart, so each pair overlaps in a lens and the three enclose a curved triangle:
    //   void    = (sqrt 3 / 4) D^2 - pi rho^2 / 2 + (3/2) lens   (the triangle less three 60-degree sectors,
    //                                                             each lens counted twice among them)
    //   outline = 3 pi rho^2 - 3 lens + void,   lens = 2 rho^2 acos(D / 2 rho) - (D/2) sqrt(4 rho^2 - D^2).
    const double R = 50e-6, b = 3.5e-6, rho = R + b, D = 2 * rho - 1e-6, pixel = 0.05e-6;
    const World w = threeDiscs(R, D, 720);  // 720 beads: the polygon is within 5e-10 m of the circle
    const double lens = 2 * rho * rho * std::acos(D / (2 * rho)) - 0.5 * D * std::sqrt(4 * rho * rho - D * D);
    const double space = std::sqrt(3.0) / 4 * D * D - kPi * rho * rho / 2 + 1.5 * lens;
    const double outline = 3 * kPi * rho * rho - 3 * lens + space;
    const TissueOutline o = measureTissueOutline(w, b, pixel);
    // Counting pixel centres misplaces at most the pixels a boundary crosses, sqrt(2) L / pixel of them, each
    // pixel^2: |error| <= sqrt(2) L pixel, L the void's three arcs (pi rho) or the outline's (5 pi rho).
    CHECK(std::abs(o.space_area_m2 - space) <= std::sqrt(2.0) * kPi * rho * pixel);
    CHECK(std::abs(o.outline_area_m2 - outline) <= std::sqrt(2.0) * 5 * kPi * rho * pixel);
    CHECK(o.spaceFraction() == rel(space / outline, 0.04));
    // Apart by 2 um more than the bands reach, the three discs leave the middle open to the outside: no void.
    const TissueOutline open = measureTissueOutline(threeDiscs(R, 2 * rho + 2e-6, 720), b, pixel);
    CHECK(open.space_area_m2 == 0.0);
    CHECK(open.outline_area_m2 == rel(3 * kPi * rho * rho, 0.01));
}

TEST_CASE("tissue outline: cells a thousand times larger coarsen the raster instead of asking for gigabytes") {
    // Discs of 50 mm radius with the tissue scenes' walls (t_w 6 um, t_ml 1 um): at their half-micrometre pixel
    // the raster would hold 1.7e11 pixels. Capped at 4096 across, the pixel is about 51 um; the bands, thinner
    // than a pixel, count at most their own area, and the outline is the three discs within the pixel's error.
    const double R = 50e-3, side = 2 * R + 9e-3;
    World w = threeDiscs(R, side, 720);
    w.wall_thickness_m = 6e-6;
    w.lamella_thickness_m = 1e-6;
    const TissueOutline o = measureTissueOutline(w);
    const double band = 0.5 * 1.05 * 7e-6, pixel = (side + 2 * R) / 4096;
    CHECK(std::abs(o.outline_area_m2 - 3 * kPi * R * R) <=
          std::sqrt(2.0) * 6 * kPi * R * pixel + 3 * 2 * kPi * R * 2 * band);
}

TEST_CASE("tissue readings: each cell's X/X0 is its water over its own fresh water; spread and inner/surface") {
    Scene scene = tissueScene("\"lamella_bonds\", \"leapfrog\"", true,
                              "[[stage]]\nlabel = \"fresh\"\nduration_s = 1e-7\nfresh_reference = true\n"
                              "[[stage]]\nlabel = \"hold\"\nduration_s = 1e-6\n");
    applyOverride(scene, "geometry.fluid_particles=200");
    Runner runner(scene);
    // Cell 2 holds 5 % more water than the others before the fresh reference: its own X0 is larger.
    for (std::size_t a = runner.sim().world().fluid.cellBegin(2); a < runner.sim().world().fluid.cellEnd(2); ++a)
        runner.sim().world().fluid.mass[a] *= 1.05;
    while (runner.protocol().stageIndex() == 0 && runner.advance(RunTarget{-1, true})) {
    }
    REQUIRE(runner.protocol().fresh().valid);
    REQUIRE(runner.protocol().freshCellWater().size() == 7);
    // Take 1 % of the centre cell's water and 3 % of cell 4's, by hand.
    World& w = runner.sim().world();
    for (std::size_t a = w.fluid.cellBegin(0); a < w.fluid.cellEnd(0); ++a) w.fluid.mass[a] *= 0.99;
    for (std::size_t a = w.fluid.cellBegin(4); a < w.fluid.cellEnd(4); ++a) w.fluid.mass[a] *= 0.97;
    const Snapshot s = runner.snapshot();
    REQUIRE(s.cells.size() == 7);
    for (std::size_t c = 0; c < 7; ++c) {
        const double expected = c == 0 ? 0.99 : c == 4 ? 0.97 : 1.0;
        CHECK(s.cells[c].moisture_ratio == rel(expected, 1e-12));  // a sum of equal scaled masses: round-off
        CHECK(s.cells[c].surface == (c != 0));
    }
    const TissueReadout t = readTissue(w, readCells(w, runner.protocol().freshCellWater()));
    CHECK(t.inner_cells == 1);
    CHECK(t.surface_cells == 6);
    CHECK(t.inner_moisture_ratio == rel(0.99, 1e-12));
    CHECK(t.surface_moisture_ratio == rel((5 + 0.97) / 6, 1e-12));
    CHECK(t.moisture_ratio.min == rel(0.97, 1e-12));
    CHECK(t.moisture_ratio.max == rel(1.0, 1e-12));
    const double mean = (5 + 0.99 + 0.97) / 7;
    CHECK(t.moisture_ratio.mean == rel(mean, 1e-12));
    const double ss = 5 * (1 - mean) * (1 - mean) + (0.99 - mean) * (0.99 - mean) + (0.97 - mean) * (0.97 - mean);
    CHECK(t.moisture_ratio.sd == rel(std::sqrt(ss / 6), 1e-9));
    // The fresh tissue's junction voids: inside the outline, a small share of it.
    CHECK(t.space_area_m2 > 0);
    CHECK(t.space_fraction < 0.02);
    CHECK(t.bonds_broken == 0);
    CHECK(t.bonds_intact == w.lamella_bonds.size());
    // The snapshot's bonds are the world's, and the fluid's cells its cell starts.
    CHECK(s.bond_bead_a.size() == w.lamella_bonds.size());
    CHECK(s.bond_broken.size() == w.lamella_bonds.size());
    CHECK(s.fluid_cell_start == w.fluid.cell_start);
}

TEST_CASE("lamella_failure: a bond breaks exactly past its critical lamella strain, then acts no more") {
    // The walls held, so only the moved bead changes anything. Bead 0 of the centre cell faces bead 51 of cell
    // 1 across g = 7 um along +x; moving the latter by delta along +x opens the lamella by delta: strain
    // delta / t_ml. Critical strain 0.3: delta = 0.3 um (1 -+ 1e-6) keeps it and breaks it.
    Scene scene = tissueScene("\"lamella_bonds\", \"lamella_failure\", \"leapfrog\"", true,
                              "[lamella_failure]\ncritical_strain = 0.3\n");
    Runner runner(scene);
    World& w = runner.sim().world();
    const std::size_t b = w.wall.ringBegin(1) + 51;
    const auto it = std::find_if(w.lamella_bonds.begin(), w.lamella_bonds.end(),
                                 [&](const World::LamellaBond& q) { return q.a == 0 && q.b == b; });
    REQUIRE(it != w.lamella_bonds.end());
    const std::size_t q = static_cast<std::size_t>(it - w.lamella_bonds.begin());
    auto shared01 = [&] {
        for (const World::CellContact& c : w.cell_contacts)
            if (c.i == 0 && c.j == 1) return c.shared_length_m;
        return 0.0;
    };
    const double shared_before = shared01();
    const double x_rest = w.wall.x[b], t_ml = 1e-6;
    double l0 = 0;
    for (double l : w.wall.rest_length_m) l0 += l / static_cast<double>(w.wall.size());
    const double k_n = 1e6 * l0 * 100e-6 / t_ml;  // E_ml l0 H / t_ml [N/m]

    w.wall.x[b] = x_rest + 0.3 * t_ml * (1 - 1e-6);
    runner.sim().step();
    for (const World::LamellaBond& bond : w.lamella_bonds) CHECK_FALSE(bond.broken);
    CHECK(w.wall.fx[b] == rel(-k_n * 0.3e-6, 1e-5));  // the intact bond pulls back
    CHECK(readTissue(w, readCells(w, {})).max_lamella_strain == rel(0.3 * (1 - 1e-6), 1e-6));

    w.wall.x[b] = x_rest + 0.3 * t_ml * (1 + 1e-6);
    runner.sim().step();
    for (std::size_t p = 0; p < w.lamella_bonds.size(); ++p) CHECK(w.lamella_bonds[p].broken == (p == q));
    // Gone from the next step on: no force on its bead, its length gone from the cells' shared length.
    runner.sim().step();
    CHECK(w.wall.fx[b] == 0.0);
    CHECK(w.wall.fy[b] == 0.0);
    CHECK(shared01() == rel(shared_before - l0, 1e-12));
    const Snapshot s = runner.snapshot();
    CHECK(std::count(s.bond_broken.begin(), s.bond_broken.end(), 1) == 1);
    const TissueReadout t = readTissue(w, readCells(w, {}));
    CHECK(t.bonds_broken == 1);
    CHECK(t.bonds_intact == w.lamella_bonds.size() - 1);

    // The broken flag goes through a state file; the loaded run's bond stays broken and the others intact.
    const std::string path = (std::filesystem::temp_directory_path() / "cellsim_lamella_failure.state").string();
    runner.save(path);
    Runner loaded(scene);
    loaded.load(path);
    std::filesystem::remove(path);
    const World& lw = loaded.sim().world();
    REQUIRE(lw.lamella_bonds.size() == w.lamella_bonds.size());
    for (std::size_t p = 0; p < lw.lamella_bonds.size(); ++p) CHECK(lw.lamella_bonds[p].broken == (p == q));
    CHECK(loaded.sim().stateHash() == runner.sim().stateHash());
}

TEST_CASE("lamella_failure: closing the lamella never breaks a bond") {
    Scene scene = tissueScene("\"lamella_bonds\", \"lamella_failure\", \"leapfrog\"", true,
                              "[lamella_failure]\ncritical_strain = 0.3\n");
    Runner runner(scene);
    World& w = runner.sim().world();
    const std::size_t b = w.wall.ringBegin(1) + 51;
    w.wall.x[b] -= 2e-6;  // pressed 2 um closer: strain -2
    runner.sim().step();
    for (const World::LamellaBond& bond : w.lamella_bonds) CHECK_FALSE(bond.broken);
}
