// The worker pool runs every lane of every run() exactly once, whatever the lane counts of consecutive runs
// and the number of threads (a worker waking late must not run a lane of a later run twice or with the lane
// count of an earlier one: an early version did, and hung on an over-counted run).
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "engine/core/worker_pool.hpp"

using namespace cellsim;

TEST_CASE("worker pool: every lane of every run runs once, lane counts changing between runs, 1-3 threads") {
    for (int threads : {1, 2, 3}) {
        WorkerPool pool(threads);
        REQUIRE(pool.threads() == threads);
        constexpr int kMaxLanes = 5;
        std::vector<long> runs_of_lane(kMaxLanes, 0);
        long expected_total = 0;
        std::vector<long> expected(kMaxLanes, 0);
        for (int it = 0; it < 4000; ++it) {
            const int lanes = 1 + (it * 7) % kMaxLanes;  // 1, 3, 5, 2, 4, ...: the count changes every run
            auto fn = [&](int lane) { ++runs_of_lane[static_cast<std::size_t>(lane)]; };
            pool.run(lanes, fn);
            for (int l = 0; l < lanes; ++l) ++expected[static_cast<std::size_t>(l)];
            expected_total += lanes;
        }
        CHECK(runs_of_lane == expected);
        CHECK(pool.lanesRun() <= static_cast<std::uint64_t>(expected_total));
        if (threads == 1) CHECK(pool.lanesRunByWorkers() == 0);
    }
}

TEST_CASE("worker pool: forRanges visits every index from 0 to n - 1 once") {
    WorkerPool pool(2);
    for (std::size_t n : {0u, 1u, 7u, 1000u}) {
        std::vector<int> hits(n, 0);
        WorkerPool::forRanges(&pool, n, [&](std::size_t a0, std::size_t a1) {
            for (std::size_t a = a0; a < a1; ++a) ++hits[a];
        });
        for (std::size_t a = 0; a < n; ++a) CHECK(hits[a] == 1);
    }
}

TEST_CASE("worker pool: lane 0 runs on the calling thread (each thread keeps its half of the data)") {
    WorkerPool pool(2);
    const std::thread::id caller = std::this_thread::get_id();
    int lane0_elsewhere = 0;
    for (int it = 0; it < 1000; ++it) {
        auto fn = [&](int lane) {
            if (lane == 0 && std::this_thread::get_id() != caller) ++lane0_elsewhere;
        };
        pool.run(2, fn);
    }
    CHECK(lane0_elsewhere == 0);
}

TEST_CASE("worker pool: sumHalves adds the halves in the documented order, the same bits on 1 and 2 threads") {
    // Terms whose sum depends on the order of the additions (1e16 absorbs a 1 added to it alone).
    const std::size_t n = 2 * WorkerPool::kMinSplit + 6;  // split on two threads; halves not multiples of 4
    std::vector<double> v(n);
    for (std::size_t a = 0; a < n; ++a) v[a] = (a % 5 == 0) ? 1e16 * ((a % 10 == 0) ? 1.0 : -1.0) : 1.0 + 1e-3 * a;
    // The order written out: per half, partial sums of the terms a0 + k (mod 4), the tail into the first, then
    // (s0 + s1) + (s2 + s3); the two halves added first half first.
    auto half = [&](std::size_t a0, std::size_t a1) {
        double s[4] = {0, 0, 0, 0};
        std::size_t a = a0;
        for (; a + 4 <= a1; a += 4)
            for (std::size_t k = 0; k < 4; ++k) s[k] += v[a + k];
        for (; a < a1; ++a) s[0] += v[a];
        return (s[0] + s[1]) + (s[2] + s[3]);
    };
    const double want = half(0, n / 2) + half(n / 2, n);
    auto term = [&](std::size_t a) { return v[a]; };
    const double one = WorkerPool::sumHalves<double>(nullptr, n, term);
    WorkerPool pool(2);
    const double two = WorkerPool::sumHalves<double>(&pool, n, term);
    CHECK(one == want);
    CHECK(two == want);
}

TEST_CASE("worker pool: a worker asleep between runs and a caller asleep on a long lane are both woken") {
    // The spins give up after kSpinPolls (well under a millisecond). A pause of 5 ms before each run puts the
    // worker to sleep (it may still be spinning on a slow machine: then nothing is tested, nothing fails).
    // Whichever thread runs lane 0 waits there until lane 1 has started, which only the other thread can do:
    // the worker must have been woken. Lane 1 then takes 5 ms, so the caller (if it ran lane 0) falls asleep
    // waiting for it and must be woken in turn. Each side notifies only a sleeper it sees flagged: a lost
    // wake-up of the worker leaves lane 0 waiting until its 60 s bound (counted below), one of the caller hangs
    // here. The pauses only shape the schedule; no outcome depends on how long anything takes.
    using namespace std::chrono_literals;
    WorkerPool pool(2);
    int lanes_waited_out = 0;
    constexpr int kRuns = 20;
    for (int it = 0; it < kRuns; ++it) {
        std::this_thread::sleep_for(5ms);
        std::atomic<bool> second_started{false};
        auto fn = [&](int lane) {
            if (lane == 0) {
                const auto give_up = std::chrono::steady_clock::now() + 60s;
                while (!second_started.load() && std::chrono::steady_clock::now() < give_up)
                    std::this_thread::yield();
                if (!second_started.load()) ++lanes_waited_out;
            } else {
                second_started = true;
                std::this_thread::sleep_for(5ms);
            }
        };
        pool.run(2, fn);
        if (lanes_waited_out > 0) break;  // one lost wake-up is the failure; no need to wait out the others
    }
    CHECK(lanes_waited_out == 0);
}
