#include "app/engine_thread/command_queue.hpp"

#include <utility>

namespace cellsim::app {

void CommandQueue::push(Command command) {
    {
        std::lock_guard lock(mutex_);
        queued_.push_back(std::move(command));
    }
    changed_.notify_one();
}

std::vector<Command> CommandQueue::drain() {
    std::vector<Command> out;
    std::lock_guard lock(mutex_);
    out.swap(queued_);
    woken_ = false;
    return out;
}

void CommandQueue::notify() {
    {
        std::lock_guard lock(mutex_);
        woken_ = true;
    }
    changed_.notify_one();
}

void CommandQueue::wait(std::chrono::microseconds timeout) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, timeout, [this] { return woken_ || !queued_.empty(); });
    woken_ = false;
}

}  // namespace cellsim::app
