// Validation against physics (MODEL §7.1, §3, §6): the fresh cell's osmotic equilibrium, Young-Laplace,
// the hoop force law over a pressure series, hoop strain, water balance, containment.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "engine/run/protocol.hpp"
#include "engine/scene/scene.hpp"
#include "engine/step/simulation.hpp"
#include "si_approx.hpp"

using namespace cellsim;
using cellsim::test::rel;

namespace {

struct RunResult {
    std::vector<StageRecord> stages;
    int max_outside = 0;
    double max_balance = 0;
    bool always_finite = true, ever_self_crossed = false;
};

// Runs a scene's whole protocol, checking containment and balance at every measurement (every 100 steps =
// 0.5 us, in which a particle at the largest speeds seen, < 5 m/s, moves < 2.5 um: less than the wall gap).
RunResult runProtocol(const std::string& name) {
    Simulation sim(loadScene(std::string(CELLSIM_SCENE_DIR) + "/" + name + ".toml"));
    Protocol protocol(sim);
    RunResult r;
    while (protocol.advance()) {
        const Measurements& m = protocol.last();
        r.max_outside = std::max(r.max_outside, m.fluid_outside);
        r.max_balance = std::max(r.max_balance, m.water_balance_rel);
        r.always_finite = r.always_finite && m.finite;
        r.ever_self_crossed = r.ever_self_crossed || m.wall_self_intersects;
    }
    r.stages = protocol.records();
    return r;
}

// Neo-Hookean plane-strain hoop stretch of a thin ring under pressure P: G t (lambda - lambda^-3) = P R0 lambda
// (T = P R H with R = lambda R0), i.e. lambda = (1 - P R0/(G t))^(-1/4).
double neoHookeanHoopStrain(double p_Pa) {
    const double r0 = 75e-6, g = 80e6, t = 6e-6;
    return std::pow(1 - p_Pa * r0 / (g * t), -0.25) - 1;
}

}  // namespace

TEST_CASE("fresh_cell: steady turgor = -Pi, Young-Laplace, hoop strain, water balance, containment") {
    const RunResult r = runProtocol("fresh_cell");
    REQUIRE(r.stages.size() == 1);
    const StageRecord& s = r.stages[0];
    CHECK(s.steady);
    // At steady state the flux law itself sets P_T + Pi = Psi_e to within the 1 kPa steady tolerance (0.33 %),
    // so 1 % is the bound with a 3x margin over that criterion.
    CHECK(s.end.turgor_Pa == rel(300e3, 0.01));
    // MODEL §0.4 P2: how the edge particles settle scatters P_YL by +-2 % between otherwise equal runs.
    CHECK(s.end.young_laplace_Pa == rel(s.end.turgor_Pa, 0.03));
    // MODEL §7.1 quotes 1.17 % (the linear small-strain value); the issue allows +-0.1 %.
    CHECK(std::abs(s.end.hoop_strain - 0.0117) < 0.001);
    // The neo-Hookean law the wall uses gives 1.2085 % at 300 kPa; +-3 % covers the P2 settling scatter.
    CHECK(s.end.hoop_strain == rel(neoHookeanHoopStrain(s.end.turgor_Pa), 0.03));
    // Mass changes only through the flux: rounding of the uniform scaling is ~1e-16 per step.
    CHECK(r.max_balance <= 1e-9);
    CHECK(r.max_outside == 0);
    CHECK(r.always_finite);
    CHECK_FALSE(r.ever_self_crossed);
}

