#pragma once
// `run --load-state`: the state file carries every effect parameter of the run it was saved from, so a
// --param, or a scene file edited since, would otherwise be overwritten by the load and silently ignored.
// After loading, each such value is applied as a live change would be (the clamps and notes of
// Simulation::setParameter), or refused when it cannot change on a running state.
#include <string>
#include <vector>

#include "engine/run/runner.hpp"

namespace cellsim::app {

// `scene` is the scene file with --preset and --param applied (what the runner was built from); `params` the
// --param assignments. Prints one note per value applied; throws InputError for a value that cannot be applied.
void applySceneOverState(Runner& runner, const Scene& scene, const std::vector<std::string>& params);

}  // namespace cellsim::app
