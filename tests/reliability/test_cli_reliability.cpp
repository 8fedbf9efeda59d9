// What a user can type must not hang the program, abort it, or leave wrong files that look right: the real
// binary run with the inputs that once did (two runs into one folder, NaN times, zero particles, bad paths,
// --param over a loaded state, sweep inputs).
#include <doctest/doctest.h>

#include <fcntl.h>
#include <sys/file.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "engine/core/atomic_file.hpp"
#include "engine/core/state_archive.hpp"
#include "engine/run/state_file.hpp"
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

namespace {

// fresh_cell with a short protocol: a settling stage, then two stages that lower Psi_e (each changes
// osmotic_transport.external_potential_Pa), so a state saved at 5 us is inside the second stage.
std::string stagedScene() {
    std::string text = readFile(fs::path(CELLSIM_SCENE_DIR) / "fresh_cell.toml");
    text = text.substr(0, text.find("[[stage]]"));
    text.replace(text.find("name = \"fresh_cell\""), std::string("name = \"fresh_cell\"").size(), "name = \"staged_cell\"");
    return text + "[[stage]]\nlabel = \"settle\"\nuntil = \"time\"\nduration_s = 2e-6\n\n"
                  "[[stage]]\nlabel = \"lower Psi_e\"\nuntil = \"time\"\nduration_s = 20e-6\n"
                  "[stage.osmotic_transport]\nexternal_potential_Pa = -100000\n\n"
                  "[[stage]]\nlabel = \"lower Psi_e further\"\nuntil = \"time\"\nduration_s = 20e-6\n"
                  "[stage.osmotic_transport]\nexternal_potential_Pa = -200000\n";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    REQUIRE_MESSAGE(at != std::string::npos, from);
    return text.replace(at, from.size(), to);
}

// A state file's scene record and the rest of its payload (the record is the payload's first string).
struct StateParts {
    std::string record;
    std::vector<std::uint8_t> rest;
};

StateParts splitState(const fs::path& file) {
    const std::string bytes = readFile(file);
    REQUIRE(bytes.size() > 36);
    std::uint32_t version = 0;
    std::uint64_t n = 0;
    std::memcpy(&version, bytes.data() + 8, 4);
    REQUIRE(version == cellsim::kStateFormatVersion);
    std::memcpy(&n, bytes.data() + 28, 8);
    REQUIRE(36 + n <= bytes.size());
    return {bytes.substr(36, n), std::vector<std::uint8_t>(bytes.begin() + 36 + static_cast<std::ptrdiff_t>(n), bytes.end())};
}

// Written by the project's own writer (header, length, checksum): only the record differs from a saved state.
void writeState(const fs::path& file, const std::string& record, const std::vector<std::uint8_t>& rest) {
    cellsim::StateArchive ar = cellsim::StateArchive::writer();
    std::string r = record;
    ar.io(r);
    std::vector<std::uint8_t> payload = std::move(ar).release();
    payload.insert(payload.end(), rest.begin(), rest.end());
    cellsim::writeStateFile(file.string(), payload);
}

}  // namespace

