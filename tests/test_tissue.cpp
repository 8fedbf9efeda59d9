// The tissue (TISSUE.md): its geometry against hand-computed values, the rules that keep cells apart (fluids
// of two cells never pair), the lamella bonds against their stiffness formulas, and a fresh 7-cell tissue
// against the per-cell turgor law and the straightness of walls shared by equal-turgor cells.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "engine/core/cell_view.hpp"
#include "engine/core/diagnostics.hpp"
#include "engine/core/input_error.hpp"
#include "engine/run/runner.hpp"
#include "engine/scene/scene.hpp"
#include "engine/scene/tissue_layout.hpp"
#include "engine/step/simulation.hpp"
#include "si_approx.hpp"

using namespace cellsim;
using cellsim::test::rel;

namespace {

constexpr double kPi = std::numbers::pi;

// The single cell's wall: 102 beads on a 75 um circle, their chord times 102 (as engine/scene/setup.cpp).
const double kPerimeter_m = 102 * 2 * 75e-6 * std::sin(kPi / 102);

Scene tissueScene(int rings, const std::string& effects, int fluid_particles, bool wall_fixed = false) {
    Scene s = parseScene("name = \"t\"\neffects = [" + effects + "]\n[geometry]\nwall_beads = 102\nfluid_particles = " +
                             std::to_string(fluid_particles) + (wall_fixed ? "\nwall_fixed = true" : "") + "\n[tissue]\nrings = " + std::to_string(rings) +
                             "\noutline = \"rounded_hexagon\"\ncorner_radius_m = 15e-6\nlamella_thickness_m = 1e-6\n",
                         "tissue.toml");
    return s;
}

}  // namespace

TEST_CASE("tissue layout: rounded-hexagon beads lie on the outline, mirrored about each flat's middle") {
    const RoundedHexagon h{kPerimeter_m, 15e-6};
    // Hand values: F = (P - 2 pi r_c) / 6, apothem F sqrt(3)/2 + r_c.
    const double flat = (kPerimeter_m - 2 * kPi * 15e-6) / 6;
    CHECK(h.flat_m() == rel(flat));
    CHECK(h.apothem_m() == rel(flat * std::sqrt(3.0) / 2 + 15e-6));
    const auto b = h.beads(102);
    REQUIRE(b.size() == 102);
    CHECK(b[0].first == rel(h.apothem_m()));
    CHECK(std::abs(b[0].second) < 1e-18);
    double chords = 0;
    for (std::size_t k = 0; k < b.size(); ++k) {
        const auto& q = b[(k + 1) % b.size()];
        chords += std::hypot(q.first - b[k].first, q.second - b[k].second);
        // On the outline: inside it moved out by 1 nm, outside it moved in by 1 nm.
        CHECK(h.contains(b[k].first, b[k].second, -1e-9));
        CHECK_FALSE(h.contains(b[k].first, b[k].second, 1e-9));
        // Mirror symmetry about the x axis (flat 0's middle): bead k and bead N - k.
        const auto& m = b[(102 - k) % 102];
        CHECK(std::abs(b[k].first - m.first) < 1e-15);
        CHECK(std::abs(b[k].second + m.second) < 1e-15);
    }
    // Equal arc steps l = P/N: a chord across an arc of radius r_c falls short of l by l^3 / (24 r_c^2), and the
    // arcs hold 2 pi r_c / l of them: P - chords = 2 pi l^2 / (24 r_c) (3.7e-7 m), less where a chord runs
    // partly along a flat.
    const double step = kPerimeter_m / 102, deficit = 2 * kPi * step * step / (24 * 15e-6);
    CHECK(kPerimeter_m - chords > 0.8 * deficit);
    CHECK(kPerimeter_m - chords < 1.01 * deficit);
}

