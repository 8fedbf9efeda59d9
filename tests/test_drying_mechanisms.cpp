// The drying mechanisms beyond the seed (docs/drying.md): dry matter that keeps its volume (dry_solids), a
// prescribed turgor-moisture law (turgor_law) and a wall stiffness that changes with moisture
// (wall_stiffening), each against an independent law: mass balance, the P2 water-potential balance with the
// prescribed turgor, the neo-Hookean hoop strain with the changed modulus.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "engine/effects/effect.hpp"
#include "engine/run/runner.hpp"
#include "engine/scene/scene.hpp"
#include "engine/core/shape_metrics.hpp"
#include "engine/core/turgor.hpp"
#include "test_support.hpp"
#include "si_approx.hpp"

using namespace cellsim;
using cellsim::test::rel;

namespace {

Scene scene(const std::string& name) { return loadScene(std::string(CELLSIM_SCENE_DIR) + "/" + name + ".toml"); }

void set(Scene& s, const std::string& table, const std::string& key, double value) {
    ParamSet& ps = s.table(table);
    const int i = ps.indexOf(key);
    REQUIRE_MESSAGE(i >= 0, table, ".", key);
    ps.setNumber(i, value);
}

// Adds an effect the scene does not list, with its defaults.
void addEffect(Scene& s, const std::string& name) {
    const EffectInfo* info = findEffect(name);
    REQUIRE(info != nullptr);
    s.effects.push_back(name);
    s.tables[name] = ParamSet(name, &info->params);
}

struct Run {
    std::vector<StageRecord> records;
    bool clean = true;        // no fluid outside the wall, no self-crossing, at every measurement
    double max_balance = 0;   // water balance |M - M(0) - flux| / M
};

Run run(Scene s) {
    Runner runner(std::move(s));
    Run r;
    while (runner.advance(RunTarget{-1, true})) {
        const Measurements& m = runner.last();
        r.clean = r.clean && m.fluid_outside == 0 && !m.wall_self_intersects;
        r.max_balance = std::max(r.max_balance, m.water_balance_rel);
    }
    REQUIRE_MESSAGE(runner.healthy(), runner.failure().message);
    r.records = runner.protocol().records();
    return r;
}

double solidVolumeFraction(double wet_basis, double rho_s, double rho_w) {
    const double v = (1 - wet_basis) / wet_basis * rho_w / rho_s;
    return v / (1 + v);
}

}  // namespace

TEST_CASE("dry_solids: the dried area follows the mass balance A/A0 = phi_s + (1 - phi_s) X/X0") {
    // Reduced dry_solids_drying: inflate, fresh (dry matter declared), then -0.5 and -1.5 MPa (X/X0 ~ 0.6 and
    // 0.2), the first of them taking the -0.15 MPa stage's switches (solute fixed at the fresh water, h follows).
    Scene s = scene("dry_solids_drying");
    REQUIRE(s.stages.size() == 10);
    Stage minus_05 = s.stages[5];
    minus_05.changes.insert(minus_05.changes.begin(), s.stages[2].changes.begin(), s.stages[2].changes.end());
    s.stages = {s.stages[0], s.stages[1], minus_05, s.stages[8]};
    const Run r = run(std::move(s));
    REQUIRE(r.records.size() == 4);
    CHECK(r.clean);
    // The declaration moves nothing and the dry matter never crosses the wall: the whole fluid mass changes
    // only by the integrated water flux (rounding ~1e-16 per step, as for the water-only cell).
    CHECK(r.max_balance <= 1e-9);
    const double phi_s = solidVolumeFraction(0.8667, 1500, 1000);  // 0.0930
    const Measurements& fresh = r.records[1].end;
    double last_a = 2, last_d = 2;
    for (std::size_t i = 2; i < r.records.size(); ++i) {
        const StageRecord& rec = r.records[i];
        INFO(rec.label);
        CHECK(rec.steady);
        const double x = rec.end.mass_kg / fresh.mass_kg, a = rec.end.area_m2 / fresh.area_m2;
        // Monotonic shrinkage with the water; without contraction the wall keeps its length (P/P0 >= 0.97).
        const double d = rec.end.d_eq_m / fresh.d_eq_m;
        CHECK(a < last_a);
        CHECK(d < last_d);
        last_a = a;
        last_d = d;
        CHECK(rec.end.perimeter_m / fresh.perimeter_m >= 0.97);
        // X counts water: the fixed-solute law of P2 is unchanged (1 %, as for the water-only cell).
        CHECK(x == rel(-300e3 / (rec.end.external_Pa - rec.end.turgor_Pa), 0.01));
        // Mass balance of the content (flaccid, P ~ 0): A/A0 = phi_s + (1 - phi_s) X/X0, against the fresh cell
        // compressed by 300 kPa / K = 1.5 %. The wall polygon adds the wall-fluid gap layer, a near-constant
        // area because the wall keeps its length: +0.023 A0 at X/X0 = 0.2 in the water-only sweep (intercept
        // 0.024 of its fit). 0.035 bounds that layer; the dry matter adds 0.074 at X/X0 = 0.2, twice as much,
        // so a cell whose solids leave with the water fails here.
        const double law = (phi_s + (1 - phi_s) * x) * (1 + 300e3 / 20e6);
        CHECK(std::abs(a - law) <= 0.035);
        // The layer only adds area; -0.01 allows the +-1 % settling scatter of the area (MODEL §0.4 P2;
        // measured +0.001 at X/X0 = 0.6, +0.013 at 0.2).
        CHECK(a - law >= -0.01);
        // Sound: no voids, no lobes of a few particles, one body, wall area = fluid area + gap within 10 %.
        CHECK(rec.shape.void_fraction <= 0.05);
        CHECK(rec.shape.min_lobe_particles >= 10);
        CHECK(rec.shape.fluid_pieces == 1);
        CHECK(rec.shape.area_balance == rel(1.0, 0.10));
    }
}

