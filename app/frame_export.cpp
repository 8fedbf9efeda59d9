#include "app/frame_export.hpp"

#include "engine/core/input_error.hpp"
#include "render/headless_renderer.hpp"
#include "render/png_writer.hpp"

namespace cellsim::app {

FrameExporter::FrameExporter(render::RenderOptions options, std::size_t max_pending)
    : options_(std::move(options)), max_pending_(max_pending), thread_([this] { run(); }) {}

FrameExporter::~FrameExporter() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    changed_.notify_all();
    thread_.join();
}

void FrameExporter::enqueue(Snapshot snapshot, std::filesystem::path png, std::function<void()> written) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return jobs_.size() < max_pending_ || !error_.empty(); });
    jobs_.push_back({std::move(snapshot), std::move(png), std::move(written)});
    changed_.notify_all();
}

void FrameExporter::flush() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return (jobs_.empty() && !busy_) || !error_.empty(); });
    if (!error_.empty()) throw std::runtime_error(error_);
}

void FrameExporter::run() {
    try {
        render::HeadlessRenderer renderer;
        render::PngWriterQueue writer;
        while (true) {
            Job job;
            {
                std::unique_lock<std::mutex> lock(mutex_);
                changed_.wait(lock, [&] { return !jobs_.empty() || stop_; });
                if (jobs_.empty()) break;
                job = std::move(jobs_.front());
                jobs_.pop_front();
                busy_ = true;
            }
            changed_.notify_all();
            writer.enqueue(job.png, options_.width_px, options_.height_px, renderer.renderRGBA(job.snapshot, options_),
                           std::move(job.written));
            bool idle = false;
            {
                std::lock_guard<std::mutex> lock(mutex_);
                idle = jobs_.empty();
            }
            // Report "done" only once the encoder has written everything handed to it.
            if (idle) writer.flush();
            {
                std::lock_guard<std::mutex> lock(mutex_);
                busy_ = false;
            }
            changed_.notify_all();
        }
        writer.flush();
    } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mutex_);
        error_ = e.what();
        busy_ = false;
        changed_.notify_all();
    }
}

render::Field fieldFromName(const std::string& name) {
    if (name == "pressure") return render::Field::Pressure;
    if (name == "density") return render::Field::Density;
    if (name == "speed") return render::Field::Speed;
    if (name == "mass") return render::Field::Mass;
    throw InputError("--field " + name + ": expected one of pressure, density, speed, mass");
}

void parseSize(const std::string& text, int& w, int& h) {
    const auto x = text.find('x');
    try {
        if (x == std::string::npos) throw std::invalid_argument("no x");
        std::size_t a = 0, b = 0;
        w = std::stoi(text.substr(0, x), &a);
        h = std::stoi(text.substr(x + 1), &b);
        if (a != x || b != text.size() - x - 1) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
        throw InputError("--size " + text + ": expected WIDTHxHEIGHT in pixels, e.g. 1024x1024");
    }
    if (w < 64 || h < 64 || w > 8192 || h > 8192)
        throw InputError("--size " + text + ": expected each side in [64, 8192] pixels");
}

}  // namespace cellsim::app
