#include "engine/run/branched_sweep.hpp"

#include <cmath>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

#include "engine/run/runner.hpp"

namespace cellsim {

namespace {

// A state's hold, waiting for a thread: the run captured at the sample where the path left the stage.
struct Branch {
    std::size_t stage = 0;
    std::vector<std::uint8_t> state;
    double path_wall_s = 0;      // wall-clock time the stage had taken on the path [s]
    std::uint64_t from_step = 0;  // the path's step count at the branch
};

// Stages the path may leave early: held sweep states that neither fix the fresh reference nor end the run.
bool mayBranch(const Scene& scene, std::size_t stage) {
    const Stage& st = scene.stages[stage];
    return st.until_steady && st.sweep_state && !st.fresh_reference && stage + 1 < scene.stages.size();
}

}  // namespace

bool branchesHolds(const Scene& scene) {
    return scene.states.empty() && scene.table("steady_state").boolean("branch_holds");
}

BranchedRunResult runBranched(const Scene& scene, int jobs, const std::function<void(const StageEnd&)>& on_end) {
    const double potential_tol_Pa = scene.table("steady_state").real("potential_tolerance_Pa");
    BranchedRunResult result;
    result.records.resize(scene.stages.size());
    std::mutex mutex;
    std::condition_variable wake;
    std::deque<Branch> queue;
    bool path_done = false;
    std::string error;                    // the first failure, and the last good state of its run
    std::vector<std::uint8_t> error_state;
    auto fail = [&](const std::string& message, const std::vector<std::uint8_t>& last_good) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error.empty()) return;
        error = message;
        error_state = last_good;
    };

    auto holdBranch = [&](Branch b) {
        Runner run{Scene(scene)};
        const std::string label = scene.stages[b.stage].label;
        run.loadCapture(std::move(b.state), "the branch of stage '" + label + "'");
        while (run.protocol().records().size() <= b.stage) {
            const bool more = run.advance(RunTarget{-1, true});
            if (!run.healthy()) return fail("stage '" + label + "' (its hold): " + run.failure().message,
                                            run.lastGoodState());
            if (!more && run.protocol().records().size() <= b.stage)
                throw std::logic_error("stage '" + label + "': the branch ended before its stage did");
        }
        StageEnd end{run.protocol().records()[b.stage], run.capture(), true};
        end.record.wall_s += b.path_wall_s;
        {
            std::lock_guard<std::mutex> lock(mutex);
            result.records[b.stage] = end.record;
            result.branch_steps += run.sim().world().step - b.from_step;
        }
        on_end(end);
    };
    auto worker = [&] {
        for (;;) {
            Branch b;
            {
                std::unique_lock<std::mutex> lock(mutex);
                wake.wait(lock, [&] { return !queue.empty() || path_done; });
                if (queue.empty() || !error.empty()) return;
                b = std::move(queue.front());
                queue.pop_front();
            }
            try {
                holdBranch(std::move(b));
            } catch (const std::exception& e) {
                fail(e.what(), {});
            }
        }
    };
    std::vector<std::thread> threads;
    for (int t = 1; t < jobs; ++t) threads.emplace_back(worker);

    try {
        Runner path{Scene(scene)};
        result.height_m = path.sim().world().height_m;
        const bool exchange = path.sim().world().has_transport;
        std::size_t handled = 0;  // the path's records passed on (or superseded by a branch)
        for (bool more = true; more;) {
            more = path.advance(RunTarget{-1, true});
            if (!path.healthy()) {
                const std::size_t k = path.protocol().stageIndex();
                fail("stage '" + (k < scene.stages.size() ? scene.stages[k].label : "end") +
                         "': " + path.failure().message,
                     path.lastGoodState());
                break;
            }
            Protocol& protocol = path.protocol();
            for (; handled < protocol.records().size(); ++handled) {
                const StageEnd end{protocol.records()[handled], path.capture(), false};
                {
                    std::lock_guard<std::mutex> lock(mutex);
                    result.records[handled] = end.record;
                }
                on_end(end);
            }
            const std::size_t k = protocol.stageIndex();
            if (!more || protocol.done() || !exchange || !protocol.justSampled() || !mayBranch(scene, k) ||
                !protocol.holding() || !(std::abs(protocol.last().potential_gap_Pa) < potential_tol_Pa))
                continue;
            Branch b{k, path.capture(), protocol.stageWallSeconds(), path.sim().world().step};
            {
                std::lock_guard<std::mutex> lock(mutex);
                queue.push_back(std::move(b));
            }
            wake.notify_one();
            protocol.endStageNow();  // the path's record of this stage is not the state's: the branch's is
            ++handled;
        }
        result.path_steps = path.sim().world().step;
    } catch (const std::exception& e) {
        fail(e.what(), {});
    }
    {
        std::lock_guard<std::mutex> lock(mutex);
        path_done = true;
    }
    wake.notify_all();
    worker();  // the path's thread holds branches too once the path has ended
    for (auto& t : threads) t.join();
    if (!error.empty()) throw BranchedRunFailure(error, std::move(error_state));
    return result;
}

}  // namespace cellsim
