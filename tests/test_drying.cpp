// The drying study (MODEL §4, §4.4): dried states are physically sound, the flaccid moisture follows fixed
// solute, the curves fall monotonically, wall contraction lowers the perimeter; the fit routine; a reduced
// sweep from the command line.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <sys/wait.h>

#include "engine/run/branched_sweep.hpp"
#include "reliability/spawn.hpp"
#include "engine/run/runner.hpp"
#include "engine/scene/scene.hpp"
#include "engine/study/sweep.hpp"
#include "test_support.hpp"
#include "si_approx.hpp"

using namespace cellsim;
using cellsim::test::rel;
namespace fs = std::filesystem;

namespace {

// Runs the first `keep` stages of a drying scene; returns the records of the sweep states.
std::vector<StageRecord> runStages(const std::string& name, std::size_t keep, bool& clean) {
    Scene scene = loadScene(std::string(CELLSIM_SCENE_DIR) + "/" + name + ".toml");
    scene.stages.resize(std::min(keep, scene.stages.size()));
    Runner runner(std::move(scene));
    clean = true;
    while (runner.advance(RunTarget{-1, true})) {
        const Measurements& m = runner.last();
        clean = clean && m.fluid_outside == 0 && !m.wall_self_intersects;
    }
    REQUIRE_MESSAGE(runner.healthy(), runner.failure().message);
    return runner.protocol().records();
}

}  // namespace

TEST_CASE("water_potential_drying down to X/X0 = 0.2: sound dried states and fixed-solute moisture") {
    bool clean = false;
    // Stages: fresh, -0.15, -0.3, -0.375, -0.5, -0.75, -1.0, -1.5 MPa (X/X0 ~ 0.2).
    const auto rec = runStages("water_potential_drying", 8, clean);
    REQUIRE(rec.size() == 8);
    CHECK(clean);  // no fluid outside the wall, no wall self-crossing at any measurement
    const Measurements& fresh = rec[0].end;
    double last_a = 2, last_d = 2;
    for (const StageRecord& r : rec) {
        INFO(r.label);
        CHECK(r.steady);
        const double x = r.end.mass_kg / fresh.mass_kg;
        // MODEL §4.4: void fraction <= 5 %, no lobe under 10 particles, one fluid body.
        CHECK(r.shape.void_fraction <= 0.05);
        CHECK(r.shape.min_lobe_particles >= 10);
        CHECK(r.shape.fluid_pieces == 1);
        // Wall polygon area = fluid area + gap layer within 10 % (the bound; measured 0.93-1.0).
        CHECK(r.shape.area_balance == rel(1.0, 0.10));
        // Monotonic shrinkage with the water.
        const double a = r.end.area_m2 / fresh.area_m2, d = r.end.d_eq_m / fresh.d_eq_m;
        CHECK(a < last_a);
        CHECK(d < last_d);
        last_a = a;
        last_d = d;
        // Without contraction the wall keeps its length: P/P0 >= 0.97 (the bound; measured 0.988).
        CHECK(r.end.perimeter_m / fresh.perimeter_m >= 0.97);
        if (r.index >= 3) {
            // Flaccid branch, fixed solute: M/M0 = Pi_fresh / (Psi_e - P_T) within 1 % (steady criterion
            // |Psi_c - Psi_e| < 1 kPa is 0.1-0.2 % of these Psi_e).
            const double expected = -300e3 / (r.end.external_Pa - r.end.turgor_Pa);
            CHECK(x == rel(expected, 0.01));
        }
    }
}

TEST_CASE("contraction_drying: the perimeter falls with the moisture, by c_w (1 - X/X0)") {
    bool clean = false;
    const auto rec = runStages("contraction_drying", 6, clean);  // down to Psi_e = -0.75 MPa, X/X0 ~ 0.4
    CHECK(clean);
    const Measurements& fresh = rec[0].end;
    double last_p = 2;
    for (std::size_t i = 3; i < rec.size(); ++i) {
        const double x = rec[i].end.mass_kg / fresh.mass_kg, p = rec[i].end.perimeter_m / fresh.perimeter_m;
        INFO(rec[i].label, " X/X0 = ", x, " P/P0 = ", p);
        CHECK(p < last_p);
        last_p = p;
        // The wall warps without stretching: P/P0 ~ 0.988 [1 - 0.364 (1 - X/X0)] (MODEL §4.4.2, three digits
        // there); 2 % allows the small elastic strain left at these states.
        CHECK(p == rel(0.988 * (1 - 0.364 * (1 - x)), 0.02));
        CHECK(rec[i].shape.void_fraction <= 0.05);
    }
}

