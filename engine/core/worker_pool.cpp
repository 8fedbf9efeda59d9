#include "engine/core/worker_pool.hpp"

namespace cellsim {

namespace {
// Polls before sleeping in the kernel: about the serial gap between two parallel loops of a large step, because
// a futex wake-up can cost as much as a whole per-particle loop (docs/performance.md); the yields in relax()
// keep the spin from taking a busy machine's core.
constexpr int kSpinPolls = 20000;

// Polls the caller waits, after its own lane, for a worker to take the lane meant for it before running it
// itself. A lane that always goes to the same thread keeps its particles' cache lines on that core from one
// loop to the next (docs/performance.md).
constexpr int kStealPolls = 512;

// Polls that only pause before the spin starts yielding: longer than any serial gap inside a step, since a
// yield is a system call that also slows the thread working on the other core.
constexpr int kPurePolls = 2048;

// One poll of a spin: a pause, and past kPurePolls every 64th poll a yield, so that on a busy machine a
// spinning thread hands its core to whatever else is runnable there (often the caller itself) instead of
// taking it from it.
inline void relax(int polls) {
    if (polls >= kPurePolls && (polls & 63) == 63) {
        std::this_thread::yield();
        return;
    }
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

constexpr std::uint32_t generationOf(std::uint64_t c) { return static_cast<std::uint32_t>(c >> 32); }
constexpr std::uint32_t lanesOf(std::uint64_t c) { return static_cast<std::uint32_t>(c >> 16) & 0xffffu; }
constexpr std::uint32_t laneOf(std::uint64_t c) { return static_cast<std::uint32_t>(c) & 0xffffu; }
}  // namespace

WorkerPool::WorkerPool(int threads) {
    for (int id = 1; id < threads; ++id) workers_.emplace_back([this] { workerLoop(); });
}

WorkerPool::~WorkerPool() {
    stop_.store(true, std::memory_order_relaxed);
    claim_.fetch_add(std::uint64_t{1} << 32, std::memory_order_seq_cst);
    claim_.notify_all();
    for (auto& t : workers_) t.join();
}

bool WorkerPool::claimAndRun(std::uint32_t generation, bool worker) {
    std::uint64_t c = claim_.load(std::memory_order_acquire);
    for (;;) {
        if (generationOf(c) != generation || laneOf(c) >= lanesOf(c)) return false;
        if (claim_.compare_exchange_weak(c, c + 1, std::memory_order_acq_rel, std::memory_order_acquire)) break;
    }
    // The lane is ours and its run() cannot finish before we report it, so fn_ and ctx_ are that run's.
    fn_(ctx_, static_cast<int>(laneOf(c)));
    if (worker) worker_lanes_.fetch_add(1, std::memory_order_relaxed);
    if (done_.fetch_add(1, std::memory_order_seq_cst) + 1 == static_cast<int>(lanesOf(c)) &&
        caller_sleeping_.load(std::memory_order_seq_cst))
        done_.notify_one();
    return true;
}

void WorkerPool::runRaw(int lanes, LaneFn fn, void* ctx) {
    if (workers_.empty() || lanes <= 1 || lanes > 0xffff) {
        for (int lane = 0; lane < lanes; ++lane) fn(ctx, lane);
        return;
    }
    fn_ = fn;
    ctx_ = ctx;
    done_.store(0, std::memory_order_relaxed);
    const std::uint32_t generation = generationOf(claim_.load(std::memory_order_relaxed)) + 1;
    // Publishes fn_, ctx_ and done_ = 0 with the new generation and lane count. Lane 0 is the caller's own,
    // so the workers' claims start at lane 1.
    claim_.store((static_cast<std::uint64_t>(generation) << 32) | (static_cast<std::uint64_t>(lanes) << 16) | 1u,
                 std::memory_order_seq_cst);
    // A notify is an atomic add on a word the waiting side reads, even with nobody asleep: only when a worker
    // may sleep (sequentially consistent with its flag, so it either sees the new claim or is woken).
    if (workers_sleeping_.load(std::memory_order_seq_cst) > 0) claim_.notify_all();
    lanes_run_.fetch_add(static_cast<std::uint64_t>(lanes), std::memory_order_relaxed);
    fn(ctx, 0);
    done_.fetch_add(1, std::memory_order_acq_rel);
    for (int polls = 0;; ++polls) {
        const int d = done_.load(std::memory_order_acquire);
        if (d == lanes) return;
        // A worker that has not taken its lane by now is asleep or descheduled: run the lane here rather
        // than wait for it (the result is the same, only that lane's data moves to this core).
        if (polls >= kStealPolls)
            while (claimAndRun(generation, false)) {
            }
        if (polls < kSpinPolls) {
            relax(polls);
        } else {
            caller_sleeping_.store(true, std::memory_order_seq_cst);
            if (done_.load(std::memory_order_seq_cst) == d) done_.wait(d, std::memory_order_acquire);
            caller_sleeping_.store(false, std::memory_order_relaxed);
        }
    }
}

void WorkerPool::workerLoop() {
    std::uint32_t seen = 0;
    for (;;) {
        std::uint64_t c = claim_.load(std::memory_order_acquire);
        for (int polls = 0; generationOf(c) == seen; ++polls) {
            if (polls < kSpinPolls) {
                relax(polls);
            } else {
                workers_sleeping_.fetch_add(1, std::memory_order_seq_cst);
                if (claim_.load(std::memory_order_seq_cst) == c) claim_.wait(c, std::memory_order_acquire);
                workers_sleeping_.fetch_sub(1, std::memory_order_relaxed);
            }
            c = claim_.load(std::memory_order_acquire);
        }
        seen = generationOf(c);
        if (stop_.load(std::memory_order_relaxed)) return;
        while (claimAndRun(seen, true)) {
        }
    }
}

}  // namespace cellsim
