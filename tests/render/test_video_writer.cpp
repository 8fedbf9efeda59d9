// The H.264 MP4 writer, checked by decoding what it wrote with the same FFmpeg libraries.
#include <doctest/doctest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <vector>

#include "render/video_writer.hpp"
#include "../si_approx.hpp"

using cellsim::test::rel;

namespace fs = std::filesystem;
using namespace cellsim::render;

namespace {

std::vector<std::uint8_t> solid(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * h * 4);
    for (std::size_t i = 0; i < rgba.size(); i += 4) {
        rgba[i] = r;
        rgba[i + 1] = g;
        rgba[i + 2] = b;
        rgba[i + 3] = 255;
    }
    return rgba;
}

fs::path scratch(const char* name) { return fs::temp_directory_path() / (std::string(name) + std::to_string(::getpid()) + ".mp4"); }

}  // namespace

TEST_CASE("video: every frame added is in the file, at the size and rate asked (the encoder's delay flushed)") {
    const fs::path path = scratch("cellsim_video_writer_");
    {
        VideoWriter writer(path, VideoSettings{66, 50, 15, 20});
        CHECK(writer.codecName() == "libx264");
        for (int i = 0; i < 30; ++i) writer.addFrame(solid(66, 50, static_cast<std::uint8_t>(8 * i), 100, 200));
        CHECK_FALSE(fs::exists(path));  // written under a temporary name until finished
        writer.finish();
    }
    const VideoInfo info = probeVideo(path);
    CHECK(info.codec == "h264");
    CHECK(info.frames == 30);
    CHECK(info.width_px == 66);
    CHECK(info.height_px == 50);
    CHECK(info.frames_per_second == doctest::Approx(15.0));
    CHECK(info.duration_s == rel(2.0, 0.01));  // 30 frames of 1/15 s
    fs::remove(path);
}

TEST_CASE("video: odd sizes drop the last column and row (4:2:0 needs even sides), and the queue encodes off-thread") {
    const fs::path path = scratch("cellsim_video_queue_");
    {
        VideoWriterQueue queue(path, VideoSettings{65, 49, 25, 20}, 2);
        for (int i = 0; i < 10; ++i) queue.add(solid(65, 49, 255, static_cast<std::uint8_t>(20 * i), 0));
        queue.finish();
        CHECK(queue.written() == 10);
    }
    const VideoInfo info = probeVideo(path);
    CHECK(info.frames == 10);
    CHECK(info.width_px == 64);
    CHECK(info.height_px == 48);
    fs::remove(path);
}

TEST_CASE("video: a writer destroyed without finish leaves no file, and a wrong frame size is refused") {
    const fs::path path = scratch("cellsim_video_abandoned_");
    {
        VideoWriter writer(path, VideoSettings{64, 48, 25, 20});
        writer.addFrame(solid(64, 48, 0, 0, 0));
        CHECK_THROWS_AS(writer.addFrame(solid(32, 48, 0, 0, 0)), std::invalid_argument);
    }
    CHECK_FALSE(fs::exists(path));
    for (const auto& e : fs::directory_iterator(fs::temp_directory_path()))
        CHECK(e.path().filename().string().find(path.filename().string() + ".tmp") == std::string::npos);
    CHECK_THROWS(VideoWriter("/nonexistent-dir/x.mp4", VideoSettings{64, 48, 25, 20}));
}
