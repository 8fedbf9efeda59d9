#pragma once
// A persistent pool of worker threads for the data-parallel loops of one step: the threads are started once
// with the simulation, so a step pays a wake-up, never a thread start or an allocation.
// run(lanes, fn) calls fn(lane) once for every lane in [0, lanes) and returns when all are done. The caller
// runs lane 0 and the workers claim the others, so with one lane per thread the same part of every loop runs
// on the same core step after step; a worker that has not claimed its lane shortly after the caller finished
// (asleep, or not scheduled on a busy machine) has it run by the caller instead. Callers give every lane its
// own outputs and reduce them in lane order, so which thread ran a lane never changes a result
// (docs/determinism.md).
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <thread>
#include <vector>

namespace cellsim {

class WorkerPool {
public:
    explicit WorkerPool(int threads);  // threads in all, the calling thread included; 1 = no workers
    ~WorkerPool();
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    int threads() const { return static_cast<int>(workers_.size()) + 1; }
    // Lanes run so far in all, and by the workers (the rest the caller ran itself): how much the pool helped.
    std::uint64_t lanesRun() const { return lanes_run_.load(std::memory_order_relaxed); }
    std::uint64_t lanesRunByWorkers() const { return worker_lanes_.load(std::memory_order_relaxed); }

    template <class F>
    void run(int lanes, F& fn) {
        runRaw(lanes, [](void* ctx, int lane) { (*static_cast<F*>(ctx))(lane); }, &fn);
    }

    // fn(begin, end) over [0, n) cut into one contiguous range per thread, for loops whose iterations are
    // independent (any cut gives the same result). Half-and-half matches the pair pass's two lanes, so each
    // thread mostly touches the particles whose sums it just wrote (fewer cache lines cross cores); finer
    // chunks were slower (docs/performance.md).
    // Below kMinSplit items one thread runs the whole loop: waking the worker and waiting for it costs about
    // as much as a few thousand particles' worth of a simple per-particle loop (docs/performance.md).
    static constexpr std::size_t kMinSplit = 4096;
    template <class F>
    static void forRanges(WorkerPool* pool, std::size_t n, F&& fn) {
        const int parts = pool ? pool->threads() : 1;
        if (parts == 1 || n < kMinSplit) return fn(std::size_t{0}, n);
        auto lane = [&](int l) {
            fn(n * static_cast<std::size_t>(l) / static_cast<std::size_t>(parts),
               n * static_cast<std::size_t>(l + 1) / static_cast<std::size_t>(parts));
        };
        pool->run(parts, lane);
    }

    // Whether forHalves runs the two halves of n items on two threads.
    static bool splitsHalves(const WorkerPool* pool, std::size_t n, std::size_t min_split = kMinSplit) {
        return pool && pool->threads() >= 2 && n >= min_split;
    }

    // fn(0) and fn(1), for work cut into the two halves of the particles: on the two threads that own those
    // halves in forRanges (with two or more threads and n >= min_split), else one after the other here.
    template <class F>
    static void forHalves(WorkerPool* pool, std::size_t n, F&& fn, std::size_t min_split = kMinSplit) {
        if (splitsHalves(pool, n, min_split)) {
            pool->run(2, fn);
        } else {
            fn(0);
            fn(1);
        }
    }

    // The sum of term(a) over [0, n), always taken the same way so its bits do not depend on the thread
    // count: the two halves [0, n/2) and [n/2, n) (each on the thread that owns it, forHalves, so the caller
    // does not pull the worker's half into its cache: on its next write the worker would have to take every
    // such line back, docs/performance.md), each half as four interleaved partial sums (a sum in one chain
    // waits an addition's latency per term).
    template <class Acc, class Term>
    static Acc sumHalves(WorkerPool* pool, std::size_t n, Term&& term) {
        std::array<Acc, 2> half{};
        auto lane = [&](int l) {
            const std::size_t a0 = n * static_cast<std::size_t>(l) / 2, a1 = n * static_cast<std::size_t>(l + 1) / 2;
            Acc s0{}, s1{}, s2{}, s3{};
            std::size_t a = a0;
            for (; a + 4 <= a1; a += 4) {
                s0 = s0 + term(a);
                s1 = s1 + term(a + 1);
                s2 = s2 + term(a + 2);
                s3 = s3 + term(a + 3);
            }
            for (; a < a1; ++a) s0 = s0 + term(a);
            half[static_cast<std::size_t>(l)] = (s0 + s1) + (s2 + s3);
        };
        forHalves(pool, n, lane);
        return half[0] + half[1];
    }

private:
    using LaneFn = void (*)(void*, int);
    void runRaw(int lanes, LaneFn fn, void* ctx);
    void workerLoop();
    bool claimAndRun(std::uint32_t generation, bool worker);  // runs one lane of that run(); false if none left

    std::vector<std::thread> workers_;
    // One word for the claims: generation of the current run() (bits 32-63), its lane count (16-31) and the
    // next unclaimed lane (0-15). A worker that wakes late checks all three in the value it swaps, so it can
    // neither claim a lane of a later run() nor read the lane count of one that is being set up.
    std::atomic<std::uint64_t> claim_{0};
    std::atomic<int> done_{0};  // lanes finished in the current run()
    // Who may be asleep in a wait (set before the last check of the value it waits on), so the other side
    // notifies only then.
    std::atomic<int> workers_sleeping_{0};
    std::atomic<bool> caller_sleeping_{false};
    std::atomic<bool> stop_{false};
    std::atomic<std::uint64_t> lanes_run_{0}, worker_lanes_{0};
    LaneFn fn_ = nullptr;  // read only by the holder of a claimed lane: its run() cannot end meanwhile
    void* ctx_ = nullptr;
};

}  // namespace cellsim
