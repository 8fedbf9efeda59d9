// The headless picture commands end to end: frames scheduled by simulated time with their manifest, and the
// figure-3 pair. Runs the real binary, decodes the PNGs it wrote.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include "render/video_writer.hpp"
#include "si_approx.hpp"

using cellsim::test::rel;

namespace fs = std::filesystem;

namespace {

// Runs the binary; its standard error goes to `log` when given.
int runCli(const std::string& args, const fs::path& log = "/dev/null") {
    const int status =
        std::system((std::string(CELLSIM_BINARY) + " " + args + " >/dev/null 2>" + log.string()).c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Png {
    int w = 0, h = 0;
    bool uniform = true;
    long differs_from_corner = 0;  // pixels not of the background colour (the top-left pixel's)
};

Png decode(const fs::path& p) {
    Png png;
    int channels = 0;
    unsigned char* data = stbi_load(p.c_str(), &png.w, &png.h, &channels, 4);
    REQUIRE_MESSAGE(data != nullptr, "cannot decode ", p.string());
    for (int i = 1; i < png.w * png.h; ++i)
        if (std::memcmp(data + 4 * i, data, 4) != 0) ++png.differs_from_corner;
    png.uniform = png.differs_from_corner == 0;
    stbi_image_free(data);
    return png;
}

std::vector<std::string> lines(const fs::path& p) {
    std::ifstream in(p);
    std::vector<std::string> out;
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

}  // namespace

TEST_CASE("cellsim render: frames by simulated time, manifest rows, PNG size") {
    const fs::path dir = fs::temp_directory_path() / ("cellsim_render_cli_test_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    REQUIRE(runCli("render --scene fresh_cell --until 2e-6 --every 1e-6 --size 200x150 --out " + dir.string()) == 0);
    const auto manifest = lines(dir / "manifest.csv");
    REQUIRE(manifest.size() == 4);  // header + frames at t = 0, 1, 2 us
    CHECK(manifest[0] == "file,t_s,turgor_Pa,X_over_X0");
    CHECK(manifest[2].rfind("frame_000001.png,", 0) == 0);
    // The rows' values: each frame is the last step at or before its time on the 1 us schedule (within one step,
    // dt <= 2e-8 s), and the cell inflates from turgor 0: the first microsecond's contact transient, then a
    // positive turgor as water flows in (fresh_cell); X/X0 of the start is 1.
    std::vector<std::vector<double>> rows;
    for (std::size_t i = 1; i < manifest.size(); ++i) {
        std::vector<double> v;
        std::stringstream line(manifest[i].substr(manifest[i].find(',') + 1));
        for (std::string cell; std::getline(line, cell, ',');) v.push_back(std::stod(cell));
        REQUIRE(v.size() == 3);
        rows.push_back(v);
    }
    for (std::size_t i = 0; i < 3; ++i) {
        CHECK(rows[i][0] <= 1e-6 * static_cast<double>(i));
        CHECK(rows[i][0] > 1e-6 * static_cast<double>(i) - 2e-8);
    }
    CHECK(rows[0][1] == 0.0);
    CHECK(rows[0][2] == 1.0);
    CHECK(rows[2][1] > 10e3);
    CHECK(rows[2][1] != rows[1][1]);
    for (int i = 0; i < 3; ++i) {
        const Png png = decode(dir / ("frame_00000" + std::to_string(i) + ".png"));
        CHECK(png.w == 200);
        CHECK(png.h == 150);
        CHECK_FALSE(png.uniform);
    }
    CHECK_FALSE(fs::exists(dir / "frame_000003.png"));
    fs::remove_all(dir);
}

namespace {
// The figure3 command's summary line: "figure3: fresh X/X0 1.000, dried X/X0 0.3.., A/A0 0...".
struct Figure3Summary {
    bool found = false;
    double fresh_x = 0, dried_x = 0, dried_a = 0;
};
Figure3Summary figure3Summary(const fs::path& log) {
    Figure3Summary f;
    for (const std::string& l : lines(log))
        f.found = f.found || std::sscanf(l.c_str(), "figure3: fresh X/X0 %lf, dried X/X0 %lf, A/A0 %lf", &f.fresh_x,
                                         &f.dried_x, &f.dried_a) == 3;
    return f;
}
}  // namespace

TEST_CASE("cellsim figure3: fresh, dried and side-by-side PNGs of the stated size") {
    const fs::path dir = fs::temp_directory_path() / ("cellsim_figure3_cli_test_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    REQUIRE(runCli("figure3 --size 256x240 --out " + dir.string(), dir / "log.txt") == 0);
    const Figure3Summary f3 = figure3Summary(dir / "log.txt");
    REQUIRE(f3.found);
    const double fresh_x = f3.fresh_x, dried_x = f3.dried_x, dried_a = f3.dried_a;
    CHECK(fresh_x == 1.0);     // the fresh state is its own reference
    CHECK(dried_x < 0.4);      // strongly dried (the command's X/X0 ~ 0.3)
    CHECK(dried_a < 0.6);      // and shrunk with it
    Png panel[2];
    for (int i = 0; i < 2; ++i) {
        panel[i] = decode(dir / (i == 0 ? "fresh.png" : "dried.png"));
        CHECK(panel[i].w == 256);
        CHECK(panel[i].h == 240);
        CHECK_FALSE(panel[i].uniform);
    }
    // Same scale in both panels: the dried cell covers fewer pixels than the fresh one.
    CHECK(panel[1].differs_from_corner < panel[0].differs_from_corner);
    const Png both = decode(dir / "figure3.png");
    CHECK(both.w > 2 * 256);  // two panels and the gap between them
    CHECK(both.h == 240);
    CHECK_FALSE(both.uniform);
    fs::remove_all(dir);
}

TEST_CASE("cellsim figure3 --scene: one run, its fresh reference beside its end state, a scene without one refused") {
    const fs::path dir = fs::temp_directory_path() / ("cellsim_figure3_scene_test_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    // drying_cell cut after its first drying stage (Psi_e = -0.15 MPa, turgor 150 kPa, X/X0 ~ 0.975): a short run
    // whose end differs from its fresh state.
    std::ifstream in(std::string(CELLSIM_SCENE_DIR) + "/drying_cell.toml");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::size_t cut = text.find("[[stage]]");
    for (int i = 0; i < 2 && cut != std::string::npos; ++i) cut = text.find("[[stage]]", cut + 1);
    REQUIRE(cut != std::string::npos);
    std::ofstream(dir / "short.toml") << text.substr(0, cut);
    REQUIRE(runCli("figure3 --size 200x200 --scene " + (dir / "short.toml").string() + " --out " + (dir / "fig").string(),
                   dir / "log.txt") == 0);
    const Figure3Summary f3 = figure3Summary(dir / "log.txt");
    REQUIRE(f3.found);
    const double fresh_x = f3.fresh_x, dried_x = f3.dried_x, dried_a = f3.dried_a;
    CHECK(fresh_x == 1.0);  // the left panel is the run's own fresh reference
    // The right panel is the end of the same run: X/X0 = Pi_ref / (Psi_e - P) = -300 / (-150 - 158) kPa ~ 0.975
    // (docs/drying.md: 0.977 at -0.15 MPa), neither the fresh state nor a flaccid one.
    CHECK(dried_x < 0.99);
    CHECK(dried_x > 0.95);
    CHECK(dried_a < 1.0);
    for (const char* f : {"fresh.png", "dried.png"}) {
        const Png p = decode(dir / "fig" / f);
        CHECK(p.w == 200);
        CHECK(p.h == 200);
        CHECK_FALSE(p.uniform);
    }
    CHECK(decode(dir / "fig" / "figure3.png").w > 400);
    // wall_only sets no fresh reference: refused before any run (exit 2), nothing written.
    CHECK(runCli("figure3 --scene wall_only --out " + (dir / "none").string(), dir / "log2.txt") == 2);
    CHECK_FALSE(fs::exists(dir / "none" / "figure3.png"));
    fs::remove_all(dir);
}

TEST_CASE("cellsim render: --every shorter than the time step is refused, nothing written") {
    const fs::path dir = fs::temp_directory_path() / ("cellsim_render_every_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    // 1e-300 s wrote tens of thousands of identical frames at t = 0 before this was refused.
    CHECK(runCli("render --scene fresh_cell --until 1e-6 --every 1e-300 --size 64x64 --out " + dir.string()) == 2);
    CHECK(runCli("render --scene fresh_cell --until 1e-6 --every 1e-9 --size 64x64 --out " + dir.string()) == 2);
    CHECK(runCli("render --scene fresh_cell --until 1 --every 1e-8 --size 64x64 --out " + dir.string()) == 2);  // 1e8 frames
    CHECK_FALSE(fs::exists(dir));
}

TEST_CASE("cellsim render: an interrupted render's manifest lists exactly its whole frames, and a rerun clears old ones") {
    const fs::path dir = fs::temp_directory_path() / ("cellsim_render_killed_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    // Killed (SIGKILL) while writing frames: 2000 frames, ten times a render that finished within the 3 s it is
    // given on an idle machine.
    const std::string kill = "sh -c '" + std::string(CELLSIM_BINARY) +
                             " render --scene fresh_cell --until 2000e-6 --every 1e-6 --size 256x256 --out " + dir.string() +
                             " > /dev/null 2>&1 & p=$!; sleep 3; kill -9 $p; wait $p' > /dev/null 2>&1";
    std::system(kill.c_str());
    REQUIRE(fs::exists(dir / "PARTIAL"));  // the marker: this folder's run did not finish
    const auto manifest = lines(dir / "manifest.csv");
    REQUIRE(manifest.size() >= 2);  // header and at least one frame in 3 s
    CHECK(manifest[0] == "file,t_s,turgor_Pa,X_over_X0");
    std::size_t frames = 0;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().rfind("frame_", 0) == 0 && e.path().extension() == ".png") ++frames;
    for (std::size_t i = 1; i < manifest.size(); ++i) {
        const std::string file = manifest[i].substr(0, manifest[i].find(','));
        CHECK(std::count(manifest[i].begin(), manifest[i].end(), ',') == 3);
        CHECK(decode(dir / file).w == 256);  // each listed frame is whole
    }
    // At most the frame being renamed when the kill came is on disk without its line.
    CHECK(frames >= manifest.size() - 1);
    CHECK(frames <= manifest.size());
    // A shorter rerun into the same folder leaves only its own frames.
    REQUIRE(runCli("render --scene fresh_cell --until 2e-6 --every 1e-6 --size 64x64 --out " + dir.string()) == 0);
    std::size_t now = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (name.rfind("frame_", 0) == 0) ++now;
        CHECK_MESSAGE(name.find(".tmp") == std::string::npos, name);
    }
    CHECK(now == 3);
    CHECK(lines(dir / "manifest.csv").size() == 4);
    CHECK_FALSE(fs::exists(dir / "PARTIAL"));
    fs::remove_all(dir);
}

TEST_CASE("cellsim render --video: an H.264 MP4 with one frame per scheduled time, at the frame rate asked") {
    const fs::path dir = fs::temp_directory_path() / ("cellsim_video_cli_test_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    const fs::path video = dir / "lesson.mp4";
    // 0 ... 20 us every 1 us: 21 frames; at 10 frames/s that is 2.1 s of video.
    REQUIRE(runCli("render --scene fresh_cell --until 20e-6 --every 1e-6 --size 320x240 --fps 10 --video " +
                   video.string()) == 0);
    const cellsim::render::VideoInfo info = cellsim::render::probeVideo(video);
    MESSAGE("decoded " << info.frames << " frames " << info.width_px << "x" << info.height_px << " " << info.codec
                       << " in " << info.container << ", " << info.duration_s << " s at " << info.frames_per_second);
    CHECK(info.codec == "h264");
    CHECK(info.container.find("mp4") != std::string::npos);
    CHECK(info.frames == 21);
    CHECK(info.width_px == 320);
    CHECK(info.height_px == 240);
    CHECK(info.frames_per_second == doctest::Approx(10.0));
    CHECK(info.duration_s == rel(2.1, 0.01));  // 21 frames of 0.1 s
    CHECK_FALSE(fs::exists(dir / "manifest.csv"));                 // no --out: the video only
    // Side by side: two runs at the same simulated time, one frame twice as wide (plus the gap).
    const fs::path pair = dir / "compare.mp4";
    REQUIRE(runCli("render --compare fresh_cell fresh_cell:osmotic_transport.permeability_m_Pa_s=1e-6 --until 4e-6 "
                   "--every 1e-6 --size 320x240 --video " + pair.string() + " --out " + (dir / "pair").string()) == 0);
    const cellsim::render::VideoInfo both = cellsim::render::probeVideo(pair);
    CHECK(both.frames == 5);
    CHECK(both.height_px == 240);
    CHECK(both.width_px >= 2 * 320);
    const auto manifest = lines(dir / "pair" / "manifest.csv");
    REQUIRE(manifest.size() == 6);
    CHECK(manifest[0] == "file,t_s,turgor_a_Pa,X_over_X0_a,turgor_b_Pa,X_over_X0_b");
    const Png first = decode(dir / "pair" / "frame_000000.png");
    CHECK(first.w == both.width_px);
    fs::remove_all(dir);
}

TEST_CASE("cellsim render: bad video options exit 2 and write nothing") {
    const fs::path dir = fs::temp_directory_path() / ("cellsim_video_bad_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    CHECK(runCli("render --scene fresh_cell --until 2e-6 --video " + (dir / "x.avi").string()) == 2);
    CHECK(runCli("render --scene fresh_cell --until 2e-6 --fps 0 --video " + (dir / "x.mp4").string()) != 0);
    CHECK(runCli("render --scene fresh_cell --until 2e-6") == 2);  // neither --out nor --video
    CHECK(runCli("render --compare fresh_cell --until 2e-6 --video " + (dir / "x.mp4").string()) != 0);
    CHECK_FALSE(fs::exists(dir / "x.mp4"));
    fs::remove_all(dir);
}
