// The worker pool runs every lane of every run() exactly once, whatever the lane counts of consecutive runs
// and the number of threads (a worker waking late must not run a lane of a later run twice or with the lane
// count of an earlier one: an early version did, and hung on an over-counted run).
#include <doctest/doctest.h>

#include <vector>

#include "engine/worker_pool.hpp"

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