TEST_CASE("drying accelerators: wall mass x 2, c_d 3e4 and dt 0.75 of the limit keep the plain run's steady states") {
    // water_potential_drying reduced to fresh, Psi_e = -0.15 MPa (turgid) and -0.75 MPa (flaccid, X/X0 ~ 0.4),
    // as shipped (wall_mass_scaling x 2, dt_s cap 2e-8 so the wall limit x sqrt 2 is followed, settling damping
    // 3e4 1/s) against the plain physical run: the scene's wall mass, dt <= the seed's 5e-9 s, no settling
    // damping. A steady state is a force and water-potential balance (MODEL §6.3) with no mass or damping in
    // it, so the accelerated states must equal the plain ones within the settling scatter; 0.5 % is the
    // performance issue's bound, a quarter of the +-2 % history scatter of MODEL §0.4 P2 (measured: <= 0.1 %).
    // Compared: area, moisture, perimeter, interior turgor. Not the Feret diameter: the fold pattern of a flaccid wall is
    // selected by round-off (+-0.1 D0 between bit-different runs, docs/performance.md), so it is no test of
    // an accelerator. Turgor of the flaccid state is compared absolutely (it is ~0, a ratio means nothing):
    // within 0.5 % of the fresh turgor (1.5 kPa), the steady test's own |Psi_c - Psi_e| < 1 kPa plus margin.
    struct Run {
        std::vector<StageRecord> rec;
        std::uint64_t steps = 0;
    };
    auto run = [](const std::vector<std::string>& overrides) {
        Scene scene = loadScene(std::string(CELLSIM_SCENE_DIR) + "/water_potential_drying.toml");
        for (const auto& o : overrides) applyOverride(scene, o);
        // Stage 0 fresh, 1 Psi_e = -0.15 MPa (switches on van 't Hoff and h following the mass), 5 -0.75 MPa.
        scene.stages = {scene.stages[0], scene.stages[1], scene.stages[5]};
        Runner runner(std::move(scene));
        while (runner.advance(RunTarget{-1, true})) {
        }
        REQUIRE_MESSAGE(runner.healthy(), runner.failure().message);
        return Run{runner.protocol().records(), runner.sim().world().step};
    };
    const Run plain = run({"wall_mass_scaling.factor=1", "numerics.dt_s=5e-9", "settling_damping.rate_per_s=0"});
    const Run fast = run({});
    REQUIRE(plain.rec.size() == 3);
    REQUIRE(fast.rec.size() == 3);
    const Measurements& p0 = plain.rec[0].end;
    const Measurements& f0 = fast.rec[0].end;
    for (std::size_t i = 0; i < 3; ++i) {
        const Measurements& p = plain.rec[i].end;
        const Measurements& f = fast.rec[i].end;
        INFO(plain.rec[i].label);
        CHECK(fast.rec[i].steady);
        // Undamped, the flaccid wall's slow modes keep the kinetic energy above 1e-6 of the wall's (small)
        // elastic energy for the whole 1 ms stage limit (measured: 200k steps), so the plain flaccid state is
        // taken at that limit, 900 us after its ramp ended: its mass and area have long stopped moving (water
        // exchange time R / (2 Lp |Pi|) ~ 15 us: MODEL §3.2's tau with the osmotic stiffness |Pi| ~ 0.5 MPa
        // in place of the wall's, a flaccid wall having none), only the wall's residual ringing is left.
        if (i < 2) CHECK(plain.rec[i].steady);
        else CHECK(plain.rec[i].end_s - plain.rec[i].start_s == rel(1e-3, 1e-3));
        MESSAGE(plain.rec[i].label, ": A ", f.area_m2 / p.area_m2 - 1, ", X/X0 ",
                (f.mass_kg / f0.mass_kg) / (p.mass_kg / p0.mass_kg) - 1, ", P ", f.perimeter_m / p.perimeter_m - 1,
                ", turgor ", f.turgor_Pa - p.turgor_Pa, " Pa (", p.turgor_Pa, ")");
        CHECK(f.area_m2 == rel(p.area_m2, 0.005));
        CHECK(f.mass_kg == rel(p.mass_kg, 0.005));
        CHECK(f.mass_kg / f0.mass_kg == rel(p.mass_kg / p0.mass_kg, 0.005));
        CHECK(f.area_m2 / f0.area_m2 == rel(p.area_m2 / p0.area_m2, 0.005));
        CHECK(f.perimeter_m / f0.perimeter_m == rel(p.perimeter_m / p0.perimeter_m, 0.005));
        CHECK(std::abs(f.turgor_Pa - p.turgor_Pa) <= 0.005 * p0.turgor_Pa);
    }
    MESSAGE("steps: plain ", plain.steps, ", accelerated ", fast.steps);
    CHECK(fast.steps < plain.steps);
}

