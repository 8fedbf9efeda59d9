// The accuracy study: the shepard_density effect (MODEL §2.7 option 2) on hand-made configurations, the
// accuracy presets (engine/presets.*), and `cellsim bench accuracy --quick` end to end.
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <numbers>
#include <regex>
#include <thread>
#include <sys/wait.h>

#include "engine/core/input_error.hpp"
#include "engine/scene/presets.hpp"
#include "engine/scene/scene.hpp"
#include "engine/step/simulation.hpp"
#include "engine/study/sweep.hpp"
#include "test_support.hpp"
#include "si_approx.hpp"

using namespace cellsim;
using cellsim::test::rel;

namespace {

constexpr double kRho0 = 1000.0, kH = 100e-6, kSpacing = 5e-6;

// The quartic written out again here (MODEL §2.8), so the hand values do not depend on engine/core/kernel.hpp.
double quarticW(double r, double h) {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    return 15.0 / (7.0 * std::numbers::pi * h * h) *
           (2.0 / 3.0 - 9.0 / 8.0 * q * q + 19.0 / 24.0 * q * q * q - 5.0 / 32.0 * q * q * q * q);
}

// An n x n square lattice of spacing `spacing` at rest density: masses rho0 Delta^2 H (MODEL §1.4), h = 1.2 Delta.
World lattice(int n, double spacing, double rho) {
    World w;
    w.height_m = kH;
    w.rest_density_kg_m3 = kRho0;
    w.smoothing_length_m = 1.2 * kSpacing;  // h of the uncompressed lattice, also when `spacing` is smaller
    w.kernel = KernelType::Quartic;
    test::resizeFluid(w, static_cast<std::size_t>(n * n), kRho0 * kSpacing * kSpacing * kH, rho);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            w.fluid.x[static_cast<std::size_t>(i * n + j)] = i * spacing;
            w.fluid.y[static_cast<std::size_t>(i * n + j)] = j * spacing;
        }
    test::allFluidPairs(w);
    return w;
}

void shepardPass(World& w, int interval = 1) {
    auto e = test::makeEffect("shepard_density", {{"interval_steps", interval}});
    e->configure(w);
    CHECK(w.request.kernel_values);  // it needs W itself
    CHECK(w.request.fluid_pairs);
    e->run(Phase::Density, w);
}

// Plain summation density sum_b mu_b W_ab (b = a included) [kg m^-3].
double plainSummation(const World& w, std::size_t a) {
    double s = 0;
    for (std::size_t b = 0; b < w.fluid.size(); ++b)
        s += w.fluid.mass[b] / kH *
             quarticW(std::hypot(w.fluid.x[a] - w.fluid.x[b], w.fluid.y[a] - w.fluid.y[b]), w.smoothing_length_m);
    return s;
}

