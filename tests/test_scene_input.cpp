// Bad input: every class gives one message naming file, line, key, expected type/unit/range (and for effects
// the valid names); the command line exits 2 and writes nothing.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

#include "engine/core/input_error.hpp"
#include "engine/scene/scene.hpp"
#include "engine/step/simulation.hpp"
#include "test_support.hpp"
#include "si_approx.hpp"

using namespace cellsim;
using cellsim::test::rel;

namespace {

const char* kValid = R"(name = "t"
effects = ["continuity_density", "pressure", "leapfrog"]
[geometry]
fluid_particles = 20
[pressure]
bulk_modulus_Pa = 20e6
)";

std::string errorOf(const std::string& text) {
    try {
        Simulation sim(parseScene(text, "bad.toml"));
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

int runCli(const std::string& args) {
    const int status = std::system((std::string(CELLSIM_BINARY) + " " + args + " >/dev/null 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("a valid minimal scene loads") { CHECK(errorOf(kValid).empty()); }

TEST_CASE("unknown key: file, line, table and the valid keys") {
    const std::string e = errorOf(std::string(kValid) + "bulk_modulus = 3\n");
    CHECK(e.find("bad.toml:7") != std::string::npos);
    CHECK(e.find("unknown key 'bulk_modulus' in [pressure]") != std::string::npos);
    CHECK(e.find("bulk_modulus_Pa") != std::string::npos);
}

TEST_CASE("wrong type: expected a number in Pa with its range") {
    const std::string e = errorOf(R"(name = "t"
effects = ["pressure"]
[pressure]
bulk_modulus_Pa = "stiff"
)");
    CHECK(e.find("bad.toml:4") != std::string::npos);
    CHECK(e.find("key 'bulk_modulus_Pa'") != std::string::npos);
    CHECK(e.find("expected a number in Pa, range [1000, 1e+10]") != std::string::npos);
    CHECK(e.find("got \"stiff\"") != std::string::npos);
}

TEST_CASE("value out of range names unit and range") {
    const std::string e = errorOf(R"(name = "t"
effects = ["wall_spring"]
[wall_spring]
shear_modulus_Pa = -5
)");
    CHECK(e.find("bad.toml:4") != std::string::npos);
    CHECK(e.find("range [1000, 1e+11]") != std::string::npos);
    CHECK(e.find("got -5") != std::string::npos);
}

TEST_CASE("unknown effect lists the valid names") {
    const std::string e = errorOf(R"(name = "t"
effects = ["pressure", "gravity"]
)");
    CHECK(e.find("bad.toml:2") != std::string::npos);
    CHECK(e.find("unknown effect 'gravity'") != std::string::npos);
    CHECK(e.find("wall_spring") != std::string::npos);
    CHECK(e.find("osmotic_transport") != std::string::npos);
}

TEST_CASE("a table for an effect that is not listed, a wrong choice word, a TOML syntax error") {
    CHECK(errorOf(std::string(kValid) + "[wall_spring]\nshear_modulus_Pa = 1e8\n").find("not in effects") !=
          std::string::npos);
    CHECK(errorOf(std::string(kValid) + "[numerics]\nkernel = \"gauss\"\n").find("one of \"quartic\"") !=
          std::string::npos);
    CHECK(errorOf("name = \"t\"\neffects = [\n").find("bad.toml:") != std::string::npos);
    CHECK(errorOf("effects = []\n").find("missing key 'name'") != std::string::npos);
}

TEST_CASE("a time step above the stability limit is refused with both limits in the message") {
    const std::string e = errorOf(R"(name = "t"
effects = ["continuity_density", "pressure", "wall_spring", "leapfrog"]
[geometry]
fluid_particles = 20
[numerics]
dt_s = 8e-9
)");
    CHECK(e.find("bad.toml:6: [numerics] key 'dt_s'") != std::string::npos);  // the line that sets it
    CHECK(e.find("exceeds the stability limit") != std::string::npos);
    CHECK(e.find("wall spring chain") != std::string::npos);
    CHECK(e.find("fluid acoustic CFL") != std::string::npos);
}

TEST_CASE("a live stiffness the step cannot integrate is clamped and reported") {
    Simulation sim(parseScene(R"(name = "t"
effects = ["wall_spring", "leapfrog"]
[geometry]
fluid_particles = 0
)", "s.toml"));
    const std::string note = sim.setParameter("wall_spring", "shear_modulus_Pa", 1e9);
    CHECK(note.find("clamped") != std::string::npos);
    const double g = sim.parameter("wall_spring", "shear_modulus_Pa");
    // Largest G with sqrt(m_w l0 / (4 G t H)) >= dt: G = m_w l0 / (4 t H dt^2) = 1.77e-12 * 4.7116e-6 /
    // (4 * 6e-6 * 1e-4 * 25e-18) = 1.39e8 Pa.
    CHECK(g == rel(1.77e-12 * 4.71216e-6 / (4 * 6e-6 * 1e-4 * 25e-18), 1e-3));
    CHECK(sim.stepBudget().limit_s >= sim.world().dt_s);
}

TEST_CASE("--param overrides: unknown table, key, bad value") {
    Scene s = parseScene(kValid, "s.toml");
    CHECK_THROWS_WITH_AS(applyOverride(s, "pressure.bulk_modulus_Pa=abc"),
                         doctest::Contains("expected a number in Pa"), InputError);
    CHECK_THROWS_WITH_AS(applyOverride(s, "wall_spring.shear_modulus_Pa=1"), doctest::Contains("not in this scene"),
                         InputError);
    CHECK_THROWS_WITH_AS(applyOverride(s, "pressure.k=1"), doctest::Contains("valid keys"), InputError);
    applyOverride(s, "pressure.bulk_modulus_Pa=1e7");
    CHECK(s.table("pressure").real("bulk_modulus_Pa") == 1e7);
}

TEST_CASE("cellsim run: bad input exits 2 and writes nothing") {
    namespace fs = std::filesystem;
    const fs::path dir = cellsim::test::scratchPath("cellsim_bad_input_test");
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path scene = dir / "bad.toml";
    std::ofstream(scene) << "name = \"t\"\neffects = [\"nope\"]\n";
    const fs::path out = dir / "out";
    CHECK(runCli("run --scene " + scene.string() + " --until 1e-8 --out " + out.string()) == 2);
    CHECK_FALSE(fs::exists(out));
    CHECK(runCli("run --scene " + scene.string() + " --out " + out.string()) == 2);  // neither --until nor --steady
    CHECK(runCli("run --scene fresh_cell --until 1e-8 --param pressure.nope=1 --out " + out.string()) == 2);
    CHECK(runCli("run --scene no_such_scene --until 1e-8 --out " + out.string()) == 2);
    CHECK(runCli("run --bogus-flag") == 2);
    CHECK_FALSE(fs::exists(out));
    CHECK(runCli("run --scene fresh_cell --until 1e-8 --out " + out.string()) == 0);
    CHECK(fs::exists(out / "summary.json"));
    fs::remove_all(dir);
}

TEST_CASE("an effect whose dependency is missing is refused, naming the missing effect") {
    const std::string no_leapfrog = errorOf(R"(name = "t"
effects = ["continuity_density", "pressure"]
[geometry]
fluid_particles = 20
)");
    CHECK(no_leapfrog.find("bad.toml:2") != std::string::npos);
    CHECK(no_leapfrog.find("no 'leapfrog' listed") != std::string::npos);
    const std::string no_density = errorOf(R"(name = "t"
effects = ["pressure", "leapfrog"]
[geometry]
fluid_particles = 20
)");
    CHECK(no_density.find("'pressure' needs a density effect") != std::string::npos);
    CHECK(no_density.find("continuity_density") != std::string::npos);
    // The wall alone, with no fluid particles, is a meaningful scene (wall_only).
    CHECK(errorOf(R"(name = "t"
effects = ["wall_spring", "leapfrog"]
[geometry]
fluid_particles = 0
)").empty());
}
