#pragma once
// CommandQueue: UI -> engine thread. push() takes a mutex for a few instructions only, so the UI never
// waits on a step; the engine drains everything at once between steps, and sleeps in wait() when idle.
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <vector>

#include "app/engine_thread/commands.hpp"

namespace cellsim::app {

class CommandQueue {
public:
    void push(Command command);
    std::vector<Command> drain();  // everything queued, in order; empty if nothing was
    // Wake a wait() early without a command (the UI showed a frame, or the engine is stopping).
    void notify();
    // Block until a command is queued, notify() is called, or the timeout passes.
    void wait(std::chrono::microseconds timeout);

private:
    std::mutex mutex_;
    std::condition_variable changed_;
    std::vector<Command> queued_;
    bool woken_ = false;
};

}  // namespace cellsim::app