TEST_CASE("tissue layout: 1, 7, 19 and 37 cells, 9r^2 + 3r neighbour pairs one spacing apart, none closer") {
    const double d = 150e-6;
    const int counts[] = {1, 7, 19, 37};
    for (int r = 0; r <= 3; ++r) {
        const auto c = hexagonalCentres(r, d);
        CHECK(c.size() == static_cast<std::size_t>(counts[r]));
        int neighbours = 0;
        double closest = 1e300;
        for (std::size_t i = 0; i < c.size(); ++i)
            for (std::size_t j = i + 1; j < c.size(); ++j) {
                const double dist = std::hypot(c[i].first - c[j].first, c[i].second - c[j].second);
                closest = std::min(closest, dist);
                if (std::abs(dist - d) < 1e-9 * d) ++neighbours;
            }
        CHECK(neighbours == 9 * r * r + 3 * r);
        if (r > 0) CHECK(closest == rel(d, 1e-12));
    }
}

TEST_CASE("tissue: geometry.fluid_particles is per cell, and the cells together stay within its bound") {
    // 19 cells of 52 631 particles are 999 989; one more per cell passes 1e6 and is refused before anything is
    // built, naming the key and the most a cell may have.
    try {
        Simulation s(tissueScene(2, "\"wall_spring\", \"leapfrog\"", 52632));
        FAIL("19 x 52632 particles were accepted");
    } catch (const InputError& e) {
        const std::string m = e.what();
        INFO(m);
        CHECK(m.find("fluid_particles") != std::string::npos);
        CHECK(m.find("at most 52631 per cell") != std::string::npos);
    }
}

TEST_CASE("tissue: every cell gets the same lattice, its own ring, and the outer ring is the surface") {
    const Simulation sim(tissueScene(1, "\"continuity_density\", \"pressure\", \"leapfrog\"", 500));
    const World& w = sim.world();
    REQUIRE(w.fluid.cells() == 7);
    REQUIRE(w.wall.rings() == 7);
    const std::size_t n0 = w.fluid.cellEnd(0) - w.fluid.cellBegin(0);
    for (std::size_t c = 0; c < 7; ++c) {
        CHECK(w.fluid.cellEnd(c) - w.fluid.cellBegin(c) == n0);
        CHECK(w.wall.ringEnd(c) - w.wall.ringBegin(c) == 102);
        CHECK(w.cell_surface[c] == (c == 0 ? 0 : 1));
        // Every particle inside its own ring only.
        const World cw = cellWorld(w, c);
        CHECK(measure(cw).fluid_outside == 0);
    }
    CHECK(measure(w).fluid_outside == 0);
}

TEST_CASE("tissue: fluids of two cells never pair (the centre cell's forces as if it were alone)") {
    // Every particle compressed by 1 %: the pressure and continuity pair sums are then non-zero near every
    // free edge, so a pair across two cells' walls would change the centre cell's edge forces at once. The
    // other walls are beyond the contact cutoff (6 um) of the centre fluid, so alone or in the tissue the
    // centre cell's fluid feels the same forces, up to the summation order of the pair pass.
    // A long kernel (h = 2 Delta, 2h = 22.6 um) reaches across the 7 um between bead lines and the fluids'
    // clearance from them: the two cells' edge particles are within 2h of each other.
    const std::string effects = "\"continuity_density\", \"pressure\", \"wall_fluid_contact\", \"leapfrog\"";
    Scene tissue_scene = tissueScene(1, effects, 500), alone_scene = tissueScene(0, effects, 500);
    applyOverride(tissue_scene, "geometry.smoothing_ratio=2");
    applyOverride(alone_scene, "geometry.smoothing_ratio=2");
    Simulation tissue(tissue_scene);
    Simulation alone(alone_scene);
    // Fluid particles of two cells within 2h of each other: the pairs the pass must leave out.
    const auto& f0 = tissue.world().fluid;
    int across = 0;
    for (std::size_t a = 0; a < f0.cellEnd(0); ++a)
        for (std::size_t b = f0.cellEnd(0); b < f0.size(); ++b)
            if (std::hypot(f0.x[a] - f0.x[b], f0.y[a] - f0.y[b]) < 2 * tissue.world().smoothing_length_m) ++across;
    REQUIRE(across > 100);
    for (Simulation* s : {&tissue, &alone}) {
        auto& f = s->world().fluid;
        for (std::size_t a = 0; a < f.size(); ++a) f.rho[a] = f.rho_pred[a] = 1010.0;
        s->step();
    }
    const auto& ft = tissue.world().fluid;
    const auto& fa = alone.world().fluid;
    REQUIRE(fa.size() == ft.cellEnd(0));
    double largest = 0, worst = 0;
    for (std::size_t a = 0; a < fa.size(); ++a) largest = std::max(largest, std::hypot(fa.fx[a], fa.fy[a]));
    for (std::size_t a = 0; a < fa.size(); ++a)
        worst = std::max(worst, std::hypot(ft.fx[a] - fa.fx[a], ft.fy[a] - fa.fy[a]));
    REQUIRE(largest > 0);
    // Round-off of a different summation order: 1e-12 of the largest force.
    CHECK(worst < 1e-12 * largest);
    for (std::size_t a = 0; a < fa.size(); ++a) CHECK(ft.drho[a] == rel(fa.drho[a], 1e-9));
}

