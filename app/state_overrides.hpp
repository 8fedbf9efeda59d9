#pragma once
// `run --load-state`: the state file carries every effect parameter of the run it was saved from, so a
// --param, or a scene file edited since, would otherwise be overwritten by the load and silently ignored.
// After loading, the scene given now is compared with the record of the scene the state was saved from
// (engine/run/scene_record.hpp), key by key and stage by stage. Each difference is applied (an effect value as
// a live change would be, with the clamps and notes of Simulation::setParameter; a health limit, the output
// interval or the thread count, which the loaded run reads from the scene; a stage not reached yet) or, when
// the state cannot follow it, the load is refused naming every such key: a value that built the world
// (geometry, numerics), one that is not live, a new starting value of a key a begun stage has set, an edited
// stage the state has begun, a key the saving binary defined otherwise (unit, range, kind) or not at all.
#include <string>
#include <vector>

#include "engine/run/runner.hpp"

namespace cellsim::app {

// `scene` is the scene file with --preset and --param applied (what the runner was built from); `params` the
// --param assignments; `state_path` the loaded file (for messages). Prints one note per difference applied;
// throws InputError listing every difference that cannot be, before anything is changed.
void applySceneOverState(Runner& runner, const Scene& scene, const std::vector<std::string>& params,
                         const std::string& state_path);

}  // namespace cellsim::app
