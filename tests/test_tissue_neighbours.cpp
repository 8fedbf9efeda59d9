// The neighbour search of a tissue against brute force: the wall pairs found through the bead grid are the
// pairs a loop over all bead pairs finds, in the same order, and the near-wall flags (some set at the build
// for the rest of the list's life) are the flags a test of every particle against every centre gives.
#include <doctest/doctest.h>

#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "engine/scene/scene.hpp"
#include "engine/scene/setup.hpp"
#include "engine/step/neighbour_search.hpp"
#include "engine/step/simulation.hpp"

using namespace cellsim;

namespace {

Scene tissueFresh(int rings) {
    Scene s = loadScene(std::string(CELLSIM_SCENE_DIR) + "/tissue_fresh.toml");
    applyOverride(s, "tissue.rings=" + std::to_string(rings));
    applyOverride(s, "numerics.threads=1");
    return s;
}

// Every non-bonded bead pair (k < l) closer than cutoff_m, in ascending (k, l): the list's definition.
std::vector<std::pair<std::uint32_t, std::uint32_t>> allWallPairs(const WallState& w, double cutoff_m) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
    for (std::size_t k = 0; k < w.size(); ++k)
        for (std::size_t l = k + 1; l < w.size(); ++l) {
            if (l == w.next(k) || k == w.next(l)) continue;
            const double dx = w.x[k] - w.x[l], dy = w.y[k] - w.y[l];
            if (dx * dx + dy * dy < cutoff_m * cutoff_m)
                out.emplace_back(static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(l));
        }
    return out;
}

}  // namespace

TEST_CASE("tissue neighbours: the wall pairs from the bead grid are every pair within the cutoff, in (k, l) order") {
    World world = buildWorld(tissueFresh(2));  // 19 cells, 1938 beads
    REQUIRE(world.wall.size() == 1938);
    world.request.wall_pairs = true;
    world.request.wall_cutoff_m = 4.6e-6;  // the rest spacing l0, as wall_wall_repulsion asks
    const double skin_m = 2e-6;
    // Crumpled walls: every bead moved by up to 6 um, so pairs form across rings and within them; then the
    // same beads squeezed into a tenth of the span, so the grid's cell count bound makes its cells coarser.
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> jitter(-6e-6, 6e-6);
    for (std::size_t k = 0; k < world.wall.size(); ++k) {
        world.wall.x[k] += jitter(rng);
        world.wall.y[k] += jitter(rng);
    }
    for (const double squeeze : {1.0, 0.1, 0.001}) {
        CAPTURE(squeeze);
        World w = world;
        for (std::size_t k = 0; k < w.wall.size(); ++k) {
            w.wall.x[k] *= squeeze;
            w.wall.y[k] *= squeeze;
        }
        for (std::size_t a = 0; a < w.fluid.size(); ++a) {  // the fluid inside the same box
            w.fluid.x[a] *= squeeze;
            w.fluid.y[a] *= squeeze;
        }
        NeighbourSearch search(skin_m);
        search.update(w);
        const auto expected = allWallPairs(w.wall, w.request.wall_cutoff_m + skin_m);
        REQUIRE(expected.size() > 1000);
        REQUIRE(w.wall_pairs.k.size() == expected.size());
        std::size_t mismatches = 0;
        for (std::size_t q = 0; q < expected.size(); ++q)
            mismatches += w.wall_pairs.k[q] != expected[q].first || w.wall_pairs.l[q] != expected[q].second;
        CHECK(mismatches == 0);
    }
}

TEST_CASE("tissue neighbours: near-wall flags equal a test of every particle against every bead and midpoint") {
    // 7 cells inflating (particles move, the list is rebuilt every few tens of steps); the flags of a step are
    // set from the positions the step began with (the predictor moves no particle).
    Simulation sim(tissueFresh(1));
    const World& w = sim.world();
    std::size_t checked = 0, flagged = 0;
    for (int step = 0; step < 400; ++step) {
        const std::vector<double> fx = w.fluid.x, fy = w.fluid.y, bx = w.wall.x, by = w.wall.y;
        sim.step();
        if (step % 20 != 19) continue;
        const double lim2 = 4.0 * w.smoothing_length_m * w.smoothing_length_m;
        std::size_t wrong = 0;
        for (std::size_t a = 0; a < fx.size(); ++a) {
            bool near = false;
            for (std::size_t k = 0; k < bx.size() && !near; ++k) {
                const std::size_t k1 = w.wall.next(k);
                const double cx[2] = {bx[k], 0.5 * (bx[k] + bx[k1])}, cy[2] = {by[k], 0.5 * (by[k] + by[k1])};
                for (int c = 0; c < 2; ++c) {
                    const double dx = fx[a] - cx[c], dy = fy[a] - cy[c];
                    near = near || dx * dx + dy * dy < lim2;
                }
            }
            wrong += near != (w.fluid.near_wall[a] != 0);
            flagged += near;
        }
        CHECK(wrong == 0);
        ++checked;
    }
    CHECK(checked == 20);
    CHECK(sim.neighbourRebuilds() > 3);  // the flags were checked across several builds of the list
    CHECK(flagged > 0);
}