TEST_CASE("--load-state with a scene file edited since the save: also keys a stage changes, core tables and stages") {
    const fs::path dir = scratch("cellsim_edited_scene");
    const fs::path scene = dir / "staged_cell.toml";
    const std::string text = stagedScene();
    std::ofstream(scene) << text;
    // dt follows the stability limit here, so the run stops at the last step before 5 us: t = 4.99948e-06 s.
    const std::string state = (dir / "s.state").string();
    REQUIRE(runCellsim({"run", "--scene", scene.string(), "--until", "5e-6", "--save-state", state, "--out", (dir / "a").string()}).status == 0);
    auto load = [&](const std::string& edited, std::vector<std::string> extra = {}) {
        std::ofstream(scene) << edited;
        std::vector<std::string> args = {"run", "--scene", scene.string(), "--until", "6e-6", "--load-state", state,
                                         "--out", (dir / "b").string()};
        args.insert(args.end(), extra.begin(), extra.end());
        fs::remove_all(dir / "b");
        return runCellsim(args);
    };
    // The same file: nothing differs, nothing is said.
    const Outcome same = load(text);
    CHECK(same.status == 0);
    CHECK_MESSAGE(same.output.find("note:") == std::string::npos, same.output);
    // The starting value of a key the begun second stage has set (the state holds the stage's -100 kPa): it
    // was skipped, so the edit was silently ignored. Refused, naming the file, the key and both values.
    const Outcome start = load(replaced(text, "external_potential_Pa = 0.0", "external_potential_Pa = -50000.0"));
    CHECK(start.status == 2);
    CHECK_MESSAGE(start.output.find(scene.string() + ":71: [osmotic_transport] key 'external_potential_Pa' = -50000 Pa, "
                                    "the state was saved with 0 Pa: a stage the loaded state has begun") != std::string::npos,
                  start.output);
    CHECK_FALSE(fs::exists(dir / "b"));
    // A geometry value (it built the world the state holds): refused, it used to be ignored.
    const Outcome geometry = load(replaced(text, "height_m = 100e-6", "height_m = 120e-6"));
    CHECK(geometry.status == 2);
    CHECK_MESSAGE(geometry.output.find("[geometry] key 'height_m' = 0.00012 m, the state was saved with 0.0001 m") !=
                      std::string::npos, geometry.output);
    // The begun stage edited: refused. The stage not reached yet: runs as the file says now, with a note.
    const Outcome begun = load(replaced(text, "external_potential_Pa = -100000", "external_potential_Pa = -120000"));
    CHECK(begun.status == 2);
    CHECK_MESSAGE(begun.output.find("[[stage]] #2 is 'lower Psi_e'") != std::string::npos, begun.output);
    CHECK(begun.output.find("the loaded state has begun that stage") != std::string::npos);
    const Outcome later = load(replaced(text, "external_potential_Pa = -200000", "external_potential_Pa = -250000"));
    CHECK(later.status == 0);
    CHECK_MESSAGE(later.output.find("[[stage]] #3 is 'lower Psi_e further'") != std::string::npos, later.output);
    CHECK(later.output.find("the loaded state has not reached it") != std::string::npos);
    // A health limit: the loaded run's monitors read it from the scene, so it applies, and says so.
    const Outcome health = load(text, {"--param", "health.max_mach=2"});
    CHECK(health.status == 0);
    CHECK_MESSAGE(health.output.find("note: --param health.max_mach = 2, the state was saved with 1; applied from t = 4.99948e-06 s") !=
                      std::string::npos, health.output);
    // --param of the key the stage has set: a live change from the loaded time.
    const Outcome param = load(text, {"--param", "osmotic_transport.external_potential_Pa=-150000"});
    CHECK(param.status == 0);
    CHECK_MESSAGE(param.output.find("note: --param osmotic_transport.external_potential_Pa = -150000 Pa, the loaded state "
                                    "has -100000 Pa; applied from t = 4.99948e-06 s") != std::string::npos, param.output);
    CHECK(jsonNumber(readFile(dir / "b" / "summary.json"), "external_potential_Pa") == -150000);
    fs::remove_all(dir);
}

