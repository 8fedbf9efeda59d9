// The dried tissue (TISSUE §T3 uniform mode, MODEL §4.4): tissue_dried's 7 cells dried with the single cell's
// recipe to mean X/X0 ~ 0.2. At every stage end each cell, measured as a cell of its own, meets the MODEL §4.4
// criteria (void fraction <= 5 %, no wall lobe under 10 particles, one fluid body, wall area = fluid area plus gap
// layer), holds the fixed-solute moisture, and has no fluid of another cell inside its ring; at every sample no
// ring crosses another; the health monitors stay green over the whole run.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/core/cell_view.hpp"
#include "engine/core/diagnostics.hpp"
#include "engine/core/geometry.hpp"
#include "engine/core/ring_crossing.hpp"
#include "engine/core/shape_metrics.hpp"
#include "engine/run/runner.hpp"
#include "engine/scene/scene.hpp"
#include "si_approx.hpp"

using namespace cellsim;
using cellsim::test::rel;

namespace {

// Fluid particles of other cells that lie inside ring c.
std::size_t foreignFluidIn(const World& w, std::size_t c) {
    const std::vector<double> x(w.wall.x.begin() + static_cast<std::ptrdiff_t>(w.wall.ringBegin(c)),
                                w.wall.x.begin() + static_cast<std::ptrdiff_t>(w.wall.ringEnd(c)));
    const std::vector<double> y(w.wall.y.begin() + static_cast<std::ptrdiff_t>(w.wall.ringBegin(c)),
                                w.wall.y.begin() + static_cast<std::ptrdiff_t>(w.wall.ringEnd(c)));
    const Polygon ring{x, y};
    std::size_t n = 0;
    for (std::size_t a = 0; a < w.fluid.size(); ++a)
        if ((a < w.fluid.cellBegin(c) || a >= w.fluid.cellEnd(c)) && pointInPolygon(ring, w.fluid.x[a], w.fluid.y[a])) ++n;
    return n;
}

struct StageCheck {
    std::vector<Measurements> fresh;  // each cell at the fresh reference
    std::vector<double> last_area_m2;
    double mean_x = 1;

    void atStageEnd(const World& w, const StageRecord& rec) {
        INFO("stage ", rec.index, ": ", rec.label);
        const std::vector<Measurements> cells = measureCells(w);
        REQUIRE(cells.size() == 7);
        if (rec.fresh_reference) fresh = cells;
        REQUIRE(fresh.size() == cells.size());
        if (last_area_m2.empty()) last_area_m2.assign(cells.size(), 1.0);
        double sum_x = 0;
        for (std::size_t c = 0; c < cells.size(); ++c) {
            INFO("cell ", c);
            const Measurements& m = cells[c];
            // Its own fluid inside its own ring, none of another cell's in it.
            CHECK(m.fluid_outside == 0);
            CHECK(foreignFluidIn(w, c) == 0);
            CHECK_FALSE(m.wall_self_intersects);
            // MODEL §4.4: void fraction <= 5 %, no lobe under 10 particles, one fluid body; wall polygon area =
            // fluid area + gap layer within 10 % (the single cell's bound, tests/test_drying.cpp; measured there
            // 0.93-1.0: the compressed edge layer and the contact standoff at low X, MODEL §4.4.2).
            const ShapeMetrics s = measureShape(cellWorld(w, c), w.contact_r0_m);
            CHECK(s.void_fraction <= 0.05);
            CHECK(s.min_lobe_particles >= 10);
            CHECK(s.fluid_pieces == 1);
            CHECK(s.area_balance == rel(1.0, 0.10));
            // Shrinks with every drying stage.
            CHECK(m.area_m2 < last_area_m2[c]);
            last_area_m2[c] = m.area_m2;
            const double x = m.mass_kg / fresh[c].mass_kg;
            sum_x += x;
            if (rec.index >= 2) {
                // Flaccid, fixed solute (van 't Hoff from the fresh state, Pi_ref = -300 kPa): X/X0 =
                // Pi_ref / (Psi_e - P_i) within 0.3 %, |Psi_c - Psi_e| < 1 kPa of the steady criterion at the
                // smallest Psi_e (0.5 MPa: 0.2 %) plus margin. The stages end at their time limit, 200 us after
                // the ramp; the water settles in ~15 us (MODEL §3.2 with the osmotic stiffness |Pi|).
                CHECK(x == rel(-300e3 / (m.external_Pa - m.turgor_Pa), 0.003));
            }
        }
        mean_x = sum_x / static_cast<double>(cells.size());
    }
};

}  // namespace

TEST_CASE("tissue_dried: 7 cells to mean X/X0 0.2, each cell sound (MODEL §4.4), no ring crossing, no foreign fluid") {
    Runner runner(loadScene(std::string(CELLSIM_SCENE_DIR) + "/tissue_dried.toml"));
    StageCheck check;
    std::size_t seen = 0, samples = 0, crossed = 0;
    auto newRecords = [&] {
        const auto& rec = runner.protocol().records();
        for (; seen < rec.size(); ++seen) check.atStageEnd(runner.sim().world(), rec[seen]);
    };
    while (runner.advance(RunTarget{-1, true})) {
        ++samples;
        if (!crossingRings(runner.sim().world()).empty()) ++crossed;
        newRecords();
    }
    REQUIRE_MESSAGE(runner.healthy(), runner.failure().message);
    newRecords();
    CHECK(seen == 5);
    CHECK(samples > 1000);
    CHECK(crossed == 0);  // at no sample does a ring cross another (TISSUE §T2)
    // Mean X/X0 at the end: Pi_ref / Psi_e = 0.2 at P ~ 0, within 0.02 (the per-cell law above holds to 1 %;
    // the cells' residual turgor of a few kPa moves X by < 0.005).
    CHECK(check.mean_x == rel(0.2, 0.1));
    // The health monitors stayed green over the whole run: every monitor's worst margin below its limit (1;
    // the flag monitors, finite / self-crossing / fluid outside, 0).
    const HealthRecord& h = runner.health();
    CHECK(h.checks > 0);
    for (int i = 0; i < kMonitorCount; ++i) {
        INFO(monitorName(static_cast<Monitor>(i)), " worst margin ", h.worst[static_cast<std::size_t>(i)]);
        CHECK(h.worst[static_cast<std::size_t>(i)] < 1.0);
    }
}