TEST_CASE("branched holds: the drying path leaving each state at water balance keeps the unbranched run's states") {
    // water_potential_drying reduced to fresh, Psi_e = -0.15 MPa (turgid), -0.75 MPa (flaccid, X/X0 ~ 0.4) and
    // -1.0 MPa, once as one unbranched path and once with branch_holds (engine/run/branched_sweep.hpp): the path
    // leaves -0.15 and -0.75 MPa at the first sample after the ramp with |Psi_c - Psi_e| < 1 kPa, so -0.75 and
    // -1.0 MPa start their ramps from a cell whose water balances but whose wall still settles.
    auto reduced = [](bool branched) {
        Scene scene = loadScene(std::string(CELLSIM_SCENE_DIR) + "/water_potential_drying.toml");
        applyOverride(scene, std::string("steady_state.branch_holds=") + (branched ? "true" : "false"));
        scene.stages = {scene.stages[0], scene.stages[1], scene.stages[5], scene.stages[6]};
        return scene;
    };
    Runner plain_run(reduced(false));
    while (plain_run.advance(RunTarget{-1, true})) {
    }
    REQUIRE_MESSAGE(plain_run.healthy(), plain_run.failure().message);
    const std::vector<StageRecord>& plain = plain_run.protocol().records();
    REQUIRE(plain.size() == 4);

    const Scene scene = reduced(true);
    REQUIRE(branchesHolds(scene));
    std::mutex mutex;
    std::vector<StageEnd> ends;
    const BranchedRunResult two = runBranched(scene, 2, [&](const StageEnd& e) {
        std::lock_guard<std::mutex> lock(mutex);
        ends.push_back(e);
    });
    const BranchedRunResult one = runBranched(scene, 1, [](const StageEnd&) {});
    REQUIRE(two.records.size() == 4);
    REQUIRE(ends.size() == 4);
    // Fresh and the last stage end on the path; the two states before a further one on branches.
    for (const StageEnd& e : ends) CHECK(e.on_branch == (e.record.index == 1 || e.record.index == 2));
    MESSAGE("steps: unbranched ", plain_run.sim().world().step, ", path ", two.path_steps, " + branches ",
            two.branch_steps);
    // Not asserted: that the path is shorter than the unbranched run. A flaccid hold ends when the wall's
    // folds stop rearranging (bursts of kinetic energy, docs/performance.md), so a stage begun from another
    // point of the path may take longer or shorter: here the path was 126 400 steps against 95 400.
    CHECK(two.branch_steps > 0);

    // Which thread ran what changes no bit: 1 and 2 threads give the same records.
    for (std::size_t i = 0; i < 4; ++i) {
        INFO(plain[i].label);
        CHECK(one.records[i].end.step == two.records[i].end.step);
        CHECK(one.records[i].end.mass_kg == two.records[i].end.mass_kg);
        CHECK(one.records[i].end.area_m2 == two.records[i].end.area_m2);
        CHECK(one.records[i].end.turgor_Pa == two.records[i].end.turgor_Pa);
    }
    // The captured end state is the recorded one: loaded into a run, it measures the record's mass and area.
    for (const StageEnd& e : ends) {
        Runner copy{Scene(scene)};
        copy.loadCapture(e.state, "test capture");
        CHECK(copy.last().mass_kg == e.record.end.mass_kg);
        CHECK(copy.last().area_m2 == e.record.end.area_m2);
    }
    // Stage -0.15 MPa starts from the same fresh state in both runs and is held on a copy of the run: a copy
    // goes on exactly as the original, so its state is the unbranched one to the bit.
    CHECK(two.records[1].end.step == plain[1].end.step);
    CHECK(two.records[1].end.mass_kg == plain[1].end.mass_kg);
    CHECK(two.records[1].end.turgor_Pa == plain[1].end.turgor_Pa);

    // The later states start from another point of the path: they agree within the steady states' own scatter.
    // Bounds: X/X0, A/A0, P/P0 0.5 % (the accelerators' bound above); the flaccid turgor, a few kPa held by the
    // folded wall's bending, within 1 % of the fresh turgor (3 kPa). Measured on the four drying sweeps
    // (docs/performance.md): branched against unbranched up to 0.32 % in X/X0, 0.38 % in A/A0, 0.02 % in P/P0,
    // 2.5 kPa in turgor; the unbranched run with c_d changed by one part in 10^6 moves the same states by up
    // to 0.21 %, 0.42 %, 0.06 % and 1.7 kPa: round-off selects the fold pattern, and the states with it.
    const Measurements& p0 = plain[0].end;
    const Measurements& b0 = two.records[0].end;
    for (std::size_t i = 1; i < 4; ++i) {
        const Measurements& p = plain[i].end;
        const Measurements& b = two.records[i].end;
        INFO(plain[i].label);
        CHECK(two.records[i].steady);
        MESSAGE(plain[i].label, ": X/X0 ", (b.mass_kg / b0.mass_kg) / (p.mass_kg / p0.mass_kg) - 1, ", A/A0 ",
                (b.area_m2 / b0.area_m2) / (p.area_m2 / p0.area_m2) - 1, ", P/P0 ",
                (b.perimeter_m / b0.perimeter_m) / (p.perimeter_m / p0.perimeter_m) - 1, ", turgor ",
                b.turgor_Pa - p.turgor_Pa, " Pa");
        CHECK(b.mass_kg / b0.mass_kg == rel(p.mass_kg / p0.mass_kg, 0.005));
        CHECK(b.area_m2 / b0.area_m2 == rel(p.area_m2 / p0.area_m2, 0.005));
        CHECK(b.perimeter_m / b0.perimeter_m == rel(p.perimeter_m / p0.perimeter_m, 0.005));
        CHECK(std::abs(b.turgor_Pa - p.turgor_Pa) <= 0.01 * p0.turgor_Pa);
        CHECK(two.records[i].shape.void_fraction <= 0.05);
    }
}