TEST_CASE("turgor_law: the steady turgor follows P_T0 X/X0 and the moisture solves Psi_e = P_T0 X + Pi_ref/X") {
    Scene s = scene("water_potential_drying");
    addEffect(s, "turgor_law");
    set(s, "turgor_law", "enabled", 0);
    set(s, "turgor_law", "law", 1);  // linear
    // Fresh, then -0.5 MPa with the -0.15 MPa stage's switches (van 't Hoff, h) and the law switched on.
    Stage minus_05 = s.stages[4];
    minus_05.changes.insert(minus_05.changes.begin(), s.stages[1].changes.begin(), s.stages[1].changes.end());
    minus_05.changes.push_back({"turgor_law", "enabled", 1});
    s.stages = {s.stages[0], minus_05};
    const Run r = run(std::move(s));
    REQUIRE(r.records.size() == 2);
    CHECK(r.clean);
    const Measurements& fresh = r.records[0].end;
    for (std::size_t i = 1; i < r.records.size(); ++i) {
        const StageRecord& rec = r.records[i];
        INFO(rec.label);
        CHECK(rec.steady);
        const double x = rec.end.mass_kg / fresh.mass_kg, psi = rec.end.external_Pa;
        // Psi_e = P0 x - 300 kPa / x  ->  P0 x^2 - Psi_e x - 300 kPa = 0 (P0 = 300 kPa).
        const double p0 = 300e3, root = (psi + std::sqrt(psi * psi + 4 * p0 * 300e3)) / (2 * p0);
        // The flux law closes to the 1 kPa steady tolerance (0.2 % of this Psi_e): 1 %.
        CHECK(x == rel(root, 0.01));
        // The controller holds the interior turgor on the law; its residual enters Psi_c directly, which the
        // steady test holds within 1 kPa of Psi_e: 1 kPa (measured 12 Pa).
        CHECK(std::abs(rec.end.turgor_Pa - p0 * x) <= 1e3);
    }
    // -0.5 MPa without the law is flaccid at X/X0 = 0.6; with it the cell keeps 140 kPa and holds less water.
    CHECK(r.records[1].end.turgor_Pa > 100e3);
}

TEST_CASE("wall_stiffening: the hoop strain at the fresh turgor follows the changed modulus") {
    Scene s = scene("fresh_cell");
    addEffect(s, "wall_stiffening");
    // beta = 1 against a reference water mass twice the fresh one (1.836e-9 kg measured, MODEL §0.4 P6): at the
    // end X/X0 ~ 0.5, so G is ~1.5 x 80 MPa while the turgor still settles at -Pi = 300 kPa.
    set(s, "wall_stiffening", "stiffening_coefficient", 1.0);
    set(s, "wall_stiffening", "reference_mass_kg", 2 * 1.836e-9);
    const Run r = run(std::move(s));
    REQUIRE(r.records.size() == 1);
    const Measurements& m = r.records[0].end;
    CHECK(r.records[0].steady);
    const double factor = 1 + 1.0 * (1 - m.mass_kg / (2 * 1.836e-9));
    CHECK(factor == rel(1.5, 0.02));
    // Neo-Hookean plane strain, G' t (lambda - lambda^-3) = P R0 lambda: lambda = (1 - P R0/(G' t))^(-1/4).
    const double strain = std::pow(1 - m.turgor_Pa * 75e-6 / (80e6 * factor * 6e-6), -0.25) - 1;
    // +-3 % covers the P2 settling scatter, as in the fresh_cell test; the unchanged modulus would give
    // 1.2085 %, 50 % above this, so a factor that does not reach the wall fails.
    CHECK(m.hoop_strain == rel(strain, 0.03));
    CHECK(m.turgor_Pa == rel(300e3, 0.01));
}

