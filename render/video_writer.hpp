#pragma once
// H.264 video in an MP4 file (the format slides and browsers play), with FFmpeg's libavcodec (libx264),
// libavformat and libswscale from Debian. Frames are top-down RGBA; odd sizes lose their last column or row
// (4:2:0 chroma needs even sides). The file is written to "<path>.tmp-<pid>" and renamed on finish(), so a
// reader never sees a half-written video. VideoWriterQueue encodes on a thread of its own.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace cellsim::render {

struct VideoSettings {
    int width_px = 0, height_px = 0;
    int frames_per_second = 25;  // playback rate [frames/s]
    int quality_crf = 20;        // x264 constant rate factor: 18 near lossless ... 28 small; 20 keeps thin lines
};

class VideoWriter {
public:
    // Throws std::runtime_error naming the path when the file or the encoder cannot be opened.
    VideoWriter(const std::filesystem::path& path, const VideoSettings& settings);
    ~VideoWriter();  // without finish(): the temporary file is removed
    VideoWriter(const VideoWriter&) = delete;
    VideoWriter& operator=(const VideoWriter&) = delete;

    void addFrame(const std::vector<std::uint8_t>& rgba);  // width_px * height_px * 4 bytes, top-down
    void finish();                                         // flushes the encoder, writes the index, renames
    int frames() const { return frames_; }
    const std::string& codecName() const { return codec_name_; }  // "libx264", or the fallback used

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    int frames_ = 0;
    std::string codec_name_;
};

// VideoWriter on a background thread: add() copies the frame into a bounded queue and returns, so the
// simulation (or the window) goes on while the frame is encoded.
class VideoWriterQueue {
public:
    VideoWriterQueue(const std::filesystem::path& path, const VideoSettings& settings, std::size_t max_pending = 8);
    ~VideoWriterQueue();  // finishes the file if finish() was not called (errors are then dropped)
    VideoWriterQueue(const VideoWriterQueue&) = delete;
    VideoWriterQueue& operator=(const VideoWriterQueue&) = delete;

    void add(std::vector<std::uint8_t> rgba);  // blocks while max_pending frames wait
    void finish();                             // encodes what is queued, closes the file; rethrows a failure
    std::size_t pending() const;
    int written() const;                       // frames encoded so far
    const std::string& codecName() const { return codec_name_; }

private:
    void run();
    std::unique_ptr<VideoWriter> writer_;
    std::string codec_name_;
    const std::size_t max_pending_;
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<std::vector<std::uint8_t>> frames_;
    bool busy_ = false, stopping_ = false, finished_ = false;
    int written_ = 0;
    std::exception_ptr error_;
    std::thread worker_;
};

// What a decoder finds in a video file (tests and the progress line): frames decoded, size, duration.
struct VideoInfo {
    int frames = 0;
    int width_px = 0, height_px = 0;
    double duration_s = 0;
    double frames_per_second = 0;
    std::string codec;  // "h264"
    std::string container;  // "mov,mp4,m4a,3gp,3g2,mj2"
};
VideoInfo probeVideo(const std::filesystem::path& path);  // decodes every frame; throws std::runtime_error

}  // namespace cellsim::render