TEST_CASE("a state saved by a cellsim whose parameter tables differ is refused or reported, key by key") {
    const fs::path dir = scratch("cellsim_other_tables");
    const fs::path file = dir / "s.state";
    REQUIRE(runCellsim({"run", "--scene", "fresh_cell", "--until", "2e-6", "--save-state", file.string(), "--out", (dir / "a").string()}).status == 0);
    const StateParts parts = splitState(file);
    auto load = [&](const std::string& record) {
        writeState(dir / "t.state", record, parts.rest);
        fs::remove_all(dir / "b");
        return runCellsim({"run", "--scene", "fresh_cell", "--until", "3e-6", "--load-state", (dir / "t.state").string(),
                           "--out", (dir / "b").string()});
    };
    // The record rewritten as is loads without a word: the test's writer is faithful.
    const Outcome same = load(parts.record);
    CHECK(same.status == 0);
    CHECK(same.output.find("note:") == std::string::npos);
    // Another unit for the wall's shear modulus: the saved number may mean something else.
    const Outcome unit = load(replaced(parts.record, "param wall_spring.shear_modulus_Pa 80000000 real Pa",
                                       "param wall_spring.shear_modulus_Pa 80000000 real kPa"));
    CHECK(unit.status == 2);
    CHECK_MESSAGE(unit.output.find("[wall_spring] key 'shear_modulus_Pa' is defined as 'real Pa [") != std::string::npos, unit.output);
    CHECK(unit.output.find("real kPa [") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "b"));
    // Another built-in default of a geometry key the scene leaves alone (the saving binary seeded another
    // lattice clearance): refused. A key the saving binary did not have: refused for geometry ...
    const Outcome clearance = load(replaced(parts.record, "param geometry.wall_mode_amplitude 0 ", "param geometry.wall_mode_amplitude 0.125 "));
    CHECK(clearance.status == 2);
    CHECK_MESSAGE(clearance.output.find("[geometry] key 'wall_mode_amplitude' = 0, the state was saved with 0.125") !=
                      std::string::npos, clearance.output);
    std::string without = parts.record;
    const auto line = without.find("param geometry.wall_wave_mode ");
    REQUIRE(line != std::string::npos);
    without.erase(line, without.find('\n', line) + 1 - line);
    const Outcome missing = load(without);
    CHECK(missing.status == 2);
    CHECK_MESSAGE(missing.output.find("'(no such key)' in the one that saved the state") != std::string::npos, missing.output);
    // ... and reported for a health limit, which the loaded run reads from this build's tables.
    const Outcome health = load(replaced(parts.record, "param health.max_mach 1 real 1 [0.01, 10]", "param health.max_mach 2 real 1 [0.01, 5]"));
    CHECK(health.status == 0);
    CHECK_MESSAGE(health.output.find("note: [health] key 'max_mach' is defined as 'real 1 [0.01, 10]' in this cellsim, as "
                                     "'real 1 [0.01, 5]' in the one that saved the state; the loaded run uses 1") !=
                      std::string::npos, health.output);
    // Format 6 appended each cell's fresh water: for this single cell an empty list, its 8-byte count. Without
    // it the payload is format 5's, which still loads as it did ...
    std::vector<std::uint8_t> v5_rest = parts.rest;
    REQUIRE(v5_rest.size() > 8);
    v5_rest.resize(v5_rest.size() - 8);
    {
        writeState(dir / "v5.state", parts.record, v5_rest);
        std::string framed5 = readFile(dir / "v5.state");
        const std::uint32_t five = 5;
        std::memcpy(framed5.data() + 8, &five, 4);
        std::ofstream(dir / "v5.state", std::ios::binary) << framed5;
        const Outcome v5 = runCellsim({"run", "--scene", "fresh_cell", "--until", "3e-6", "--load-state",
                                       (dir / "v5.state").string(), "--out", (dir / "d").string()});
        CHECK_MESSAGE(v5.status == 0, v5.output);
        CHECK(v5.output.find("note:") == std::string::npos);
    }
    // ... and a state of format 4 (no record either) still loads, and says what it cannot check.
    const std::uint32_t four = 4;
    cellsim::writeStateFile((dir / "v4.state").string(), v5_rest);
    std::string framed = readFile(dir / "v4.state");
    std::memcpy(framed.data() + 8, &four, 4);
    std::ofstream(dir / "v4.state", std::ios::binary) << framed;
    const Outcome old = runCellsim({"run", "--scene", "fresh_cell", "--until", "3e-6", "--load-state", (dir / "v4.state").string(),
                                    "--out", (dir / "c").string()});
    CHECK_MESSAGE(old.status == 0, old.output);
    CHECK(old.output.find("(format 4) has no record of its scene") != std::string::npos);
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

namespace {

// A CSV without the named column (a wall-clock time, the one thing two runs of the same input differ in).
std::string withoutColumn(const std::string& csv, const std::string& column) {
    std::istringstream in(csv);
    std::string out, line;
    int skip = -1;
    while (std::getline(in, line)) {
        std::vector<std::string> cells(1);
        bool quoted = false;  // labels are quoted and may hold commas
        for (char c : line) {
            if (c == '"') quoted = !quoted;
            if (c == ',' && !quoted) cells.emplace_back();
            else cells.back() += c;
        }
        if (skip < 0)
            for (std::size_t i = 0; i < cells.size(); ++i)
                if (cells[i] == column) skip = static_cast<int>(i);
        REQUIRE_MESSAGE(skip >= 0, column);
        for (std::size_t i = 0; i < cells.size(); ++i)
            if (static_cast<int>(i) != skip) out += cells[i] + ",";
        out += "\n";
    }
    return out;
}

struct FileStamp {
    std::string bytes;
    fs::file_time_type mtime;
};

std::map<std::string, FileStamp> stamps(const fs::path& dir) {
    std::map<std::string, FileStamp> s;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file()) s[fs::relative(e.path(), dir).string()] = {readFile(e.path()), e.last_write_time()};
    return s;
}

}  // namespace

