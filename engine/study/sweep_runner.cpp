#include "engine/study/sweep_runner.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

#include "engine/core/atomic_file.hpp"
#include "engine/core/input_error.hpp"
#include "engine/output/run_outputs.hpp"
#include "engine/run/branched_sweep.hpp"
#include "engine/run/runner.hpp"
#include "engine/run/state_file.hpp"

namespace cellsim {

namespace {

namespace fs = std::filesystem;

std::string lastGoodFile(const std::string& dir) { return (fs::path(dir) / "last_good.state").string(); }

std::string stageFile(const std::string& dir, std::size_t stage) {
    char name[48];  // "stage_" + up to 20 digits + ".state": never truncated
    std::snprintf(name, sizeof name, "stage_%02zu.state", stage + 1);
    return (fs::path(dir) / name).string();
}

// A continuous scene with branched holds (engine/run/branched_sweep.hpp): the same files as an unbranched run.
void runBranchedState(const Scene& scene, const std::string& dir, int jobs, const SweepLog& log) {
    std::mutex mutex;
    BranchedRunResult r;
    try {
        r = runBranched(scene, jobs, [&](const StageEnd& end) {
            writeStateFile(stageFile(dir, end.record.index), end.state);
            const std::string line = "  stage " + std::to_string(end.record.index + 1) + "/" +
                                     std::to_string(scene.stages.size()) + " done" +
                                     (end.on_branch ? " (its branch)" : "") + ": " + end.record.label;
            std::lock_guard<std::mutex> lock(mutex);
            log(line);
        });
    } catch (const BranchedRunFailure& e) {
        if (e.last_good.empty()) throw RunUnstable(dir + ": " + e.what());
        const std::string state = lastGoodFile(dir);
        writeStateFile(state, e.last_good);
        throw RunUnstable(dir + ": " + e.what() + "; last good state saved to " + state);
    }
    writeFileAtomic((fs::path(dir) / "stages.csv").string(), stagesCsv(r.records, r.height_m));
    log("  " + std::to_string(r.path_steps + r.branch_steps) + " steps: " + std::to_string(r.path_steps) +
        " on the drying path, " + std::to_string(r.branch_steps) + " on the branches");
}

}  // namespace

std::string sweepStateDir(const fs::path& out, std::size_t j) {
    char name[32];
    std::snprintf(name, sizeof name, "%02zu", j % 100000);
    return (out / "states" / name).string();
}

std::vector<Scene> sweepStateScenes(const Scene& scene) {
    std::vector<Scene> out;
    if (scene.states.empty()) {
        out.push_back(scene);
        return out;
    }
    // In a per-case sweep each run's last stage is its state; the reference case marks its own.
    for (std::size_t j = 0; j < scene.states.size(); ++j) out.push_back(sceneForState(scene, j));
    return out;
}

void runSweepState(const Scene& scene, const std::string& dir, int jobs, const SweepLog& log) {
    fs::create_directories(dir);
    if (branchesHolds(scene)) return runBranchedState(scene, dir, jobs, log);
    Runner runner{Scene(scene)};
    std::size_t saved = 0;
    while (runner.advance(RunTarget{-1, true}) || runner.protocol().records().size() > saved) {
        for (; runner.protocol().records().size() > saved; ++saved) runner.save(stageFile(dir, saved));
        if (!runner.healthy() || runner.protocol().done()) break;
    }
    writeFileAtomic((fs::path(dir) / "stages.csv").string(),
                    stagesCsv(runner.protocol().records(), runner.sim().world().height_m));
    if (!runner.healthy()) {
        writeStateFile(lastGoodFile(dir), runner.lastGoodState());
        throw RunUnstable(dir + ": " + runner.failure().message + "; last good state saved to " + lastGoodFile(dir));
    }
}

void runSweepStates(const std::vector<Scene>& scenes, const std::vector<bool>& done, const fs::path& out, int jobs,
                    const SweepLog& log) {
    std::atomic<std::size_t> next{0};
    std::mutex mutex;
    std::exception_ptr error;
    // Lines from the runs of a state's branched holds come from its own threads: one at a time with these.
    const SweepLog locked = [&](const std::string& line) {
        std::lock_guard<std::mutex> lock(mutex);
        log(line);
    };
    auto worker = [&] {
        for (std::size_t j; (j = next++) < scenes.size();) {
            if (done[j]) continue;
            try {
                runSweepState(scenes[j], sweepStateDir(out, j), scenes.size() == 1 ? jobs : 1, locked);
                locked("  state " + std::to_string(j + 1) + "/" + std::to_string(scenes.size()) + " done");
            } catch (...) {
                std::lock_guard<std::mutex> lock(mutex);
                if (!error) error = std::current_exception();
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < std::max(1, std::min<int>(jobs, static_cast<int>(scenes.size()))); ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    if (error) std::rethrow_exception(error);
}

}  // namespace cellsim
