#pragma once
// The state runs of a drying sweep (`cellsim sweep`, `cellsim sweep-state`): a per-case scene ([[state]]
// tables, protocol P1) is one run per state, run in parallel on a pool of threads; a continuous scene
// (protocol P2) is one run whose stages marked `state = true` are the states, its holds optionally branched
// off the drying path (engine/run/branched_sweep.hpp). Every state's run writes DIR/states/NN/stages.csv and a
// state file per stage end, from which engine/study/sweep.hpp makes the figures.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "engine/scene/scene.hpp"

namespace cellsim {

// One line of progress (no newline): called from the runs' threads one at a time.
using SweepLog = std::function<void(const std::string& line)>;

// The folder of state run j in a sweep's folder `out`: out/states/NN.
std::string sweepStateDir(const std::filesystem::path& out, std::size_t j);

// The scenes of the state runs: the scene itself for a continuous scene, else one per [[state]] table, its
// last stage the state.
std::vector<Scene> sweepStateScenes(const Scene& scene);

// One state's run in `dir`: the scene's protocol to its end; stages.csv and stage_NN.state at each stage end.
// `jobs` threads serve a continuous scene's branched holds. A run that goes unstable saves last_good.state and
// throws RunUnstable naming the folder.
void runSweepState(const Scene& scene, const std::string& dir, int jobs, const SweepLog& log);

// Runs the state scenes not marked done (finished in an interrupted earlier sweep) into sweepStateDir(out, j)
// on `jobs` threads; the first failure is rethrown once all threads have stopped.
void runSweepStates(const std::vector<Scene>& scenes, const std::vector<bool>& done,
                    const std::filesystem::path& out, int jobs, const SweepLog& log);

}  // namespace cellsim