int runCli(const std::string& args) {
    const int status = std::system((std::string(CELLSIM_BINARY) + " " + args).c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("shepard_density: a uniform lattice keeps rho0 at every particle, edges included") {
    World w = lattice(15, kSpacing, kRho0);
    const std::size_t centre = 7 * 15 + 7, corner = 0, edge = 7;
    // Plain summation carries the kernel's partition-of-unity error inside (sum W Delta^2 = 1.0083 at
    // h = 1.2 Delta, MODEL §4.4.2) and the truncation at a free edge (MODEL §2.7: 0.5-0.7 rho0 at the curved
    // edge of the cell; on this lattice 0.79 on a straight side and 0.62 at a corner).
    CHECK(plainSummation(w, centre) / kRho0 == rel(1.0083, 1e-4));
    CHECK(plainSummation(w, edge) / kRho0 < 0.85);
    CHECK(plainSummation(w, corner) / kRho0 < 0.7);
    shepardPass(w);
    // The normalisation divides the same lattice sum out of numerator and denominator: with rho_b = rho0
    // the result is rho0 up to rounding, so 1e-12 (not the 0.8 % partition error) is the tolerance.
    for (std::size_t a = 0; a < w.fluid.size(); ++a) {
        REQUIRE(w.fluid.rho_pred[a] == rel(kRho0, 1e-12));
        REQUIRE(w.fluid.rho[a] == rel(kRho0, 1e-12));
    }
    // A uniform field is a fixed point of any weighted mean, so a pass that does nothing passes the above; a
    // single denser particle shows the pass runs: its excess is shared with its neighbours, by hand
    //   rho_a = sum_b mu_b W_ab / sum_b (mu_b/rho_b) W_ab,  rho_b = rho0 except rho_centre = 1.01 rho0.
    World p = lattice(15, kSpacing, kRho0);
    p.fluid.rho_pred[centre] = p.fluid.rho[centre] = 1.01 * kRho0;
    const std::size_t next = centre + 1;
    auto byHand = [&](std::size_t a) {
        double num = 0, den = 0;
        for (std::size_t b = 0; b < p.fluid.size(); ++b) {
            const double wab = quarticW(std::hypot(p.fluid.x[a] - p.fluid.x[b], p.fluid.y[a] - p.fluid.y[b]),
                                        p.smoothing_length_m);
            num += p.fluid.mass[b] / kH * wab;
            den += p.fluid.mass[b] / kH / p.fluid.rho_pred[b] * wab;
        }
        return num / den;
    };
    const double want_centre = byHand(centre), want_next = byHand(next);
    shepardPass(p);
    // Relative 1e-12: sums of ~20 terms. A no-op leaves 1010 and 1000 (0.5 % and 0.1 % off these).
    CHECK(p.fluid.rho_pred[centre] == rel(want_centre));
    CHECK(p.fluid.rho_pred[next] == rel(want_next));
    CHECK(want_centre < 1.01 * kRho0 - 1.0);
    CHECK(want_next > kRho0 + 0.5);
}

TEST_CASE("shepard_density: three particles against a hand computation") {
    World w;
    w.height_m = kH;
    w.rest_density_kg_m3 = kRho0;
    const double h = 6e-6;
    w.smoothing_length_m = h;
    w.kernel = KernelType::Quartic;
    test::resizeFluid(w, 3, 1e-12, kRho0);
    // a at the origin, b at 0.8 h, c at 1.5 h: pairs at q = 0.8, 1.5 and sqrt(0.8^2 + 1.5^2) = 1.7.
    w.fluid.x = {0.0, 0.8 * h, 0.0};
    w.fluid.y = {0.0, 0.0, 1.5 * h};
    w.fluid.mass = {1e-12, 2e-12, 1.5e-12};
    w.fluid.rho_pred = {1000.0, 1010.0, 990.0};
    w.fluid.rho = {999.0, 1011.0, 985.0};  // the half-step density, shifted by the same correction
    test::allFluidPairs(w);
    const double m[3] = {1e-12, 2e-12, 1.5e-12}, rho[3] = {1000.0, 1010.0, 990.0}, rho_half[3] = {999.0, 1011.0, 985.0};
    const double W[3][3] = {{quarticW(0, h), quarticW(0.8 * h, h), quarticW(1.5 * h, h)},
                            {quarticW(0.8 * h, h), quarticW(0, h), quarticW(1.7 * h, h)},
                            {quarticW(1.5 * h, h), quarticW(1.7 * h, h), quarticW(0, h)}};
    double expected[3];
    for (int a = 0; a < 3; ++a) {
        double num = 0, den = 0;
        for (int b = 0; b < 3; ++b) {
            num += m[b] / kH * W[a][b];
            den += m[b] / kH / rho[b] * W[a][b];
        }
        expected[a] = num / den;
    }
    // The hand values differ from the inputs by up to ~10 kg/m^3 (the neighbours' densities are mixed in),
    // so a 1e-12 match cannot come from leaving rho unchanged.
    CHECK(std::abs(expected[1] - rho[1]) > 1.0);
    shepardPass(w);
    for (int a = 0; a < 3; ++a) {
        CHECK(w.fluid.rho_pred[a] == rel(expected[a], 1e-12));
        // rho^(n-1/2) moves by the same amount as rho*, so the leapfrog carries the filtered value on.
        const double shift = expected[a] - rho[a];
        CHECK(w.fluid.rho[a] == rel(rho_half[a] + shift, 1e-12));
    }
}

TEST_CASE("shepard_density: a compressed lattice returns rho_b: the pass alone has no pressure response") {
    // MODEL §4.4.2 found a Shepard pass every step drives rho uniform and loses the pressure response. The
    // reason: sum mu_b W_ab = sum rho_b (mu_b/rho_b) W_ab, so the pass is a weighted mean of the rho_b. A
    // lattice compressed by 5 % in spacing (plain summation 10 % higher) with rho_b = rho0 stays at rho0.
    World w = lattice(15, 0.95 * kSpacing, kRho0);
    const std::size_t centre = 7 * 15 + 7;
    CHECK(plainSummation(w, centre) / kRho0 > 1.1);
    shepardPass(w);
    CHECK(w.fluid.rho_pred[centre] == rel(kRho0, 1e-12));
}

TEST_CASE("shepard_density: between passes it is the continuity equation, and the cadence is kept") {
    World w = lattice(9, kSpacing, kRho0);
    for (std::size_t a = 0; a < w.fluid.size(); ++a) {  // a smooth, non-uniform velocity field
        w.fluid.vx_pred[a] = 0.3 * std::sin(w.fluid.y[a] / 7e-6);
        w.fluid.vy_pred[a] = -0.2 * std::cos(w.fluid.x[a] / 5e-6);
        w.fluid.rho_pred[a] = w.fluid.rho[a] = kRho0 + 0.5 * static_cast<double>(a % 7);
    }
    World c = w;
    auto cont = test::makeEffect("continuity_density");
    cont->configure(c);
    test::runFluidPairPass(c);  // continuity_density's rate, summed as the stepper sums it
    w.step = 21;  // not a multiple of 20: no pass this step
    const std::vector<double> rho_before = w.fluid.rho_pred;
    shepardPass(w, 20);
    double scale = 0;
    for (double v : c.fluid.drho) scale = std::max(scale, std::abs(v));
    REQUIRE(scale > 0);
    for (std::size_t a = 0; a < w.fluid.size(); ++a) {
        CHECK(std::abs(w.fluid.drho[a] - c.fluid.drho[a]) <= 1e-14 * scale);  // round-off of the largest rate
        CHECK(w.fluid.rho_pred[a] == rho_before[a]);
    }
    w.step = 40;  // a multiple of 20: the pass runs and mixes the non-uniform densities
    std::fill(w.fluid.drho.begin(), w.fluid.drho.end(), 0.0);
    // The pass's value at particle 40 by hand: sum_b mu_b W_ab / sum_b (mu_b / rho_b) W_ab over the lattice.
    double num = 0, den = 0;
    for (std::size_t b = 0; b < w.fluid.size(); ++b) {
        const double wab = quarticW(std::hypot(w.fluid.x[40] - w.fluid.x[b], w.fluid.y[40] - w.fluid.y[b]),
                                    w.smoothing_length_m);
        num += w.fluid.mass[b] / kH * wab;
        den += w.fluid.mass[b] / kH / rho_before[b] * wab;
    }
    shepardPass(w, 20);
    // Relative 1e-12: sums of ~20 terms; the densities differ by up to 3 kg/m^3 (0.3 %), so a pass that does
    // not run, or skips the neighbours' densities, fails.
    CHECK(std::abs(num / den - rho_before[40]) > 0.1);
    CHECK(w.fluid.rho_pred[40] == rel(num / den));
    // The summation form skips the continuity rate (the density is held between passes).
    std::fill(w.fluid.drho.begin(), w.fluid.drho.end(), 0.0);
    auto sum = test::makeEffect("shepard_density", {{"interval_steps", 20}, {"form", 1}});
    sum->configure(w);
    w.step = 41;
    sum->run(Phase::Density, w);
    for (double v : w.fluid.drho) REQUIRE(v == 0.0);
}

TEST_CASE("resolution rule: fresh_cell at N_f = 4000 reproduces hard/fine.toml") {
    const Scene fresh = loadScene(CELLSIM_SCENE_DIR "/fresh_cell.toml");
    Scene s = fresh;
    for (const std::string& o : resolutionOverrides(fresh, 4000)) applyOverride(s, o);
    const Scene fine = loadScene(CELLSIM_SCENE_DIR "/hard/fine.toml");
    CHECK(s.table("geometry").integer("fluid_particles") == 4000);
    CHECK(s.table("geometry").integer("wall_beads") == fine.table("geometry").integer("wall_beads"));  // 283
    // fine.toml writes its contact constants to three digits: 0.5 % covers that rounding.
    for (const char* key : {"zero_force_distance_m", "cutoff_m", "strength_N"})
        CHECK(s.table("wall_fluid_contact").real(key) ==
              rel(fine.table("wall_fluid_contact").real(key), 5e-3));
    // A repulsive-only scene (r_c = r0, MODEL §4.4.1) stays repulsive-only; k_b scales with the bead count.
    const Scene dry = loadScene(CELLSIM_SCENE_DIR "/water_potential_drying.toml");
    Scene d = dry;
    for (const std::string& o : resolutionOverrides(dry, 2000)) applyOverride(d, o);
    CHECK(d.table("wall_fluid_contact").real("cutoff_m") ==
          rel(d.table("wall_fluid_contact").real("zero_force_distance_m"), 1e-5));
    CHECK(d.table("wall_bending").real("stiffness_N_m_rad") ==
          rel(2.0 * dry.table("wall_bending").real("stiffness_N_m_rad"), 1e-5));
    CHECK(d.table("geometry").integer("wall_beads") == 200);
}

TEST_CASE("presets apply to the fresh cell and to the drying scene, and a simulation accepts them") {
    REQUIRE(presets().size() == 3);
    for (const char* scene : {"/fresh_cell.toml", "/water_potential_drying.toml"}) {
        for (const Preset& p : presets()) {
            CAPTURE(p.name);
            Scene s = loadScene(std::string(CELLSIM_SCENE_DIR) + scene);
            applyPreset(s, p.name);
            CHECK(s.table("geometry").integer("fluid_particles") == p.fluid_particles);
            CHECK(s.table("geometry").integer("wall_beads") ==
                  static_cast<int>(std::lround(100.0 * std::sqrt(p.fluid_particles / 500.0))));
            if (!p.density_effect.empty()) CHECK(s.hasEffect(p.density_effect));
            const Simulation sim(s);  // the time-step guard accepts it (MODEL §5.3)
            CHECK(sim.world().fluid.size() >= static_cast<std::size_t>(p.fluid_particles));
            CHECK(sim.world().dt_s <= sim.stepBudget().limit_s);
        }
    }
}

TEST_CASE("presets: ordered along the Pareto front, measured numbers present") {
    // They were picked from the measured front, so each costs more than the one before and is no less
    // accurate; a preset edited out of that order (or left without its measurement) fails here.
    const auto& ps = presets();
    auto worst = [](const Preset& p) {
        return std::max({p.expected.turgor_pct, p.expected.young_laplace_pct, p.expected.hoop_strain_pct,
                         p.expected.dried_moisture_pct, p.expected.dried_area_pct});
    };
    CHECK(ps[0].name == "classroom");
    CHECK(ps[1].name == "balanced");
    CHECK(ps[2].name == "publication");
    for (std::size_t i = 0; i < ps.size(); ++i) {
        CAPTURE(ps[i].name);
        CHECK(ps[i].cost.wall_s_per_sim_us > 0);
        CHECK(ps[i].cost.wall_s_to_steady > 0);
        CHECK(worst(ps[i]) > 0);
        if (i > 0) {
            CHECK(ps[i].cost.wall_s_per_sim_us > ps[i - 1].cost.wall_s_per_sim_us);
            CHECK(worst(ps[i]) <= worst(ps[i - 1]));
        }
    }
}

TEST_CASE("an unknown preset is refused with the valid names") {
    CHECK(findPreset("fast") == nullptr);
    REQUIRE(findPreset("balanced") != nullptr);
    Scene s = loadScene(CELLSIM_SCENE_DIR "/fresh_cell.toml");
    try {
        applyPreset(s, "fast");
        FAIL("expected InputError");
    } catch (const InputError& e) {
        const std::string m = e.what();
        CHECK(m.find("'fast'") != std::string::npos);
        for (const char* n : {"classroom", "balanced", "publication"}) CHECK(m.find(n) != std::string::npos);
    }
    CHECK_THROWS_AS(useDensityEffect(s, "summation_density"), InputError);
}

TEST_CASE("cellsim bench accuracy --quick: a CSV with the expected columns and two rows") {
    namespace fs = std::filesystem;
    const fs::path out = fs::path(CELLSIM_TEST_OUTPUT_DIR) / "bench_quick";
    fs::remove_all(out);
    const auto t0 = std::chrono::steady_clock::now();
    const int status = runCli("bench accuracy --quick --out " + out.string() + " > " + out.string() + ".log 2>&1");
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    MESSAGE("bench accuracy --quick took " << wall_s << " s wall (CI budget: a minute)");
    REQUIRE(status == 0);
    const CsvTable t = readCsv((out / "accuracy.csv").string());
    for (const char* c : {"group", "label", "fluid_particles", "wall_beads", "spacing_m", "kernel", "density",
                          "dt_fraction", "dt_s", "dt_limit_s", "turgor_Pa", "young_laplace_Pa", "hoop_strain",
                          "err_turgor_pct", "err_young_laplace_pct", "err_hoop_strain_pct", "err_dried_X_pct",
                          "err_area_vs_finest_pct", "err_turgor_vs_finest_pct", "err_dried_area_vs_finest_pct",
                          "worst_error_pct", "wall_s_per_sim_us", "wall_s_to_steady", "particle_steps_per_s",
                          "wall_s_total", "pareto"}) {
        CAPTURE(c);
        CHECK(t.column(c) >= 0);
    }
    REQUIRE(t.rows.size() == 2);
    auto at = [&](std::size_t r, const char* c) { return t.rows[r][static_cast<std::size_t>(t.column(c))]; };
    CHECK(at(0, "fluid_particles_requested") == 125);
    CHECK(at(1, "fluid_particles_requested") == 250);
    for (std::size_t r = 0; r < 2; ++r) {
        CAPTURE(r);
        CHECK(at(r, "fluid_particles") >= at(r, "fluid_particles_requested"));
        // N_w = 100 sqrt(N_f / 500): 50 and 71 beads.
        CHECK(at(r, "wall_beads") == std::lround(100.0 * std::sqrt(at(r, "fluid_particles_requested") / 500.0)));
        CHECK(at(r, "dt_s") == rel(0.75 * at(r, "dt_limit_s"), 1e-3));
        // The flux law drives the interior turgor to -Pi (docs/validation.md: within 1 % at steady state).
        CHECK(std::abs(at(r, "err_turgor_pct")) < 1.0);
        CHECK(std::isfinite(at(r, "err_hoop_strain_pct")));
        CHECK(at(r, "wall_s_per_sim_us") > 0);
        CHECK(std::isnan(at(r, "err_dried_X_pct")));  // --quick runs the fresh cell only
        // The values behind the errors: the steady turgor -Pi = 300 kPa (the flux law, 1 %), its error column
        // computed from it (printed digits: 1e-3 percentage points), and an inflated wall (hoop strain of the
        // fresh cell 1.2 %, MODEL §7.1; these coarse cells within a third of it: an uninflated wall gives 0).
        CHECK(at(r, "turgor_Pa") == rel(300e3, 0.01));
        CHECK(std::abs(at(r, "err_turgor_pct") - 100 * (at(r, "turgor_Pa") / 300e3 - 1)) < 1e-3);
        CHECK(at(r, "hoop_strain") == rel(0.012, 0.33));
        CHECK(at(r, "dt_limit_s") > 1e-9);
    }
    // The finer of the two is the reference: the coarse run has an error against it, the reference none.
    CHECK(std::isfinite(at(0, "err_area_vs_finest_pct")));
    CHECK(std::isnan(at(1, "err_area_vs_finest_pct")));
    CHECK(fs::exists(out / "pareto.gp"));
}

namespace {
std::string readText(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}
}  // namespace

TEST_CASE("a scene file's preset key applies the preset as applyPreset does, an unknown one names line and choices") {
    const std::string path = CELLSIM_SCENE_DIR "/fresh_cell.toml";
    const std::string text = readText(path);
    // A top-level TOML key must precede the first [table], hence at the top.
    const Scene keyed = parseScene("preset = \"classroom\"\n" + text, "keyed.toml");
    Scene applied = loadScene(path);
    CHECK(applied.preset.empty());
    applyPreset(applied, "classroom");
    CHECK(keyed.preset == "classroom");
    CHECK(applied.preset == "classroom");
    for (const auto& [table, key] : std::vector<std::pair<std::string, std::string>>{
             {"geometry", "fluid_particles"}, {"geometry", "wall_beads"}, {"numerics", "dt_safety"},
             {"numerics", "dt_mode"}, {"wall_fluid_contact", "zero_force_distance_m"}, {"wall_fluid_contact", "strength_N"}}) {
        CAPTURE(table + "." + key);
        CHECK(keyed.table(table).real(key) == applied.table(table).real(key));
    }
    CHECK(keyed.table("geometry").integer("fluid_particles") == 250);
    try {
        parseScene("\n\npreset = \"fast\"\n" + text, "bad.toml");
        FAIL("expected InputError");
    } catch (const InputError& e) {
        const std::string m = e.what();
        CHECK(m.find("bad.toml:3:") != std::string::npos);  // file and line of the key
        CHECK(m.find("\"fast\"") != std::string::npos);
        for (const char* n : {"classroom", "balanced", "publication"}) CHECK(m.find(n) != std::string::npos);
    }
}

TEST_CASE("worstErrorPct is the largest of a preset's five measured errors") {
    for (const Preset& p : presets()) {
        CAPTURE(p.name);
        const PresetAccuracy& e = p.expected;
        double largest = 0;
        for (double v : {e.turgor_pct, e.young_laplace_pct, e.hoop_strain_pct, e.dried_moisture_pct, e.dried_area_pct})
            if (v > largest) largest = v;
        CHECK(worstErrorPct(p) == largest);
        CHECK(presetExpectation(p).find("expected error <=") != std::string::npos);
    }
}

TEST_CASE("cellsim run --preset prints the expected error, records the preset, and refuses an unknown name") {
    namespace fs = std::filesystem;
    const fs::path out = fs::path(CELLSIM_TEST_OUTPUT_DIR) / "run_preset";
    fs::remove_all(out);
    const fs::path log = out.string() + ".log";
    REQUIRE(runCli("run --scene fresh_cell --preset classroom --until 1e-7 --out " + out.string() + " 2> " +
                   log.string() + " > /dev/null") == 0);
    const std::string printed = readText(log);
    CHECK(printed.find("preset classroom: " + presetExpectation(requirePreset("classroom"))) != std::string::npos);
    CHECK(printed.find("256 fluid particles, 71 wall beads") != std::string::npos);  // the preset's resolution ran
    CHECK(readText(out / "summary.json").find("\"preset\": \"classroom\"") != std::string::npos);

    const fs::path bad = fs::path(CELLSIM_TEST_OUTPUT_DIR) / "run_preset_bad";
    fs::remove_all(bad);
    CHECK(runCli("run --scene fresh_cell --preset fast --until 1e-7 --out " + bad.string() + " 2> /dev/null") == 2);
    CHECK(!fs::exists(bad));  // bad input writes nothing
}

TEST_CASE("cellsim bench throughput --quick: one row per point and thread count, each consistent with its run") {
    namespace fs = std::filesystem;
    const fs::path out = fs::path(CELLSIM_TEST_OUTPUT_DIR) / "bench_throughput_quick";
    fs::remove_all(out);
    const fs::path results = out / "results";
    REQUIRE(runCli("bench throughput --quick --repeat 2 --out " + out.string() + " --results " + results.string() +
                   " --machine test-box > " + out.string() + ".log 2>&1") == 0);
    const CsvTable t = readCsv((out / "throughput.csv").string());
    REQUIRE(t.rows.size() == 4);
    {  // --results: the same rows under the machine's folder, each led by the machine's columns
        const CsvTable k = readCsv((results / "test-box" / "throughput.csv").string());
        REQUIRE(k.rows.size() == 4);
        REQUIRE(k.header.size() == t.header.size() + 5);
        CHECK(std::vector<std::string>(k.header.begin(), k.header.begin() + 5) ==
              std::vector<std::string>{"machine", "cpu_model", "logical_cpus", "date_utc", "commit"});
        for (std::size_t r = 0; r < 4; ++r) {
            CAPTURE(r);
            CHECK(k.text[r][0] == "test-box");
            CHECK(!k.text[r][1].empty());
            CHECK(k.rows[r][2] == std::thread::hardware_concurrency());
            CHECK(std::regex_match(k.text[r][3], std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")));
            CHECK(!k.text[r][4].empty());
            for (std::size_t c = 0; c < t.header.size(); ++c) CHECK(k.text[r][c + 5] == t.text[r][c]);
        }
    }
    auto at = [&](std::size_t r, const char* c) {
        REQUIRE(t.column(c) >= 0);
        return t.rows[r][static_cast<std::size_t>(t.column(c))];
    };
    const double steps[] = {1000, 1000, 200, 200}, threads[] = {1, 2, 1, 2};
    for (std::size_t r = 0; r < 4; ++r) {
        CAPTURE(r);
        CHECK(at(r, "steps") == steps[r]);
        CHECK(at(r, "threads") == threads[r]);
        CHECK(at(r, "n_fluid") == rel(r < 2 ? 500 : 2000, 0.02));  // the lattice's count
        // The columns follow from each other (printed to 6 digits, hence 1e-5): N_f steps / wall time, and
        // wall time over steps times active pairs.
        const double wall = at(r, "wall_s");
        REQUIRE(wall > 0);
        CHECK(at(r, "particle_steps_per_s") == rel(at(r, "n_fluid") * steps[r] / wall, 1e-5));
        CHECK(at(r, "ns_per_pair") ==
              rel(wall / (steps[r] * at(r, "fluid_pairs")) * 1e9, 1e-5));
        // A square lattice at h = 1.2 Delta has 20 neighbours within 2h (shells at 1, sqrt 2, 2, sqrt 5 Delta):
        // 10 pairs per particle inside, fewer at the edge (the settled fluid is ~1.5 % denser: no new shell).
        CHECK(at(r, "fluid_pairs") / at(r, "n_fluid") > 6);
        CHECK(at(r, "fluid_pairs") / at(r, "n_fluid") <= 10.2);
        double shares = 0;
        for (const char* c : {"share_predict", "share_neighbours", "share_density", "share_forces", "share_integrate",
                              "share_transport"})
            shares += at(r, c);
        CHECK(shares == rel(1.0, 1e-4));  // the phases cover the step
    }
    CHECK(at(0, "speedup") == 1.0);
    // Timings are printed, never asserted; a bad option is refused and writes nothing.
    const fs::path bad = fs::path(CELLSIM_TEST_OUTPUT_DIR) / "bench_throughput_bad";
    fs::remove_all(bad);
    CHECK(runCli("bench throughput --quick --repeat 0 --out " + bad.string() + " > /dev/null 2>&1") == 2);
    CHECK(!fs::exists(bad));
}
