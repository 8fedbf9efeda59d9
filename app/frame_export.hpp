#pragma once
// Frame export off the simulation thread: snapshots are rendered on a thread of their own (with its own
// OSMesa context) and encoded to PNG on the PngWriterQueue's thread, so the engine keeps stepping.
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "engine/snapshot.hpp"
#include "render/render_options.hpp"

namespace cellsim::app {

class FrameExporter {
public:
    FrameExporter(render::RenderOptions options, std::size_t max_pending = 4);
    ~FrameExporter();  // renders and writes what is queued, then joins
    FrameExporter(const FrameExporter&) = delete;
    FrameExporter& operator=(const FrameExporter&) = delete;

    // Queue one frame; blocks only while max_pending frames wait (bounded memory). `written` (optional) runs
    // once the PNG is whole at its path, frames in order (the manifest line goes in there).
    void enqueue(Snapshot snapshot, std::filesystem::path png, std::function<void()> written = {});
    // Wait until every queued frame is on disk; rethrows the first rendering or writing failure.
    void flush();

private:
    void run();
    struct Job {
        Snapshot snapshot;
        std::filesystem::path png;
        std::function<void()> written;
    };
    render::RenderOptions options_;
    std::size_t max_pending_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<Job> jobs_;
    bool busy_ = false, stop_ = false;
    std::string error_;
    std::thread thread_;
};

render::Field fieldFromName(const std::string& name);  // pressure, density, speed, mass; throws InputError
// "1024x768" -> width, height; throws InputError naming the option.
void parseSize(const std::string& text, int& width_px, int& height_px);

}  // namespace cellsim::app
