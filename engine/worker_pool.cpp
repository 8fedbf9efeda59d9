#include "engine/worker_pool.hpp"

namespace cellsim {

namespace {
// Spin this many polls before sleeping in the kernel: the gap between two parallel loops of a step is a few
// microseconds, shorter than a futex wake-up, while a worker idle for longer (between runs) must not burn a
// core the machine shares.
constexpr int kSpinPolls = 20000;

inline void relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}
}  // namespace

WorkerPool::WorkerPool(int threads) {
    for (int id = 1; id < threads; ++id) workers_.emplace_back([this, id] { workerLoop(id); });
}

WorkerPool::~WorkerPool() {
    stop_.store(true, std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
    generation_.notify_all();
    for (auto& t : workers_) t.join();
}

void WorkerPool::runRaw(int lanes, LaneFn fn, void* ctx) {
    const int nthreads = threads();
    if (nthreads == 1 || lanes <= 1) {
        for (int lane = 0; lane < lanes; ++lane) fn(ctx, lane);
        return;
    }
    fn_ = fn;
    ctx_ = ctx;
    lanes_ = lanes;
    pending_.store(nthreads - 1, std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);  // publishes fn_, ctx_, lanes_
    generation_.notify_all();
    for (int lane = 0; lane < lanes; lane += nthreads) fn(ctx, lane);
    for (int polls = 0; pending_.load(std::memory_order_acquire) != 0; ++polls) {
        if (polls < kSpinPolls) {
            relax();
        } else {
            const int left = pending_.load(std::memory_order_acquire);
            if (left != 0) pending_.wait(left, std::memory_order_acquire);
        }
    }
}

void WorkerPool::workerLoop(int id) {
    std::uint32_t seen = 0;
    for (;;) {
        std::uint32_t now = generation_.load(std::memory_order_acquire);
        for (int polls = 0; now == seen; ++polls) {
            if (polls < kSpinPolls) {
                relax();
            } else {
                generation_.wait(seen, std::memory_order_acquire);
            }
            now = generation_.load(std::memory_order_acquire);
        }
        seen = now;
        if (stop_.load(std::memory_order_relaxed)) return;
        const int nthreads = threads();
        for (int lane = id; lane < lanes_; lane += nthreads) fn_(ctx_, lane);
        if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
    }
}

}  // namespace cellsim
