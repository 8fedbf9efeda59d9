// VTK XML PolyData and .pvd output: write a hand-made snapshot, parse the files back with a
// minimal reader (enough for the layout the writer produces), compare with the snapshot.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/output/vtk_writer.hpp"
#include "engine/snapshot.hpp"
#include "../si_approx.hpp"

using namespace cellsim;
using cellsim::test::rel;
namespace fs = std::filesystem;

namespace {

std::string readFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    REQUIRE(in.good());
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

// The numbers of the DataArray named `name` inside the section opened by `<section`
// (e.g. "<PointData", "<CellData", "<Points"); `name` empty: the first array of the section.
std::vector<double> arrayIn(const std::string& xml, const std::string& section, const std::string& name,
                            int* components = nullptr) {
    const std::size_t start = xml.find(section);
    REQUIRE_MESSAGE(start != std::string::npos, "no " << section);
    const std::size_t end = xml.find("</" + section.substr(1), start);
    const std::string body = xml.substr(start, end - start);
    std::size_t tag = name.empty() ? body.find("<DataArray") : body.find("Name=\"" + name + "\"");
    REQUIRE_MESSAGE(tag != std::string::npos, "no array " << name << " in " << section);
    tag = body.rfind("<DataArray", tag);
    const std::size_t open_end = body.find('>', tag);
    const std::string open = body.substr(tag, open_end - tag);
    if (components) {
        std::smatch m;
        *components = std::regex_search(open, m, std::regex("NumberOfComponents=\"(\\d+)\"")) ? std::stoi(m[1]) : 1;
    }
    std::istringstream values(body.substr(open_end + 1, body.find("</DataArray>", open_end) - open_end - 1));
    std::vector<double> out;
    for (double v; values >> v;) out.push_back(v);
    return out;
}

long attribute(const std::string& xml, const std::string& name) {
    std::smatch m;
    REQUIRE(std::regex_search(xml, m, std::regex(name + "=\"(\\d+)\"")));
    return std::stol(m[1]);
}

Snapshot handMade() {
    Snapshot s;
    s.step = 42;
    s.time_s = 1.25e-4;
    s.scene_name = "vtk test";
    // Values with long mantissas, so a writer that rounds (default 6 digits) fails the exact comparison.
    s.fluid_x_m = {1.0e-6, -2.5e-6, 3.141592653589793e-6};
    s.fluid_y_m = {0.5e-6, 1.0 / 3.0 * 1e-6, -7.0e-6};
    s.fluid_vx_m_s = {1e-3, 0.0, -2.2e-4};
    s.fluid_vy_m_s = {-1e-3, 5e-5, 0.1234567890123};
    s.fluid_pressure_Pa = {450123.456789, -12.5, 2.0 / 3.0};
    s.fluid_density_kg_m3 = {1000.0, 1000.1234, 999.987654321};
    s.fluid_mass_kg = {3.4e-15, 3.5e-15, 3.333333333333e-15};
    s.flagged_fluid = {2};
    s.wall_x_m = {10e-6, 0.0, -10e-6, 0.0};
    s.wall_y_m = {0.0, 10e-6, 0.0, -10e-6};
    s.wall_tension_N = {1e-6, 2e-6, 3e-6, 4.123456789e-6};
    s.flagged_wall = {1};
    return s;
}

struct TempDir {
    fs::path path;
    TempDir() {
        path = fs::temp_directory_path() / ("cellsim_vtk_test_" + std::to_string(::getpid()));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
    bool hasTempFiles() const {
        for (const auto& e : fs::directory_iterator(path)) {
            if (e.path().string().find(".tmp") != std::string::npos) return true;
        }
        return false;
    }
};

}  // namespace

TEST_CASE("fluid .vtp: one point per particle with the arrays, values read back exactly") {
    TempDir dir;
    const Snapshot s = handMade();
    const fs::path path = dir.path / "fluid.vtp";
    writeFluidVtp(s, path.string());
    const std::string xml = readFile(path);
    CHECK(xml.find("<VTKFile type=\"PolyData\"") != std::string::npos);
    CHECK(attribute(xml, "NumberOfPoints") == 3);
    CHECK(attribute(xml, "NumberOfVerts") == 3);

    int components = 0;
    const std::vector<double> points = arrayIn(xml, "<Points", "", &components);
    CHECK(components == 3);
    REQUIRE(points.size() == 9);
    // Tolerance 0: 17 significant digits round-trip a double exactly.
    for (int i = 0; i < 3; ++i) {
        CHECK(points[3 * i] == s.fluid_x_m[i]);
        CHECK(points[3 * i + 1] == s.fluid_y_m[i]);
        CHECK(points[3 * i + 2] == 0.0);
    }
    CHECK(arrayIn(xml, "<PointData", "pressure_Pa") == s.fluid_pressure_Pa);
    CHECK(arrayIn(xml, "<PointData", "density_kg_m3") == s.fluid_density_kg_m3);
    CHECK(arrayIn(xml, "<PointData", "mass_kg") == s.fluid_mass_kg);
    const std::vector<double> velocity = arrayIn(xml, "<PointData", "velocity_m_s", &components);
    CHECK(components == 3);
    REQUIRE(velocity.size() == 9);
    CHECK(velocity[6] == s.fluid_vx_m_s[2]);
    CHECK(velocity[7] == s.fluid_vy_m_s[2]);
    CHECK(velocity[8] == 0.0);
    CHECK(arrayIn(xml, "<PointData", "flagged") == std::vector<double>{0, 0, 1});
    CHECK(arrayIn(xml, "<Verts", "connectivity") == std::vector<double>{0, 1, 2});
    CHECK(arrayIn(xml, "<Verts", "offsets") == std::vector<double>{1, 2, 3});
    CHECK(arrayIn(xml, "<FieldData", "TimeValue") == std::vector<double>{s.time_s});
    CHECK(xml.find("Name=\"TimeValue\" NumberOfTuples=\"1\"") != std::string::npos);  // VTK needs the count
    CHECK_FALSE(dir.hasTempFiles());
}

TEST_CASE("wall .vtp: a closed polyline of 2-point lines with tension per element and per bead") {
    TempDir dir;
    const Snapshot s = handMade();
    const fs::path path = dir.path / "wall.vtp";
    writeWallVtp(s, path.string());
    const std::string xml = readFile(path);
    CHECK(attribute(xml, "NumberOfPoints") == 4);
    CHECK(attribute(xml, "NumberOfLines") == 4);
    // Element k joins bead k to k + 1, and the last closes the ring back to bead 0.
    CHECK(arrayIn(xml, "<Lines", "connectivity") == std::vector<double>{0, 1, 1, 2, 2, 3, 3, 0});
    CHECK(arrayIn(xml, "<Lines", "offsets") == std::vector<double>{2, 4, 6, 8});
    CHECK(arrayIn(xml, "<CellData", "tension_N") == s.wall_tension_N);
    const std::vector<double> bead_tension = arrayIn(xml, "<PointData", "tension_N");
    REQUIRE(bead_tension.size() == 4);
    // Bead 0 touches elements 3 and 0; tolerance: one rounding of the mean.
    CHECK(bead_tension[0] == rel(0.5 * (s.wall_tension_N[3] + s.wall_tension_N[0]), 1e-15));
    CHECK(bead_tension[2] == rel(0.5 * (s.wall_tension_N[1] + s.wall_tension_N[2]), 1e-15));
    CHECK(arrayIn(xml, "<PointData", "flagged") == std::vector<double>{0, 1, 0, 0});
    const std::vector<double> points = arrayIn(xml, "<Points", "");
    REQUIRE(points.size() == 12);
    CHECK(points[3] == s.wall_x_m[1]);
    CHECK(points[4] == s.wall_y_m[1]);
}

TEST_CASE("pvd collection: rewritten after each add, entries relative to the .pvd, no temp files left") {
    TempDir dir;
    fs::create_directories(dir.path / "frames");
    Snapshot s = handMade();
    PvdCollection pvd((dir.path / "run.pvd").string());
    const std::string f1 = (dir.path / "frames" / "a.vtp").string(), f2 = (dir.path / "frames" / "b.vtp").string();
    writeFluidVtp(s, f1);
    pvd.add(1e-4, f1);
    std::string xml = readFile(dir.path / "run.pvd");
    CHECK(xml.find("<VTKFile type=\"Collection\"") != std::string::npos);
    CHECK(xml.find("file=\"frames/a.vtp\"") != std::string::npos);
    CHECK(xml.find("frames/b.vtp") == std::string::npos);

    writeFluidVtp(s, f2);
    pvd.add(2e-4, f2, 0);
    pvd.add(2.5e-4, f2, 0);  // same file again: its entry is replaced, not duplicated
    xml = readFile(dir.path / "run.pvd");
    std::size_t datasets = 0;
    for (std::size_t at = xml.find("<DataSet"); at != std::string::npos; at = xml.find("<DataSet", at + 1)) ++datasets;
    CHECK(datasets == 2);
    CHECK(xml.find("timestep=\"0.00025000000000000001\"") != std::string::npos);  // 2.5e-4 at 17 digits
    CHECK(pvd.entries().size() == 2);
    CHECK_FALSE(dir.hasTempFiles());
}

TEST_CASE("VtkSeries writes fluid and wall files per snapshot and lists both parts") {
    TempDir dir;
    VtkSeries series(dir.path.string(), "cell");
    Snapshot s = handMade();
    series.write(s);
    s.step = 43;
    s.time_s = 2e-4;
    series.write(s);
    CHECK(fs::exists(dir.path / "cell_fluid_000000042.vtp"));
    CHECK(fs::exists(dir.path / "cell_wall_000000043.vtp"));
    const std::string xml = readFile(dir.path / "cell.pvd");
    CHECK(xml.find("part=\"1\" file=\"cell_wall_000000043.vtp\"") != std::string::npos);
    CHECK(series.collection().entries().size() == 4);
    // Each part's entry carries its snapshot's simulated time (17 digits: read back exactly), fluid part 0 and
    // wall part 1.
    auto timestep = [&](const std::string& part, const std::string& file) {
        std::smatch m;
        REQUIRE_MESSAGE(std::regex_search(xml, m, std::regex("timestep=\"([^\"]+)\" group=\"\" part=\"" + part +
                                                             "\" file=\"" + file + "\"")),
                        file);
        return std::stod(m[1]);
    };
    CHECK(timestep("0", "cell_fluid_000000042.vtp") == 1.25e-4);
    CHECK(timestep("1", "cell_wall_000000042.vtp") == 1.25e-4);
    CHECK(timestep("0", "cell_fluid_000000043.vtp") == 2e-4);
    CHECK(timestep("1", "cell_wall_000000043.vtp") == 2e-4);
    // The files hold the snapshot's values, not only the right names: the second fluid file's points are the
    // particle positions (x, y, 0) to the last digit.
    const std::vector<double> points = arrayIn(readFile(dir.path / "cell_fluid_000000043.vtp"), "<Points", "");
    REQUIRE(points.size() == 3 * s.fluid_x_m.size());
    for (std::size_t a = 0; a < s.fluid_x_m.size(); ++a) {
        CHECK(points[3 * a] == s.fluid_x_m[a]);
        CHECK(points[3 * a + 1] == s.fluid_y_m[a]);
        CHECK(points[3 * a + 2] == 0.0);
    }
}

TEST_CASE("writers throw std::runtime_error naming the path they cannot write") {
    const std::string missing = "/nonexistent_dir_for_cellsim_test/fluid.vtp";
    CHECK_THROWS_WITH_AS(writeFluidVtp(handMade(), missing), doctest::Contains(missing.c_str()), std::runtime_error);
    CHECK_THROWS_WITH_AS(writeWallVtp(handMade(), missing), doctest::Contains(missing.c_str()), std::runtime_error);
}

TEST_CASE("tissue .vtp: every fluid particle and wall bead carries its cell's id; a single cell's are all 0") {
    TempDir dir;
    // Two rings of two beads each and fluid cells of 1 and 2 particles: cell ids by hand.
    Snapshot s = handMade();
    s.wall_ring_start = {0, 2, 4};
    s.fluid_cell_start = {0, 1, 3};
    writeFluidVtp(s, (dir.path / "fluid.vtp").string());
    writeWallVtp(s, (dir.path / "wall.vtp").string());
    CHECK(arrayIn(readFile(dir.path / "fluid.vtp"), "<PointData", "cell_id") == std::vector<double>{0, 1, 1});
    CHECK(arrayIn(readFile(dir.path / "wall.vtp"), "<PointData", "cell_id") == std::vector<double>{0, 0, 1, 1});
    const Snapshot one = handMade();
    writeFluidVtp(one, (dir.path / "fluid1.vtp").string());
    writeWallVtp(one, (dir.path / "wall1.vtp").string());
    CHECK(arrayIn(readFile(dir.path / "fluid1.vtp"), "<PointData", "cell_id") == std::vector<double>{0, 0, 0});
    CHECK(arrayIn(readFile(dir.path / "wall1.vtp"), "<PointData", "cell_id") == std::vector<double>{0, 0, 0, 0});
}
