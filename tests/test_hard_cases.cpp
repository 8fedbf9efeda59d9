// Hard cases stay numerically stable (ctest -L hard): every scene in assets/scenes/hard runs (shortened
// where CI time needs it) with all health monitors green at every check. The report prints, per case, the
// steps run, the worst margin of each monitor (value / limit, < 1 is healthy) and the wall time.
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <sys/wait.h>

#include "engine/run/runner.hpp"
#include "engine/scene/scene.hpp"
#include "si_approx.hpp"
#include "test_support.hpp"

using namespace cellsim;
using cellsim::test::rel;

namespace {

struct Outcome {
    std::uint64_t steps = 0;
    double wall_s = 0;
    bool healthy = true;
    std::string failure;
    HealthRecord record;
    std::vector<StageRecord> stages;  // the protocol's records (stages that ended)
    Measurements last;                // the newest measurement
    double integrated_flux_kg = 0;
};

// Runs a hard scene to its protocol end, or for at most `until_s` of simulated time (the CI cut).
Outcome runHard(const std::string& name, double until_s = -1) {
    const auto t0 = std::chrono::steady_clock::now();
    Runner runner(loadScene(std::string(CELLSIM_SCENE_DIR) + "/hard/" + name + ".toml"));
    const RunTarget target{until_s, until_s < 0};
    while (runner.advance(target)) {
    }
    Outcome o;
    o.steps = runner.sim().world().step;
    o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    o.healthy = runner.healthy();
    o.failure = runner.failure().message;
    o.record = runner.health();
    o.stages = runner.protocol().records();
    o.last = runner.last();
    o.integrated_flux_kg = runner.sim().world().integrated_flux_kg;
    std::ostringstream m;
    m.precision(3);
    m << name << ": " << o.steps << " steps, " << o.wall_s << " s wall, worst margins:";
    for (int i = 0; i < kMonitorCount; ++i) m << " " << monitorName(static_cast<Monitor>(i)) << " " << o.record.worst[static_cast<std::size_t>(i)];
    MESSAGE(m.str());
    return o;
}

void checkGreen(const Outcome& o) {
    CHECK_MESSAGE(o.healthy, o.failure);
    CHECK(o.record.checks > 0);
    for (int i = 0; i < kMonitorCount; ++i) CHECK(o.record.worst[static_cast<std::size_t>(i)] <= 1.0);
}

}  // namespace

// A case that settles: its one stage ends steady with the interior turgor at Psi_e - Pi (Psi_e = 0 here). The
// flux law closes to the steady test's 1 kPa, 0.3 % of 300 kPa: 1 % (as the fresh_cell validation).
void checkSteadyTurgor(const Outcome& o, double turgor_Pa) {
    REQUIRE(o.stages.size() == 1);
    CHECK(o.stages[0].steady);
    CHECK(o.stages[0].end.turgor_Pa == rel(turgor_Pa, 0.01));
}