TEST_CASE("branched holds on worker threads: 1 and 2 jobs give the same records (small cell, also under TSan)") {
    // A cell of 100 particles, four stages of 20 us (5 us ramps), branching at the first sample after each ramp
    // (potential tolerance 1 MPa): short enough for ThreadSanitizer (.ci/run), where the path, a worker and the
    // callback run at once. The stages end at their time limit; what is compared is that the thread count
    // changes nothing.
    Scene scene = loadScene(std::string(CELLSIM_SCENE_DIR) + "/water_potential_drying.toml");
    for (const char* o : {"geometry.fluid_particles=100", "steady_state.potential_tolerance_Pa=1e6",
                          "steady_state.branch_holds=true", "numerics.threads=1"})
        applyOverride(scene, o);
    scene.stages = {scene.stages[0], scene.stages[1], scene.stages[5], scene.stages[6]};
    for (std::size_t i = 0; i < scene.stages.size(); ++i) {
        scene.stages[i].duration_s = 20e-6;
        if (i > 0) scene.stages[i].ramp_s = 5e-6;
    }
    std::mutex mutex;
    std::vector<std::size_t> on_branch;
    const BranchedRunResult two = runBranched(scene, 2, [&](const StageEnd& e) {
        std::lock_guard<std::mutex> lock(mutex);
        if (e.on_branch) on_branch.push_back(e.record.index);
    });
    const BranchedRunResult one = runBranched(scene, 1, [](const StageEnd&) {});
    std::sort(on_branch.begin(), on_branch.end());
    CHECK(on_branch == std::vector<std::size_t>{1, 2});
    REQUIRE(one.records.size() == 4);
    REQUIRE(two.records.size() == 4);
    CHECK(one.path_steps == two.path_steps);
    CHECK(one.branch_steps == two.branch_steps);
    for (std::size_t i = 0; i < 4; ++i) {
        CHECK(one.records[i].end.step == two.records[i].end.step);
        CHECK(one.records[i].end.mass_kg == two.records[i].end.mass_kg);
        CHECK(one.records[i].end.area_m2 == two.records[i].end.area_m2);
        CHECK(one.records[i].end.kinetic_J == two.records[i].end.kinetic_J);
    }
}

