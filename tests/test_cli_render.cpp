// The headless picture commands end to end: frames scheduled by simulated time with their manifest, and the
// figure-3 pair. Runs the real binary, decodes the PNGs it wrote.
#include <doctest/doctest.h>

#include <algorithm>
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

TEST_CASE("cellsim render: --every shorter than the time step is refused, nothing written") {
    const fs::path dir = fs::temp_directory_path() / ("cellsim_render_every_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    // 1e-300 s wrote tens of thousands of identical frames at t = 0 before this was refused.
    CHECK(runCli("render --scene fresh_cell --until 1e-6 --every 1e-300 --size 64x64 --out " + dir.string()) == 2);
    CHECK(runCli("render --scene fresh_cell --until 1e-6 --every 1e-9 --size 64x64 --out " + dir.string()) == 2);
    CHECK(runCli("render --scene fresh_cell --until 1 --every 1e-8 --size 64x64 --out " + dir.string()) == 2);  // 1e8 frames
    CHECK_FALSE(fs::exists(dir));
}

TEST_CASE("cellsim render: an interrupted render's manifest lists exactly its whole frames; a rerun clears old ones") {
    const fs::path dir = fs::temp_directory_path() / ("cellsim_render_killed_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    // Killed (SIGKILL) while writing frames: long enough (200 frames) not to finish in the 3 s it is given.
    const std::string kill = "sh -c '" + std::string(CELLSIM_BINARY) +
                             " render --scene fresh_cell --until 200e-6 --every 1e-6 --size 256x256 --out " + dir.string() +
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