TEST_CASE("hard: high turgor (Pi = -1.5 MPa)") {
    const Outcome o = runHard("high_turgor");
    checkGreen(o);
    checkSteadyTurgor(o, 1.5e6);
}
TEST_CASE("hard: maximal permeability (Lp = 1e-4)") {
    const Outcome o = runHard("max_permeability");
    checkGreen(o);
    checkSteadyTurgor(o, 300e3);
}
TEST_CASE("hard: zero permeability") {
    const Outcome o = runHard("zero_permeability");
    checkGreen(o);
    // Sealed: no water crosses the wall, so the mass is the initial one (to the rounding of its sum) and the
    // unpressurised cell stays at turgor ~0: the contact layer's few kPa (measured 4.6 kPa), against the
    // 300 kPa the open cell reaches.
    CHECK(o.integrated_flux_kg == 0.0);
    CHECK(o.last.water_balance_rel <= 1e-12);
    CHECK(std::abs(o.last.turgor_Pa) < 10e3);
}
TEST_CASE("hard: osmotic potential jumps -300 -> 0 -> -300 kPa") {
    const Outcome o = runHard("osmotic_jumps");
    checkGreen(o);
    // The water follows each jump: in at Pi = -300 kPa, out at Pi = 0 (the turgor now pushes it out), in again.
    REQUIRE(o.stages.size() == 3);
    CHECK(o.stages[0].end.turgor_Pa > 100e3);
    CHECK(o.stages[1].end.mass_kg < o.stages[0].end.mass_kg);
    CHECK(o.stages[1].end.turgor_Pa < o.stages[0].end.turgor_Pa);
    CHECK(o.stages[2].end.mass_kg > o.stages[1].end.mass_kg);
}
TEST_CASE("hard: coarse resolution (N_f = 100), 200 us") {
    const Outcome o = runHard("coarse", 200e-6);
    checkGreen(o);
    // Cut before its steady test ends the stage, but settled by then at -Pi = 300 kPa (measured 300.07 kPa):
    // 1 %, as for a steady stage.
    CHECK(o.last.turgor_Pa == rel(300e3, 0.01));
}
// The fine case costs ~0.4 ms per step; CI runs its first 20 us (10^4 steps), the inflow transient.
TEST_CASE("hard: fine resolution (N_f = 4000), first 20 us") {
    const Outcome o = runHard("fine", 20e-6);
    checkGreen(o);
    // Inflating: water has come in (the flux integral is the mass gained) and raised the turgor.
    CHECK(o.integrated_flux_kg > 0);
    CHECK(o.last.turgor_Pa > 10e3);
    CHECK(o.last.turgor_Pa < 300e3);
}
TEST_CASE("hard: dt at 95 % of the stability limit") {
    const Outcome o = runHard("dt_near_limit");
    checkGreen(o);
    checkSteadyTurgor(o, 300e3);
}
// 10^6 steps take about a minute here; CI runs 2 x 10^5 (1 ms), the full run is `cellsim run --scene
// hard/long_run --steady` (docs/hard_cases.md).
TEST_CASE("hard: long run, first 2e5 steps") {
    const Outcome o = runHard("long_run", 1e-3);
    checkGreen(o);
    CHECK(o.last.turgor_Pa == rel(300e3, 0.01));  // long inflated by then, and held
}
TEST_CASE("hard: stiff (beam) bending wall") {
    const Outcome o = runHard("stiff_bending");
    checkGreen(o);
    checkSteadyTurgor(o, 300e3);
}
TEST_CASE("hard: fluid seeded touching the wall") {
    const Outcome o = runHard("touching_wall");
    checkGreen(o);
    checkSteadyTurgor(o, 300e3);
}
TEST_CASE("hard: plates at 5x the speed of compression_fresh to a gap of 10 % of D0, and released") {
    checkGreen(runHard("compression_deep"));
}
TEST_CASE("hard: extreme drying to X/X0 = 0.15") {
    const Outcome o = runHard("extreme_drying");
    checkGreen(o);
    // The last state (Psi_e = -2 MPa) is flaccid with fixed solute: X/X0 = Pi_fresh / (Psi_e - P_T) within 1 %
    // (MODEL §4.2 P2), near 0.15; X/X0 against the fresh stage's mass.
    REQUIRE(o.stages.size() >= 2);
    const Measurements& fresh = o.stages.front().end;
    const Measurements& dry = o.stages.back().end;
    const double x = dry.mass_kg / fresh.mass_kg;
    CHECK(x == rel(-300e3 / (dry.external_Pa - dry.turgor_Pa), 0.01));
    CHECK(x == rel(0.15, 0.05));
    CHECK(dry.area_m2 < 0.5 * fresh.area_m2);
}

