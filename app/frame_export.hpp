#pragma once
// Frame export off the simulation thread: snapshots are rendered on a thread of their own (with its own
// OSMesa context) and encoded to PNG on the PngWriterQueue's thread and/or to an H.264 MP4 on the
// VideoWriterQueue's thread, so the engine keeps stepping.
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "engine/snapshot.hpp"
#include "render/render_options.hpp"
#include "render/video_writer.hpp"

namespace cellsim::app {

class FrameExporter {
public:
    // video: "" for none; else every enqueued frame is also a frame of this MP4 file (fps frames per second).
    FrameExporter(render::RenderOptions options, std::size_t max_pending = 4, std::filesystem::path video = {},
                  int fps = 25);
    ~FrameExporter();  // renders and writes what is queued, then joins
    FrameExporter(const FrameExporter&) = delete;
    FrameExporter& operator=(const FrameExporter&) = delete;

    // Queue one frame (png "" = to the video only); blocks only while max_pending frames wait (bounded memory).
    // `written` (optional) runs once the PNG is whole at its path, frames in order (the manifest line goes in
    // there); with no PNG it does not run.
    void enqueue(Snapshot snapshot, std::filesystem::path png, std::function<void()> written = {});
    // Two snapshots side by side at one scale (compare mode), as one frame; `written` as for enqueue().
    void enqueuePair(Snapshot a, Snapshot b, std::string label_a, std::string label_b, std::filesystem::path png,
                     std::function<void()> written = {});
    // Frames rendered and encoded so far (for the progress line).
    int framesDone() const;
    // The video's encoder ("libx264"), once the first frame has opened it; "" before.
    std::string videoCodec() const;
    // Wait until every queued frame is on disk; rethrows the first rendering or writing failure.
    void flush();
    // Renders and writes what is queued, closes the video (its index written, renamed into place), stops the
    // thread; rethrows the first failure. Nothing can be queued after it.
    void finish();

private:
    void run();
    struct Job {
        Snapshot snapshot;
        std::filesystem::path png;
        std::function<void()> written;
        bool pair = false;
        Snapshot second;
        std::string label_a, label_b;
    };
    void push(Job job);
    render::RenderOptions options_;
    std::size_t max_pending_;
    std::filesystem::path video_;
    int fps_ = 25;
    int done_ = 0;
    std::string codec_;
    mutable std::mutex mutex_;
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
