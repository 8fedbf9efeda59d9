// What a user can type must not hang the program, abort it, or leave wrong files that look right: the real
// binary run with the inputs that once did (two runs into one folder, NaN times, zero particles, bad paths,
// --param over a loaded state, sweep inputs).
#include <doctest/doctest.h>

#include <fcntl.h>
#include <sys/file.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "engine/core/atomic_file.hpp"
#include "spawn.hpp"

namespace fs = std::filesystem;
using cellsim::test::Outcome;
using cellsim::test::readFile;
using cellsim::test::runCellsim;

namespace {

fs::path scratch(const std::string& name) {
    const fs::path p = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

// A JSON number field of summary.json.
double jsonNumber(const std::string& json, const std::string& key) {
    const std::regex re("\"" + key + "\": (-?[0-9.eE+-]+)");
    std::smatch m;
    REQUIRE_MESSAGE(std::regex_search(json, m, re), key);
    return std::stod(m[1].str());
}

std::vector<std::string> lines(const fs::path& p) {
    std::ifstream in(p);
    std::vector<std::string> out;
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

std::size_t fields(const std::string& line) { return static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1; }

}  // namespace

TEST_CASE("two writers of one path never share a temporary file: both commit, the file is whole") {
    const fs::path dir = scratch("cellsim_atomic_two");
    const std::string path = (dir / "f.csv").string();
    {
        cellsim::AtomicFile a(path), b(path);
        a.stream() << "from a\n";
        b.stream() << "from b\n";
        CHECK_NOTHROW(a.commit());
        CHECK_NOTHROW(b.commit());  // with one shared "<path>.tmp" this rename found nothing and threw
    }
    CHECK(readFile(path) == "from b\n");
    CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 1);  // no temporary left
    fs::remove_all(dir);
}

TEST_CASE("two runs into one --out: the second is refused with exit 2, the first's files are its own") {
    const fs::path dir = scratch("cellsim_two_runs");
    const fs::path out = dir / "D";
    const fs::path log = dir / "first.log";
    const pid_t first = cellsim::test::spawnCellsim({"run", "--scene", "fresh_cell", "--until", "30e-6", "--out", out.string()}, log);
    // Wait for the first to hold the folder (its lock file appears), then start the second.
    for (int i = 0; i < 2000 && !fs::exists(out / ".cellsim.lock"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    const Outcome second = runCellsim({"run", "--scene", "fresh_cell", "--until", "30e-6", "--param",
                                       "osmotic_transport.osmotic_potential_Pa=-600e3", "--out", out.string()});
    const Outcome one = cellsim::test::waitFor(first, log, 120);
    CHECK(second.status == 2);
    CHECK(second.output.find("another cellsim is writing there") != std::string::npos);
    CHECK(one.status == 0);
    // The files are the first run's: its osmotic potential, and every row of the width of the header.
    CHECK(jsonNumber(readFile(out / "summary.json"), "osmotic_potential_Pa") == -300e3);
    const auto rows = lines(out / "timeseries.csv");
    REQUIRE(rows.size() > 10);
    for (const auto& r : rows) CHECK(fields(r) == fields(rows.front()));
    for (const auto& r : std::vector<std::string>(rows.begin() + 1, rows.end()))
        CHECK(std::stod(r.substr(r.find(',', r.find(',', r.find(',') + 1) + 1) + 1)) != doctest::Approx(-600e3));
    CHECK_FALSE(fs::exists(out / "PARTIAL"));
    CHECK_FALSE(fs::exists(out / ".cellsim.lock"));
    fs::remove_all(dir);
}

TEST_CASE("a lock file left by a killed run does not hold the folder, a held one does") {
    const fs::path dir = scratch("cellsim_stale_lock");
    const fs::path out = dir / "D";
    fs::create_directories(out);
    std::ofstream(out / ".cellsim.lock") << "cellsim run, pid 999999, since long ago\n";  // nobody holds it
    CHECK(runCellsim({"run", "--scene", "fresh_cell", "--until", "1e-7", "--out", out.string()}).status == 0);
    CHECK(fs::exists(out / "summary.json"));
    // Held by this process (as a running cellsim would): refused, and the holder named.
    const int fd = ::open((out / ".cellsim.lock").c_str(), O_RDWR | O_CREAT, 0644);
    REQUIRE(fd >= 0);
    REQUIRE(::flock(fd, LOCK_EX | LOCK_NB) == 0);
    const Outcome held = runCellsim({"run", "--scene", "fresh_cell", "--until", "1e-7", "--out", out.string()});
    CHECK(held.status == 2);
    ::close(fd);
    fs::remove_all(dir);
}

TEST_CASE("a scene in its documented ranges that cannot advance (no fluid particles, a 1e-300 m spacing) is refused") {
    const fs::path dir = scratch("cellsim_dt_zero");
    const fs::path out = dir / "o";
    for (const char* p : {"geometry.fluid_particles=0", "geometry.fluid_spacing_m=1e-300", "geometry.fluid_spacing_m=1e-8"}) {
        const Outcome o = runCellsim({"run", "--scene", "fresh_cell", "--until", "1e-6", "--param", p, "--out", out.string()}, 30);
        CHECK_MESSAGE(!o.timed_out, p);  // it used to run forever at t = 0
        CHECK_MESSAGE(o.status == 2, p);
        const std::string key = std::string(p).substr(9, std::string(p).find('=') - 9);
        CHECK_MESSAGE(o.output.find("--param geometry." + key) != std::string::npos, o.output);
        CHECK_FALSE(fs::exists(out));
    }
    fs::remove_all(dir);
}

TEST_CASE("time options: NaN, infinity, words and 1e300 are refused with a plain reason, nothing written") {
    const fs::path dir = scratch("cellsim_time_options");
    const fs::path out = dir / "o";
    struct Case {
        std::vector<std::string> args;
        const char* reason;
    };
    const std::vector<Case> cases = {
        {{"run", "--until", "nan"}, "must be a finite number"},
        {{"run", "--until", "inf"}, "must be a finite number"},
        {{"run", "--until", "abc"}, "is not a number"},
        {{"run", "--until", "1e300"}, "must be at most 100 s"},
        {{"run", "--until", "-1e-6"}, "must be above 0 s"},
        {{"run", "--until", "1e-6", "--vtk-every", "nan"}, "must be a finite number"},
        {{"sweep", "--jobs", "nan"}, ""},
    };
    for (const auto& c : cases) {
        std::vector<std::string> args = c.args;
        args.insert(args.begin() + 1, {"--scene", "fresh_cell"});
        args.insert(args.end(), {"--out", out.string()});
        const Outcome o = runCellsim(args, 30);
        CHECK_MESSAGE(o.status == 2, args[2], " ", args[4]);
        CHECK_MESSAGE(o.output.find(c.reason) != std::string::npos, o.output);
        CHECK(o.output.size() < 400);  // one short message, no 300-digit range
        CHECK_FALSE(fs::exists(out));
    }
    fs::remove_all(dir);
}

TEST_CASE("paths are checked before the run: a folder as --load-state, --save-state into a missing folder or onto a folder") {
    const fs::path dir = scratch("cellsim_paths");
    const fs::path out = dir / "o";
    const std::vector<std::vector<std::string>> cases = {
        {"--load-state", dir.string()},
        {"--load-state", (dir / "missing.state").string()},
        {"--save-state", (dir / "no" / "such" / "s.state").string()},
        {"--save-state", dir.string()},
    };
    for (const auto& c : cases) {
        std::vector<std::string> args = {"run", "--scene", "fresh_cell", "--until", "2e-6", "--out", out.string()};
        args.insert(args.end(), c.begin(), c.end());
        const Outcome o = runCellsim(args, 60);
        CHECK_MESSAGE(o.signal == 0, c[0], " ", c[1]);  // a folder as --load-state aborted (SIGABRT)
        CHECK_MESSAGE(o.status == 2, c[0], " ", c[1], ": ", o.output);
        CHECK(o.output.find("terminate called") == std::string::npos);
        CHECK_MESSAGE(!fs::exists(out), c[0], " ", c[1]);  // refused before the run, not after it
    }
    // No temporary file outside --out either.
    for (const auto& e : fs::directory_iterator(dir)) CHECK_MESSAGE(e.path().string().find(".tmp") == std::string::npos, e.path());
    // A scene given as a folder says so.
    const Outcome folder = runCellsim({"run", "--scene", dir.string(), "--until", "1e-6", "--out", out.string()});
    CHECK(folder.status == 2);
    CHECK(folder.output.find("is a folder") != std::string::npos);
    fs::remove_all(dir);
}

TEST_CASE("--param over --load-state is applied from the loaded time (or refused), never ignored") {
    const fs::path dir = scratch("cellsim_param_load");
    const std::string state = (dir / "s.state").string();
    REQUIRE(runCellsim({"run", "--scene", "fresh_cell", "--until", "5e-6", "--save-state", state, "--out", (dir / "a").string()}).status == 0);
    const Outcome plain = runCellsim({"run", "--scene", "fresh_cell", "--until", "10e-6", "--load-state", state, "--out", (dir / "b").string()});
    const Outcome changed = runCellsim({"run", "--scene", "fresh_cell", "--until", "10e-6", "--load-state", state, "--param",
                                        "osmotic_transport.osmotic_potential_Pa=-600e3", "--out", (dir / "c").string()});
    REQUIRE(plain.status == 0);
    REQUIRE(changed.status == 0);
    CHECK(changed.output.find("note: --param osmotic_transport.osmotic_potential_Pa = -600000") != std::string::npos);
    const std::string b = readFile(dir / "b" / "summary.json"), c = readFile(dir / "c" / "summary.json");
    CHECK(jsonNumber(b, "osmotic_potential_Pa") == -300e3);
    CHECK(jsonNumber(c, "osmotic_potential_Pa") == -600e3);
    // The run goes on with it: a stronger osmotic potential draws water in, so the cell ends heavier.
    CHECK(jsonNumber(c, "mass_kg") > jsonNumber(b, "mass_kg"));
    // A value that sets up a run (not live) cannot change on a loaded state: refused, nothing written.
    const Outcome law = runCellsim({"run", "--scene", "fresh_cell", "--until", "10e-6", "--load-state", state, "--param",
                                    "osmotic_transport.osmotic_law=van_t_hoff", "--out", (dir / "d").string()});
    CHECK(law.status == 2);
    CHECK(law.output.find("not live") != std::string::npos);
    const Outcome geometry = runCellsim({"run", "--scene", "fresh_cell", "--until", "10e-6", "--load-state", state, "--param",
                                         "geometry.height_m=2e-4", "--out", (dir / "d").string()});
    CHECK(geometry.status == 2);
    CHECK_FALSE(fs::exists(dir / "d"));
    // A scene file edited after the save: its changed value is applied the same way, with a note naming the line.
    std::string text = readFile(fs::path(CELLSIM_SCENE_DIR) / "fresh_cell.toml");
    const std::string from = "shear_modulus_Pa = 80e6", to = "shear_modulus_Pa = 90e6";
    REQUIRE(text.find(from) != std::string::npos);
    text.replace(text.find(from), from.size(), to);
    std::ofstream(dir / "fresh_cell.toml") << text;
    REQUIRE(runCellsim({"run", "--scene", (dir / "fresh_cell.toml").string(), "--until", "5e-6", "--save-state",
                        (dir / "e.state").string(), "--out", (dir / "e").string()}).status == 0);
    text.replace(text.find(to), to.size(), "shear_modulus_Pa = 70e6");
    std::ofstream(dir / "fresh_cell.toml") << text;
    const Outcome edited = runCellsim({"run", "--scene", (dir / "fresh_cell.toml").string(), "--until", "10e-6",
                                       "--load-state", (dir / "e.state").string(), "--out", (dir / "f").string()});
    CHECK(edited.status == 0);
    CHECK_MESSAGE(edited.output.find("[wall_spring] key 'shear_modulus_Pa' = 7e+07 Pa, the loaded state has 9e+07 Pa") !=
                      std::string::npos, edited.output);
    fs::remove_all(dir);
}

TEST_CASE("sweep: a file as --out, an unreadable --reference, a scene without drying states: exit 2 before any run") {
    const fs::path dir = scratch("cellsim_sweep_inputs");
    std::ofstream(dir / "file") << "x\n";
    const Outcome bad_out = runCellsim({"sweep", "--scene", "water_potential_drying", "--out", (dir / "file").string()}, 60);
    CHECK(bad_out.status == 2);
    const Outcome bad_ref = runCellsim({"sweep", "--scene", "water_potential_drying", "--reference", (dir / "none.csv").string(),
                                        "--out", (dir / "o").string()}, 60);
    CHECK(bad_ref.status == 2);
    CHECK(bad_ref.output.find("--reference") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "o"));  // checked before any state ran
    const Outcome not_drying = runCellsim({"sweep", "--scene", "fresh_cell", "--out", (dir / "o").string()}, 60);
    CHECK(not_drying.status == 2);
    CHECK(not_drying.output.find("no drying states") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "o"));
    fs::remove_all(dir);
}
