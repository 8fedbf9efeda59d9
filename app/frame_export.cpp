#include "app/frame_export.hpp"

#include <memory>
#include <stdexcept>

#include "engine/core/input_error.hpp"
#include "render/headless_renderer.hpp"
#include "render/png_writer.hpp"
#include "render/side_by_side.hpp"

namespace cellsim::app {

FrameExporter::FrameExporter(render::RenderOptions options, std::size_t max_pending, std::filesystem::path video, int fps)
    : options_(std::move(options)), max_pending_(max_pending), video_(std::move(video)), fps_(fps),
      thread_([this] { run(); }) {}

FrameExporter::~FrameExporter() {
    try {
        finish();
    } catch (...) {  // a destructor cannot report: call finish() to see errors
    }
}

void FrameExporter::finish() {
    if (thread_.joinable()) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stop_ = true;
        }
        changed_.notify_all();
        thread_.join();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (!error_.empty()) throw std::runtime_error(error_);
}

void FrameExporter::enqueue(Snapshot snapshot, std::filesystem::path png, std::function<void()> written) {
    Job job;
    job.snapshot = std::move(snapshot);
    job.png = std::move(png);
    job.written = std::move(written);
    push(std::move(job));
}

void FrameExporter::enqueuePair(Snapshot a, Snapshot b, std::string label_a, std::string label_b,
                                std::filesystem::path png, std::function<void()> written) {
    Job job;
    job.snapshot = std::move(a);
    job.second = std::move(b);
    job.pair = true;
    job.label_a = std::move(label_a);
    job.label_b = std::move(label_b);
    job.png = std::move(png);
    job.written = std::move(written);
    push(std::move(job));
}

void FrameExporter::push(Job job) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return jobs_.size() < max_pending_ || !error_.empty(); });
    if (!error_.empty()) throw std::runtime_error(error_);
    jobs_.push_back(std::move(job));
    changed_.notify_all();
}

int FrameExporter::framesDone() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return done_;
}

std::string FrameExporter::videoCodec() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return codec_;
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
        std::unique_ptr<render::VideoWriterQueue> video;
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
            render::RgbaImage image;
            if (job.pair) {
                image = render::renderSideBySide(renderer, job.snapshot, job.second, options_, job.label_a, job.label_b);
            } else {
                image = {options_.width_px, options_.height_px, renderer.renderRGBA(job.snapshot, options_)};
            }
            if (!video_.empty() && !video) {  // opened with the first frame: a side-by-side frame is wider
                render::VideoSettings settings;
                settings.width_px = image.width_px;
                settings.height_px = image.height_px;
                settings.frames_per_second = fps_;
                video = std::make_unique<render::VideoWriterQueue>(video_, settings);
                std::lock_guard<std::mutex> lock(mutex_);
                codec_ = video->codecName();
            }
            if (video && !job.png.empty()) {
                writer.enqueue(job.png, image.width_px, image.height_px, image.rgba, std::move(job.written));
                video->add(std::move(image.rgba));
            } else if (video) {
                video->add(std::move(image.rgba));
            } else {
                writer.enqueue(job.png, image.width_px, image.height_px, std::move(image.rgba), std::move(job.written));
            }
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
                ++done_;
            }
            changed_.notify_all();
        }
        writer.flush();
        if (video) video->finish();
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
    if (name == "cell_water") return render::Field::CellWater;
    if (name == "cell_turgor") return render::Field::CellTurgor;
    throw InputError("--field " + name + ": expected one of pressure, density, speed, mass, cell_water, cell_turgor");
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
