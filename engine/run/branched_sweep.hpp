#pragma once
// A continuous drying run (protocol P2) whose states are held to steady state on branches of the drying path.
//
// In one unbranched run every state waits for the whole steady test (MODEL §6.3) before the next ramp begins,
// and most of that wait is mechanical settling of a cell whose water already balances the outside. With the
// scene's `steady_state.branch_holds`, the drying path ends a state's stage at the first sample after its ramp
// at which |Psi_c - Psi_e| < potential_tolerance_Pa (the water potential balanced: the moisture within
// tolerance / |Pi| of the level's equilibrium) and goes on to the next level; a copy of the run taken at that
// sample holds the state to the full steady test (or its time limit), and that copy's end is the state's
// record. The fresh-reference stage, stages that are not sweep states and the last stage end on the path as
// in an unbranched run (the fresh end fixes the solute and X0). The copies run on `jobs` threads; which
// thread runs what does not change a bit of the results. docs/drying.md has the measurements and
// tests/test_drying.cpp the proof against the unbranched run.
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/run/protocol.hpp"
#include "engine/scene/scene.hpp"

namespace cellsim {

// A stage as it ended: its record and the run's captured state at that moment (Runner::capture bytes).
struct StageEnd {
    StageRecord record;
    std::vector<std::uint8_t> state;
    bool on_branch = false;  // ended on a branch (not on the drying path)
};

struct BranchedRunResult {
    std::vector<StageRecord> records;  // one per stage, in stage order, each the stage's steady (or limit) end
    std::uint64_t path_steps = 0;      // steps of the drying path
    std::uint64_t branch_steps = 0;    // steps of all the branches together
    double height_m = 0;               // the cell's out-of-plane height (for stages.csv)
};

// The path or a branch failed a health check: the message names the stage, `last_good` is that run's last
// good state (Runner::lastGoodState; writeStateFile turns it into a state file).
struct BranchedRunFailure : std::runtime_error {
    BranchedRunFailure(const std::string& message, std::vector<std::uint8_t> state)
        : std::runtime_error(message), last_good(std::move(state)) {}
    std::vector<std::uint8_t> last_good;
};

// The scene asks for branched holds (steady_state.branch_holds).
bool branchesHolds(const Scene& scene);

// Runs the scene's protocol to its end, branching as described above. `on_end` is called once per stage as it
// ends, from whichever thread ended it (serialise inside it as needed). Throws BranchedRunFailure when the
// path or a branch fails a health check (the first failure; the other runs stop at their next stage end).
BranchedRunResult runBranched(const Scene& scene, int jobs, const std::function<void(const StageEnd&)>& on_end);

}  // namespace cellsim
