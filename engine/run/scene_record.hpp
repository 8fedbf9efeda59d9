#pragma once
// What a state file records of the scene it was run from, so that a load can tell what changed since: every
// parameter of the resolved scene (file, preset, --param; core tables and effect tables) with its definition
// in the binary that saved it (kind, unit, range, live), each stage, and the sweep state the scene was made
// for. Kept as text, not as a hash: a load that differs can then name each key, its saved value and its value
// now, and a binary whose tables changed (a default, a unit, a range, a key added or gone) shows up key by key.
#include <map>
#include <string>
#include <vector>

#include "engine/scene/scene.hpp"

namespace cellsim {

struct RecordedParam {
    double value = 0;        // numbers, booleans (0/1) and choices (index), as in a ParamSet
    std::string definition;  // "real Pa [1, 1e+09] live", "choice constant|van_t_hoff", ...
};

struct SceneRecord {
    std::string scene_name;
    int state_index = -1;                         // Scene::state_index of the scene it was run from
    std::map<std::string, RecordedParam> params;  // "table.key" -> value and definition
    std::vector<std::string> stages;              // one readable line per stage (describeStage)
};

SceneRecord recordScene(const Scene& scene);
std::string sceneRecordText(const Scene& scene);
// The record back from its text; throws InputError naming `source` when the text is not one.
SceneRecord parseSceneRecord(const std::string& text, const std::string& source);

// A spec's definition as recorded ("real Pa [0, 1] live"): what a load compares between two binaries.
std::string describeDefinition(const ParamSpec& spec);
// A stage as one line ("'dry', until steady, duration_s 0.001, ramp_s 0.0001, changes: t.k = v").
std::string describeStage(const Stage& stage);

}  // namespace cellsim
