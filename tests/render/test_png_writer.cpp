// PNG export: lossless round trip, atomic write, errors that name the path, the background queue.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <stb/stb_image.h>  // decoder from libstb

#include "render/png_writer.hpp"

using namespace cellsim::render;
namespace fs = std::filesystem;

namespace {

std::vector<std::uint8_t> gradient(int w, int h, int seed) {
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * h * 4);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * w + x) * 4];
            p[0] = static_cast<std::uint8_t>(x * 7 + seed);
            p[1] = static_cast<std::uint8_t>(y * 13);
            p[2] = static_cast<std::uint8_t>((x ^ y) + seed);
            p[3] = 255;
        }
    }
    return rgba;
}

std::vector<std::uint8_t> decodeFile(const fs::path& path, int& w, int& h) {
    int channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
    REQUIRE(data != nullptr);
    std::vector<std::uint8_t> rgba(data, data + static_cast<std::size_t>(w) * h * 4);
    stbi_image_free(data);
    return rgba;
}

// "f<i>.png" (snprintf: GCC 12 warns falsely, -Wrestrict, on "f" + std::to_string(i)).
std::string frameName(int i) {
    char name[32];
    std::snprintf(name, sizeof name, "f%d.png", i);
    return name;
}

// A fresh directory per test under the system temp dir.
struct TempDir {
    fs::path path;
    TempDir() {
        path = fs::temp_directory_path() / ("cellsim_png_test_" + std::to_string(::getpid()));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
    std::size_t entries() const { return static_cast<std::size_t>(std::distance(fs::directory_iterator(path), {})); }
};

}  // namespace

TEST_CASE("writePngAtomic writes a PNG that decodes to the same pixels, and leaves no temp file") {
    TempDir dir;
    const std::vector<std::uint8_t> rgba = gradient(37, 23, 5);  // odd sizes: no row padding assumptions
    const fs::path path = dir.path / "frame.png";
    writePngAtomic(path, 37, 23, rgba);
    int w = 0, h = 0;
    const std::vector<std::uint8_t> decoded = decodeFile(path, w, h);
    CHECK(w == 37);
    CHECK(h == 23);
    CHECK(decoded == rgba);  // PNG is lossless: exact
    CHECK(dir.entries() == 1);
    // Overwriting an existing file works (rename replaces it).
    writePngAtomic(path, 37, 23, gradient(37, 23, 99));
    CHECK(decodeFile(path, w, h) == gradient(37, 23, 99));
    CHECK(dir.entries() == 1);
}

TEST_CASE("writePngAtomic throws std::runtime_error naming the path") {
    TempDir dir;
    const fs::path missing = dir.path / "no_such_dir" / "frame.png";
    try {
        writePngAtomic(missing, 4, 4, gradient(4, 4, 0));
        FAIL("no exception");
    } catch (const std::runtime_error& e) {
        CHECK(std::string(e.what()).find(missing.string()) != std::string::npos);
    }
    // Wrong buffer size: also a runtime_error with the path.
    const fs::path path = dir.path / "bad.png";
    CHECK_THROWS_WITH_AS(writePngAtomic(path, 4, 4, std::vector<std::uint8_t>(10)),
                         doctest::Contains(path.string().c_str()), std::runtime_error);
    CHECK(dir.entries() == 0);
}

TEST_CASE("PngWriterQueue writes every queued image, and flush reports failures once") {
    TempDir dir;
    {
        PngWriterQueue queue(2);  // smaller than the number of jobs: enqueue must block, not drop
        for (int i = 0; i < 6; ++i) {
            queue.enqueue(dir.path / frameName(i), 16, 8, gradient(16, 8, i));
        }
        queue.flush();
        CHECK(queue.pending() == 0);
        for (int i = 0; i < 6; ++i) {
            int w = 0, h = 0;
            CHECK(decodeFile(dir.path / frameName(i), w, h) == gradient(16, 8, i));
        }
        const fs::path bad = dir.path / "missing" / "x.png";
        queue.enqueue(bad, 16, 8, gradient(16, 8, 0));
        queue.enqueue(dir.path / "after.png", 16, 8, gradient(16, 8, 1));  // still written after a failure
        CHECK_THROWS_WITH_AS(queue.flush(), doctest::Contains(bad.string().c_str()), std::runtime_error);
        CHECK(fs::exists(dir.path / "after.png"));
        CHECK_NOTHROW(queue.flush());  // the error was reported once
        // The destructor writes what is still queued.
        queue.enqueue(dir.path / "last.png", 16, 8, gradient(16, 8, 2));
    }
    CHECK(fs::exists(dir.path / "last.png"));
}
