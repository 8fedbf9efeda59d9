#include <algorithm>

#include "render/png_writer.hpp"

namespace cellsim::render {

PngWriterQueue::PngWriterQueue(std::size_t max_pending)
    : max_pending_(std::max<std::size_t>(1, max_pending)), worker_([this] { run(); }) {}

PngWriterQueue::~PngWriterQueue() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    changed_.notify_all();
    worker_.join();
}

void PngWriterQueue::enqueue(std::filesystem::path path, int width_px, int height_px,
                             std::vector<std::uint8_t> rgba, std::function<void()> written) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return jobs_.size() < max_pending_; });
    jobs_.push_back({std::move(path), width_px, height_px, std::move(rgba), std::move(written)});
    lock.unlock();
    changed_.notify_all();
}

void PngWriterQueue::flush() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return jobs_.empty() && !busy_; });
    if (first_error_) {
        std::exception_ptr error = first_error_;
        first_error_ = nullptr;
        std::rethrow_exception(error);
    }
}

std::size_t PngWriterQueue::pending() const {
    std::lock_guard lock(mutex_);
    return jobs_.size() + (busy_ ? 1 : 0);
}

void PngWriterQueue::run() {
    std::unique_lock lock(mutex_);
    for (;;) {
        changed_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
        if (jobs_.empty()) return;  // stopping, and everything queued has been written
        Job job = std::move(jobs_.front());
        jobs_.pop_front();
        busy_ = true;
        lock.unlock();
        changed_.notify_all();  // a slot is free for enqueue()
        std::exception_ptr error;
        try {
            writePngAtomic(job.path, job.width_px, job.height_px, job.rgba);
            if (job.written) job.written();
        } catch (...) {
            error = std::current_exception();
        }
        lock.lock();
        if (error && !first_error_) first_error_ = error;
        busy_ = false;
        changed_.notify_all();  // flush() may be waiting
    }
}

}  // namespace cellsim::render
