// The headless picture commands end to end: frames scheduled by simulated time with their manifest, and the
// figure-3 pair. Runs the real binary, decodes the PNGs it wrote.
#include <doctest/doctest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include "render/video_writer.hpp"

namespace fs = std::filesystem;

namespace {

int runCli(const std::string& args) {
    const int status = std::system((std::string(CELLSIM_BINARY) + " " + args + " >/dev/null 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Png {
    int w = 0, h = 0;
    bool uniform = true;
};

Png decode(const fs::path& p) {
    Png png;
    int channels = 0;
    unsigned char* data = stbi_load(p.c_str(), &png.w, &png.h, &channels, 4);
    REQUIRE_MESSAGE(data != nullptr, "cannot decode ", p.string());
    for (int i = 1; i < png.w * png.h; ++i)
        if (std::memcmp(data + 4 * i, data, 4) != 0) {
            png.uniform = false;
            break;
        }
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
    for (int i = 0; i < 3; ++i) {
        const Png png = decode(dir / ("frame_00000" + std::to_string(i) + ".png"));
        CHECK(png.w == 200);
        CHECK(png.h == 150);
        CHECK_FALSE(png.uniform);
    }
    CHECK_FALSE(fs::exists(dir / "frame_000003.png"));
    fs::remove_all(dir);
}

TEST_CASE("cellsim figure3: fresh, dried and side-by-side PNGs of the stated size") {
    const fs::path dir = fs::temp_directory_path() / ("cellsim_figure3_cli_test_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    REQUIRE(runCli("figure3 --size 256x240 --out " + dir.string()) == 0);
    for (const char* f : {"fresh.png", "dried.png"}) {
        const Png png = decode(dir / f);
        CHECK(png.w == 256);
        CHECK(png.h == 240);
        CHECK_FALSE(png.uniform);
    }
    const Png both = decode(dir / "figure3.png");
    CHECK(both.w > 2 * 256);  // two panels and the gap between them
    CHECK(both.h == 240);
    CHECK_FALSE(both.uniform);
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
    CHECK(info.duration_s == doctest::Approx(2.1).epsilon(0.01));  // 21 frames of 0.1 s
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