TEST_CASE("lamella_bonds: one bond per facing bead pair, none stressed at set-up, k_n and k_t as TISSUE §T2") {
    // The walls held (no motion, so no dashpot force): the springs alone, read from the force accumulators.
    Simulation sim(tissueScene(1, "\"lamella_bonds\", \"leapfrog\"", 0, true));
    World& w = sim.world();
    sim.step();
    double largest = 0;
    for (std::size_t k = 0; k < w.wall.size(); ++k) largest = std::max(largest, std::hypot(w.wall.fx[k], w.wall.fy[k]));
    CHECK(largest < 1e-15);  // [N]: rest lengths and slides are those of the set-up

    // Bead 0 of the centre cell (the middle of its flat facing +x) faces bead N/2 of cell 1 (centre at +x, its
    // flat facing -x) across g = t_w + t_ml = 7 um. Moving that bead by delta along the flat (+y, the centre
    // wall's tangent) is resisted by k_t delta; moving it away (+x) by k_n delta.
    const std::size_t b = w.wall.ringBegin(1) + 51;
    REQUIRE(std::hypot(w.wall.x[b] - w.wall.x[0], w.wall.y[b] - w.wall.y[0]) == rel(7e-6, 1e-9));
    double l0 = 0;
    for (double l : w.wall.rest_length_m) l0 += l / static_cast<double>(w.wall.size());
    const double k_n = 1e6 * l0 * 100e-6 / 1e-6, k_t = (1e6 / 3.0) * l0 * 100e-6 / 1e-6;  // E l0 H / t_ml [N/m]
    const double delta = 1e-8;  // [m]: the central spring's share, k_n delta^2 / (2 g), is 1e-3 of k_t delta
    w.wall.y[b] += delta;
    sim.step();
    CHECK(w.wall.fy[b] == rel(-k_t * delta, 3e-3));
    w.wall.y[b] -= delta;
    w.wall.x[b] += delta;
    sim.step();
    CHECK(w.wall.fx[b] == rel(-k_n * delta, 1e-6));
    double sx = 0, sy = 0;
    for (std::size_t k = 0; k < w.wall.size(); ++k) {
        sx += w.wall.fx[k];
        sy += w.wall.fy[k];
    }
    CHECK(std::abs(sx) < 1e-12 * k_n * delta);  // momentum: the bonds' forces cancel
    CHECK(std::abs(sy) < 1e-12 * k_n * delta);

    // The count: a bead on a shared flat or on a corner arc within alpha_max of it, where the facing arcs have
    // opened by 2 r_c (1 - cos alpha) <= 0.05 g (bond radius 1.05 g). Beads sit every P/N of arc from the flat's
    // middle, so each of the 12 shared flats of 7 cells carries those with |s| <= F/2 + r_c alpha_max.
    const RoundedHexagon h{kPerimeter_m, 15e-6};
    const double reach = 0.5 * h.flat_m() + 15e-6 * std::acos(1 - 0.05 * 7e-6 / (2 * 15e-6));
    int per_flat = 0;
    for (int m = -17; m <= 17; ++m)
        if (std::abs(m * kPerimeter_m / 102) <= reach) ++per_flat;
    CHECK(w.lamella_bonds.size() == static_cast<std::size_t>(12 * per_flat));
}