TEST_CASE("dry_solids declares phi_s of the content, and osmotic_transport then scales only the water share") {
    World w;
    w.dt_s = 5e-9;
    w.height_m = 1e-4;
    w.rest_density_kg_m3 = 1000;
    const double side = 10e-6;  // square wall, A_w = H * 40 um
    test::resizeWall(w, 4);
    w.wall.x = {0, side, side, 0};
    w.wall.y = {0, 0, side, side};
    test::resizeFluid(w, 2, 1e-10, 1000);
    w.fluid.pressure = {100e3, 100e3};
    auto solids = test::makeEffect("dry_solids");  // 86.67 % water, 1500 kg/m3, dissolved
    solids->configure(w);
    const double phi_s = solidVolumeFraction(0.8667, 1500, 1000);
    CHECK(phi_s == rel(0.0930, 1e-3));  // (0.1333/0.8667)(1000/1500) / (1 + that)
    REQUIRE(w.fluid.solid_mass.size() == 2);
    // Relative 1e-12 throughout: a few products and sums.
    CHECK(w.fluid.solid_mass[0] == rel(phi_s * 1e-10));
    CHECK(w.waterMass() == rel((1 - phi_s) * 2e-10));
    solids->configure(w);  // configure runs again on every parameter change: declared once only
    CHECK(w.waterMass() == rel((1 - phi_s) * 2e-10));
    auto transport = test::makeEffect("osmotic_transport");  // Pi = -300 kPa, Psi_e = 0: inflow
    transport->configure(w);
    transport->run(Phase::Transport, w);
    const double dm = 1000 * 5e-6 * (1e-4 * 4 * side) * (0 - 100e3 + 300e3) * 5e-9;
    CHECK(w.integrated_flux_kg == rel(dm));
    // Water share (1 - phi_s) 1e-10 grows by dM/M_w; the dry matter stays; rho follows the particle's mass.
    // dM/M_w = 1.1e-4: scaling the whole mass by 1 + dM/M_w instead of the water share puts 1e-5 more on the
    // particle (1e-5 relative), and 1 + dM/M (all the mass as the reference) 1e-5 less: both far outside 1e-12.
    const double water = (1 - phi_s) * 1e-10 * (1 + dm / ((1 - phi_s) * 2e-10));
    CHECK(w.fluid.solid_mass[0] == rel(phi_s * 1e-10));
    CHECK(w.fluid.mass[0] == rel(phi_s * 1e-10 + water));
    CHECK(w.fluid.rho[0] == rel(1000 * w.fluid.mass[0] / 1e-10));
    CHECK(w.waterMass() == rel((1 - phi_s) * 2e-10 + dm));
}

TEST_CASE("shape metrics: a round wall of short rest length has no necks, a pinched loop has one, empty or not") {
    // 100 beads on a circle of 30 um: bead spacing 1.88 um, so beads 3 apart are 5.7 um apart, less than
    // 2 r0 = 6 um, yet nothing is pinched (the state of a wall contracted to 0.4 of its length).
    World w;
    test::resizeWall(w, 100);
    for (std::size_t k = 0; k < 100; ++k) {
        const double t = 2 * std::numbers::pi * static_cast<double>(k) / 100;
        w.wall.x[k] = 30e-6 * std::cos(t);
        w.wall.y[k] = 30e-6 * std::sin(t);
    }
    test::resizeFluid(w, 1, 1e-12, 1000);
    const ShapeMetrics round = measureShape(w, 3e-6);
    CHECK(round.necks == 0);
    // Pinch beads 10 and 40 to 2 um apart at the centre: a neck (10, 40) enclosing the 30-bead upper side
    // (56 um of wall >= 6 r0). Beads 8-11, 9-12, 38-41, 39-42 also become necks (5.6 um apart, the path between
    // them runs down a 29 um spoke to the centre): thin slivers that hold no fluid.
    w.wall.x[10] = 1e-6;
    w.wall.y[10] = 0;
    w.wall.x[40] = -1e-6;
    w.wall.y[40] = 0;
    w.fluid.x[0] = 0;
    w.fluid.y[0] = 25e-6;  // the particle in the pinched-off side: a lobe of one particle (a petal)
    const ShapeMetrics petal = measureShape(w, 3e-6);
    CHECK(petal.necks == 5);
    CHECK(petal.min_lobe_particles == 1);
    CHECK(petal.empty_lobes == 4);
    w.fluid.y[0] = -25e-6;  // the particle on the other side: every lobe is an empty fold (a pleat)
    const ShapeMetrics pleat = measureShape(w, 3e-6);
    CHECK(pleat.necks == 5);
    CHECK(pleat.empty_lobes == 5);
    CHECK(pleat.min_lobe_particles == 1);  // no lobe holds fluid: the count stays at all particles (1)
}