TEST_CASE("hard: random live changes of Pi, Lp and Psi_e every 50 steps for 1e5 steps stay stable") {
    // The app's default scene (the drying recipe), its protocol replaced by one long stage so that only the
    // random changes drive it. Pi in [-1.5 MPa, 0] and Psi_e in [-1 MPa, 0] span the classroom presets and
    // the hard cases; Lp spans 1e-12 ... 1e-4 and beyond: values outside a parameter's range (Lp > 1e-4,
    // Pi > 0, Psi_e > 0) must be clamped, never accepted.
    Scene scene = loadScene(std::string(CELLSIM_SCENE_DIR) + "/drying_cell.toml");
    scene.stages = {Stage{"random changes", {}, 0.0, false, 1.0, false}};
    Runner runner(std::move(scene));
    Simulation& sim = runner.sim();
    std::mt19937 rng(12345);
    std::uniform_real_distribution<double> pi(-1.5e6, 1e5), lp_exp(-12, -3.5), psi(-1e6, 1e5);
    int clamped = 0;
    while (sim.world().step < 100000 && runner.healthy()) {
        const double t = sim.world().time_s + 50 * sim.world().dt_s;
        while (runner.advance(RunTarget{t, false})) {
        }
        // A value beyond a range's end is set to that end (Pi and Psi_e 0); one inside is taken as given. Lp
        // beyond 1e-4 is clamped to it, or further down to the largest the step integrates (the water exchange
        // limit), and then the note says so.
        const double want_pi = pi(rng), want_lp = std::pow(10.0, lp_exp(rng)), want_psi = psi(rng);
        clamped += !sim.setParameter("osmotic_transport", "osmotic_potential_Pa", want_pi).empty();
        const bool lp_clamped = !sim.setParameter("osmotic_transport", "permeability_m_Pa_s", want_lp).empty();
        clamped += lp_clamped;
        clamped += !sim.setParameter("osmotic_transport", "external_potential_Pa", want_psi).empty();
        const double lp = sim.parameter("osmotic_transport", "permeability_m_Pa_s");
        CHECK(lp <= std::min(want_lp, 1e-4));
        if (!lp_clamped) CHECK(lp == want_lp);
        CHECK(sim.parameter("osmotic_transport", "osmotic_potential_Pa") == std::min(want_pi, 0.0));
        CHECK(sim.parameter("osmotic_transport", "external_potential_Pa") == std::min(want_psi, 0.0));
    }
    CHECK_MESSAGE(runner.healthy(), runner.failure().message);
    CHECK(sim.world().step >= 100000);
    CHECK(clamped > 0);  // the generator does leave the ranges, so the clamp path was exercised
    MESSAGE("random changes: " << sim.world().step << " steps, " << clamped << " clamped values, worst speed margin "
                               << runner.health().worst[static_cast<std::size_t>(Monitor::Speed)]);
}

TEST_CASE("hard: dt at 200 % of the limit, forced past the guard, is caught with a diagnosis and no NaN out") {
    namespace fs = std::filesystem;
    const fs::path out = cellsim::test::scratchPath("cellsim_unstable_test");
    fs::remove_all(out);
    // The seed's wall mass and a fixed step, so that 1.318e-8 s is twice the wall chain limit (6.59e-9 s).
    const std::string cmd = std::string(CELLSIM_BINARY) + " run --scene fresh_cell --until 100e-6 --allow-unstable-dt " +
                            "--param numerics.dt_mode=fixed --param wall_mass_scaling.factor=1 " +
                            "--param numerics.dt_s=1.318e-8 --out " + out.string() + " > " + (out.string() + ".log") +
                            " 2>&1";
    const int status = std::system(cmd.c_str());
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 3);
    std::ifstream log(out.string() + ".log");
    const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    CHECK(text.find("health check '") != std::string::npos);
    CHECK(text.find(" at step ") != std::string::npos);
    CHECK(fs::exists(out / "last_good.state"));
    for (const char* f : {"summary.json", "timeseries.csv", "stages.csv"}) {
        std::ifstream in(out / f);
        const std::string body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        INFO(f);
        CHECK(!body.empty());
        CHECK(body.find("nan") == std::string::npos);
        CHECK(body.find("inf") == std::string::npos);
    }
    // The saved state is valid but carries the forced time step: continuing it without the flag is refused.
    const std::string resume = std::string(CELLSIM_BINARY) + " run --scene fresh_cell --until 1e-3 --load-state " +
                               (out / "last_good.state").string() + " --out " + (out / "resume").string() + " >/dev/null 2>&1";
    const int rs = std::system(resume.c_str());
    CHECK(WEXITSTATUS(rs) == 2);
    CHECK_FALSE(fs::exists(out / "resume" / "summary.json"));
    fs::remove_all(out);
}
