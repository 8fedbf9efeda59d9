#pragma once
// PNG export. Encoding costs more than drawing, so PngWriterQueue moves it off the simulation thread.
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <exception>
#include <filesystem>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace cellsim::render {

// Libpng: an opaque RGB PNG, "up" filter, zlib level 3 (what every frame uses). Stb: stb_image_write's RGBA
// encoder, kept to compare against (render_bench).
enum class PngEncoder { Libpng, Stb };

// Encodes top-down RGBA rows (width * height * 4 bytes) as a PNG in memory (libpng drops the alpha byte:
// frames are opaque). Throws std::invalid_argument on a size mismatch, std::runtime_error if encoding fails.
std::vector<std::uint8_t> encodePng(int width_px, int height_px, const std::vector<std::uint8_t>& rgba,
                                    PngEncoder encoder = PngEncoder::Libpng);

// Writes the PNG to "<path>.tmp-<pid>-<n>" in the same directory, then renames it over path,
// so a reader (a movie encoder, a file watcher) never sees a half-written file.
// Throws std::runtime_error naming the path on any failure (the temp file is removed).
void writePngAtomic(const std::filesystem::path& path, int width_px, int height_px,
                    const std::vector<std::uint8_t>& rgba);

// One background thread that runs writePngAtomic for queued images, in order.
class PngWriterQueue {
public:
    // max_pending: enqueue() blocks while this many images wait, bounding the memory held
    // (a 2048² frame is 16 MB) when the simulation outruns the encoder.
    explicit PngWriterQueue(std::size_t max_pending = 8);
    // Writes everything still queued, then joins. Errors at this point are dropped: call
    // flush() first to see them.
    ~PngWriterQueue();
    PngWriterQueue(const PngWriterQueue&) = delete;
    PngWriterQueue& operator=(const PngWriterQueue&) = delete;

    // `written` (optional) runs on the writer thread once the file is whole at its path, in queue order.
    void enqueue(std::filesystem::path path, int width_px, int height_px, std::vector<std::uint8_t> rgba,
                 std::function<void()> written = {});
    // Blocks until every queued image is written; then rethrows the first failure since the
    // last flush, if any (later images were still attempted).
    void flush();
    std::size_t pending() const;  // queued or being written

private:
    struct Job {
        std::filesystem::path path;
        int width_px, height_px;
        std::vector<std::uint8_t> rgba;
        std::function<void()> written;
    };
    void run();

    const std::size_t max_pending_;
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<Job> jobs_;
    bool busy_ = false;       // the worker holds a job outside the deque
    bool stopping_ = false;
    std::exception_ptr first_error_;
    std::thread worker_;      // last: starts after everything it uses exists
};

}  // namespace cellsim::render