TEST_CASE("tissue_fresh, 7 cells: each cell at P = Psi_e - Pi within 0.5 %, shared walls straight, none crossed") {
    Scene scene = loadScene(std::string(CELLSIM_SCENE_DIR) + "/tissue_fresh.toml");
    applyOverride(scene, "tissue.rings=1");
    Runner runner(scene);
    while (runner.advance(RunTarget{-1, true})) {
    }
    REQUIRE(runner.healthy());
    const World& w = runner.sim().world();
    const std::vector<Measurements> cells = measureCells(w);
    REQUIRE(cells.size() == 7);
    // Inflation presses the shared walls together: no bond of the scene's lamella_failure has broken.
    REQUIRE(runner.sim().hasEffect("lamella_failure"));
    REQUIRE_FALSE(w.lamella_bonds.empty());
    for (const World::LamellaBond& b : w.lamella_bonds) CHECK_FALSE(b.broken);
    for (const Measurements& c : cells) {
        // The scene's tolerance on |Psi_c - Psi_e| at the steady state is 1 kPa: 0.33 % of 300 kPa.
        CHECK(c.turgor_Pa == rel(300e3, 5e-3));
        CHECK(c.fluid_outside == 0);
        CHECK_FALSE(c.wall_self_intersects);
    }
    // The centre cell's six walls are shared with cells of the same turgor, so they stay nearly straight
    // (TISSUE §T4; the wall-only prototype measured 1.3 % of the flat): the beads of each flat at rest lie
    // within 2 % of the flat's length of their best-fit line.
    const RoundedHexagon h{kPerimeter_m, 15e-6};
    const int half = static_cast<int>(std::floor(0.5 * h.flat_m() / (kPerimeter_m / 102)));
    for (int j = 0; j < 6; ++j) {
        std::vector<double> x, y;
        for (int m = -half; m <= half; ++m) {
            const std::size_t k = static_cast<std::size_t>((j * 17 + m + 102) % 102);
            x.push_back(w.wall.x[k]);
            y.push_back(w.wall.y[k]);
        }
        // Principal axis of the points: the best-fit line; the largest distance from it.
        const double n = static_cast<double>(x.size());
        double mx = 0, my = 0;
        for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / n, my += y[i] / n;
        double sxx = 0, syy = 0, sxy = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            sxx += (x[i] - mx) * (x[i] - mx);
            syy += (y[i] - my) * (y[i] - my);
            sxy += (x[i] - mx) * (y[i] - my);
        }
        const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
        double deviation = 0;
        for (std::size_t i = 0; i < x.size(); ++i)
            deviation = std::max(deviation, std::abs(-(x[i] - mx) * std::sin(angle) + (y[i] - my) * std::cos(angle)));
        CHECK(deviation < 0.02 * h.flat_m());
    }
}

TEST_CASE("tissue: a run continued from its state goes on bit for bit, and 1, 2, 3 threads give one state hash") {
    // The rings, the cells' fluids and the bonds must all survive a state file (the bonds in the lamella
    // effect's own state), and the per-cell loops and the pair pass must not depend on the thread count.
    auto scene = [](int threads) {
        Scene s = loadScene(std::string(CELLSIM_SCENE_DIR) + "/tissue_fresh.toml");
        applyOverride(s, "tissue.rings=1");
        applyOverride(s, "numerics.threads=" + std::to_string(threads));
        return s;
    };
    auto runTo = [](Runner& r, double t_s) {
        while (r.sim().world().time_s < t_s && r.advance(RunTarget{t_s, false})) {
        }
    };
    Runner whole(scene(1));
    runTo(whole, 4e-6);
    Runner copy(scene(1));
    copy.loadCapture(whole.capture(), "a capture");
    runTo(whole, 8e-6);
    runTo(copy, 8e-6);
    REQUIRE(whole.sim().world().step > 500);
    CHECK(copy.sim().world().step == whole.sim().world().step);
    CHECK(copy.sim().stateHash() == whole.sim().stateHash());
    for (int threads : {2, 3}) {
        Runner r(scene(threads));
        REQUIRE(r.sim().threads() == threads);
        runTo(r, 8e-6);
        CHECK(r.sim().stateHash() == whole.sim().stateHash());
    }
}