TEST_CASE("an interrupted sweep resumes: finished states kept bit for bit, the missing one run, outputs as an uninterrupted sweep's") {
    const fs::path dir = scratch("cellsim_sweep_resume");
    const std::string scene = std::string(CELLSIM_TEST_DATA_DIR) + "/sweep_cases_reduced.toml";
    const fs::path whole = dir / "whole", resumed = dir / "resumed";
    const Outcome first = runCellsim({"sweep", "--scene", scene, "--out", whole.string()}, 120);
    REQUIRE_MESSAGE(first.status == 0, first.output);
    REQUIRE(fs::exists(whole / "states" / "02" / "stages.csv"));
    // An interruption while state 2 of 3 ran: its folder gone, no figures yet, the PARTIAL marker left.
    fs::copy(whole, resumed, fs::copy_options::recursive);
    fs::remove_all(resumed / "states" / "01");
    for (const char* f : {"figure4.csv", "fits.csv", "figure4.gp", "figure4.png", "states.png", "gnuplot.log"}) fs::remove(resumed / f);
    std::ofstream(resumed / "PARTIAL") << "cellsim sweep, interrupted\n";
    const auto kept = stamps(resumed / "states");
    REQUIRE(kept.size() >= 4);  // stages.csv and a stage state of each of the two finished states
    const Outcome rerun = runCellsim({"sweep", "--scene", scene, "--out", resumed.string()}, 120);
    REQUIRE_MESSAGE(rerun.status == 0, rerun.output);
    CHECK_MESSAGE(rerun.output.find("resuming an interrupted sweep: 2 of 3 state run(s) finished earlier are kept") !=
                      std::string::npos, rerun.output);
    CHECK(rerun.output.find("1 run(s)") != std::string::npos);
    // The finished states' files untouched: same bytes, same modification time (not rewritten).
    for (const auto& [name, before] : kept) {
        const fs::path p = resumed / "states" / name;
        REQUIRE_MESSAGE(fs::exists(p), name);
        CHECK_MESSAGE(readFile(p) == before.bytes, name);
        CHECK_MESSAGE(fs::last_write_time(p) == before.mtime, name);
    }
    // The missing state run again, to the same numbers; the figures equal the uninterrupted sweep's (the
    // wall-clock column aside); no marker left.
    const std::string stages = "states/01/stages.csv";
    REQUIRE(fs::exists(resumed / stages));
    CHECK(withoutColumn(readFile(resumed / stages), "wall_s") == withoutColumn(readFile(whole / stages), "wall_s"));
    CHECK(fs::file_size(resumed / "states/01/stage_01.state") == fs::file_size(whole / "states/01/stage_01.state"));
    CHECK(withoutColumn(readFile(resumed / "figure4.csv"), "wall_s") == withoutColumn(readFile(whole / "figure4.csv"), "wall_s"));
    CHECK(readFile(resumed / "fits.csv") == readFile(whole / "fits.csv"));
    CHECK_FALSE(fs::exists(resumed / "PARTIAL"));
    // A state of the per-case sweep continues with `run` from the sweep's own scene file: the third state's
    // reduced lattice (phi = 0.8) is found from the state file (it has fewer particles than the file's base).
    const Outcome go_on = runCellsim({"run", "--scene", scene, "--until", "5e-6", "--load-state",
                                      (whole / "states/02/stage_01.state").string(), "--out", (dir / "run").string()});
    CHECK_MESSAGE(go_on.status == 0, go_on.output);
    CHECK(go_on.output.find("is of sweep state 3 ('phi = 0.8, Pi = 0')") != std::string::npos);
    fs::remove_all(dir);
}
