#pragma once
// A persistent pool of worker threads for the data-parallel loops of one step: the threads are started once
// with the simulation, so a step pays a wake-up, never a thread start or an allocation.
// run(lanes, fn) calls fn(lane) for every lane in [0, lanes) and returns when all are done. Lanes are dealt
// out statically (thread t takes lanes t, t + T, ...); callers give every lane its own outputs and reduce
// them in lane order, so which thread ran a lane never changes a result (docs/determinism.md).
#include <atomic>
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

    template <class F>
    void run(int lanes, F& fn) {
        runRaw(lanes, [](void* ctx, int lane) { (*static_cast<F*>(ctx))(lane); }, &fn);
    }

private:
    using LaneFn = void (*)(void*, int);
    void runRaw(int lanes, LaneFn fn, void* ctx);
    void workerLoop(int id);

    std::vector<std::thread> workers_;
    std::atomic<std::uint32_t> generation_{0};  // bumped once per run(); workers wait for it to change
    std::atomic<int> pending_{0};               // workers still busy with the current run()
    std::atomic<bool> stop_{false};
    LaneFn fn_ = nullptr;
    void* ctx_ = nullptr;
    int lanes_ = 0;
};

}  // namespace cellsim