TEST_CASE("branched holds: a run that fails a health check stops naming its stage, with its last good state") {
    // The small cell of the test above with a Mach limit of 0.01 (1.4 m/s): the fresh cell's inflation moves
    // faster than that within microseconds, so the path fails in its first stage.
    Scene scene = loadScene(std::string(CELLSIM_SCENE_DIR) + "/water_potential_drying.toml");
    for (const char* o : {"geometry.fluid_particles=100", "steady_state.branch_holds=true", "health.max_mach=0.01"})
        applyOverride(scene, o);
    scene.stages.resize(2);
    bool threw = false;
    try {
        runBranched(scene, 2, [](const StageEnd&) {});
    } catch (const BranchedRunFailure& e) {
        threw = true;
        INFO(std::string(e.what()));
        CHECK(std::string(e.what()).find("stage 'fresh'") != std::string::npos);
        CHECK(std::string(e.what()).find("health check 'speed' failed") != std::string::npos);
        REQUIRE_FALSE(e.last_good.empty());
        Runner resumed{Scene(scene)};
        resumed.loadCapture(e.last_good, "last good state");  // a real state of that run: it loads
        CHECK(resumed.healthy());
    }
    CHECK(threw);
}

TEST_CASE("fitLine recovers an exact line, and R2 of noisy data") {
    const LineFit exact = fitLine({0.2, 0.4, 0.6, 1.0}, {0.55, 0.65, 0.75, 0.95});
    CHECK(exact.slope == rel(0.5));
    CHECK(exact.intercept == rel(0.45));
    CHECK(exact.r2 == rel(1.0));
    CHECK(exact.n == 4);
    // By hand, about the means (0.55, 0.55): S_xx = 0.45, S_xy = 0.39, S_yy = 0.37, so slope = 0.39/0.45,
    // intercept = 0.55 (1 - slope) and R2 = S_xy^2 / (S_xx S_yy) = 0.1521/0.1665 = 0.913514. Relative 1e-12: sums
    // of four terms; R2 = 1 (a fit that ignores the residuals) fails by 9 %.
    const LineFit noisy = fitLine({0.1, 0.4, 0.7, 1.0}, {0.2, 0.3, 0.8, 0.9});
    CHECK(noisy.slope == rel(0.39 / 0.45));
    CHECK(noisy.intercept == rel(0.55 * (1 - 0.39 / 0.45)));
    CHECK(noisy.r2 == rel(0.39 * 0.39 / (0.45 * 0.37)));
    const LineFit nan_skipped = fitLine({1.0, NAN, 0.5}, {1.0, 0.4, 0.5});
    CHECK(nan_skipped.n == 2);
    CHECK(nan_skipped.slope == rel(1.0));
}