TEST_CASE("hoop_validation: mean wall tension against P R H has slope 1 over -50 ... -300 kPa") {
    const RunResult r = runProtocol("hoop_validation");
    REQUIRE(r.stages.size() == 6);
    std::vector<double> x, y;
    for (const StageRecord& s : r.stages) {
        CHECK(s.steady);
        const double radius = std::sqrt(s.end.area_m2 / std::numbers::pi);
        x.push_back(s.end.turgor_Pa * radius * 100e-6);  // P_T R H [N]
        y.push_back(s.end.mean_tension_N);               // <T_k> [N]
    }
    // Least-squares slope with intercept, and through the origin.
    const double n = static_cast<double>(x.size());
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sx += x[i];
        sy += y[i];
        sxx += x[i] * x[i];
        sxy += x[i] * y[i];
    }
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    const double slope0 = sxy / sxx;
    MESSAGE("hoop slope ", slope, " (through origin ", slope0, ")");
    // The bound, 3 %: P2 scatter of single states is +-2 %, a fit over six states averages it down.
    CHECK(slope == rel(1.0, 0.03));
    CHECK(slope0 == rel(1.0, 0.03));
    const Measurements& last = r.stages.back().end;
    CHECK(std::abs(last.hoop_strain - 0.0117) < 0.001);
    CHECK(last.hoop_strain == rel(neoHookeanHoopStrain(last.turgor_Pa), 0.03));
    // Hoop strain grows linearly with pressure at small strain: at 150 kPa about half the 300 kPa value.
    CHECK(r.stages[2].end.hoop_strain / last.hoop_strain == rel(0.5, 0.03));
    CHECK(r.max_balance <= 1e-9);
    CHECK(r.max_outside == 0);
}

TEST_CASE("steady-state accelerators: damping, adaptive dt and wall mass scaling keep the plain run's steady area and turgor") {
    // The plain physical run: no settling damping, the scene's wall mass, the seed's fixed 5e-9 s (MODEL §0.4 P9:
    // the strict §6.3 test is met only after ~200 us undamped). Each accelerator alone, and all of them as
    // fresh_cell ships, must end at the same steady state within the performance issue's 0.5 %: the
    // equilibrium is a force balance with no mass or damping in it, so what is left is the settling scatter.
    struct End {
        Measurements m;
        std::uint64_t steps = 0;
    };
    auto steadyEnd = [](const std::vector<std::string>& overrides) {
        Scene scene = loadScene(std::string(CELLSIM_SCENE_DIR) + "/fresh_cell.toml");
        for (const auto& o : overrides) applyOverride(scene, o);
        Simulation sim(std::move(scene));
        Protocol protocol(sim);
        while (protocol.advance()) {
        }
        REQUIRE(protocol.records().size() == 1);
        REQUIRE(protocol.records()[0].steady);
        return End{protocol.records()[0].end, sim.world().step};
    };
    const std::vector<std::string> no_damping = {"settling_damping.rate_per_s=0"};
    const std::vector<std::string> no_mass = {"wall_mass_scaling.factor=1"};
    const std::vector<std::string> fixed_dt = {"numerics.dt_mode=fixed", "numerics.dt_s=5e-9"};
    auto join = [](std::initializer_list<std::vector<std::string>> parts) {
        std::vector<std::string> all;
        for (const auto& p : parts) all.insert(all.end(), p.begin(), p.end());
        return all;
    };
    const End plain = steadyEnd(join({no_damping, no_mass, fixed_dt}));
    const std::vector<std::pair<std::string, End>> runs = {
        {"settling damping", steadyEnd(join({no_mass, fixed_dt}))},
        {"adaptive dt", steadyEnd(join({no_damping, no_mass}))},
        {"wall mass scaling (with adaptive dt)", steadyEnd(no_damping)},
        {"all (fresh_cell as shipped)", steadyEnd({})},
    };
    for (const auto& [what, e] : runs) {
        MESSAGE(what, ": ", e.steps, " steps (plain ", plain.steps, "), area ", e.m.area_m2 / plain.m.area_m2 - 1,
                ", turgor ", e.m.turgor_Pa / plain.m.turgor_Pa - 1);
        CHECK_MESSAGE(e.m.area_m2 == rel(plain.m.area_m2, 0.005), what);
        CHECK_MESSAGE(e.m.turgor_Pa == rel(plain.m.turgor_Pa, 0.005), what);
    }
    // The point of them: the shipped scene needs well under half the plain run's steps.
    CHECK(runs.back().second.steps < plain.steps / 2);
}