TEST_CASE("cellsim sweep on a reduced 3-state scene writes figure4.csv, fits.csv, figure4.gp") {
    const fs::path out = cellsim::test::scratchPath("cellsim_sweep_test");
    fs::remove_all(out);
    const std::string cmd = std::string(CELLSIM_BINARY) + " sweep --scene " + CELLSIM_TEST_DATA +
                            "/sweep_reduced.toml --out " + out.string() + " > /dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    REQUIRE(WEXITSTATUS(status) == 0);
    const CsvTable t = readCsv((out / "figure4.csv").string());
    REQUIRE(t.rows.size() == 3);
    for (const char* c : {"X_over_X0", "A_over_A0", "Deq_over_D0", "Dferet_over_D0", "P_over_P0", "Phull_over_P0",
                          "fluid_area_over_A0", "void_fraction", "min_lobe_particles", "turgor_Pa", "osmotic_Pa",
                          "psi_ext_Pa", "roundness", "elongation", "compactness", "steps", "wall_s"})
        CHECK_MESSAGE(t.column(c) >= 0, c);
    auto at = [&](std::size_t row, const char* column) {
        return t.rows[row][static_cast<std::size_t>(t.column(column))];
    };
    // The fresh state is the reference of every ratio (written to 10 digits).
    CHECK(at(0, "X_over_X0") == rel(1.0, 1e-9));
    CHECK(at(0, "A_over_A0") == rel(1.0, 1e-9));
    CHECK(at(0, "Deq_over_D0") == rel(1.0, 1e-9));
    // The last state (Psi_e = -0.75 MPa) is flaccid: fixed solute gives X/X0 = Pi_fresh / (Psi_e - P_T) within
    // 1 % (MODEL §4.2 P2, as for the run in the first test of this file), near 0.40.
    CHECK(at(2, "X_over_X0") == rel(-300e3 / (at(2, "psi_ext_Pa") - at(2, "turgor_Pa")), 0.01));
    CHECK(at(2, "X_over_X0") == rel(0.40, 0.03));
    // The cell shrinks with the water: area and equivalent diameter fall state by state, below the fresh ones.
    CHECK(at(1, "A_over_A0") < 1.0);
    CHECK(at(2, "A_over_A0") < at(1, "A_over_A0"));
    CHECK(at(2, "Deq_over_D0") < at(1, "Deq_over_D0"));
    CHECK(at(1, "Deq_over_D0") < 1.0);
    const CsvTable fits = readCsv((out / "fits.csv").string());
    CHECK(fits.rows.size() >= 5);
    CHECK(fs::exists(out / "figure4.gp"));
    // The scene branches its middle state's hold; every stage's end state is written all the same.
    for (const char* f : {"stage_01.state", "stage_02.state", "stage_03.state", "stages.csv"})
        CHECK_MESSAGE(fs::exists(out / "states" / "00" / f), f);
    CHECK(fs::exists(out / "sweep_input.txt"));
    CHECK_FALSE(fs::exists(out / "PARTIAL"));
    // gnuplot is started with an argument vector: an --out with a quote and $(...) in its name is only a name.
    // (Through the shell string "cd '<out>' && gnuplot ..." the quotes cut the name and touch ran, in the
    // working folder.)
    const fs::path odd = out.parent_path() / (out.filename().string() + " q'$(touch pwned_by_out)'q");
    const fs::path pwned = fs::current_path() / "pwned_by_out";
    fs::remove_all(odd);
    fs::remove(pwned);
    const cellsim::test::Outcome merged = cellsim::test::runCellsim({"sweep", "--merge", out.string(), "--out", odd.string()}, 300);
    REQUIRE_MESSAGE(merged.status == 0, merged.output);
    CHECK(fs::exists(odd / "figure4.csv"));
    if (std::system("command -v gnuplot > /dev/null 2>&1") == 0)
        CHECK((fs::exists(odd / "figure4.png") && fs::file_size(odd / "figure4.png") > 1000));
    CHECK_FALSE(fs::exists(pwned));
    fs::remove_all(odd);
    fs::remove(pwned);
    fs::remove_all(out);
}
