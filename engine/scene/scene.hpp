#pragma once
// A scene: what runs (effects = [...]), with which parameters (one table per effect, plus the core tables
// geometry / numerics / steady_state / output), and the protocol (a list of stages). Loaded from TOML files
// under assets/scenes/ and validated completely before anything runs.
#include <map>
#include <string>
#include <vector>

#include "engine/core/param.hpp"

namespace cellsim {

struct ParamChange {
    std::string table, key;
    double value = 0;   // numbers, booleans (0/1) and choices (index) alike
};

struct Stage {
    std::string label;
    std::vector<ParamChange> changes;  // applied at the start (or ramped linearly over ramp_s)
    double ramp_s = 0;                 // linear ramp of the numeric changes [s]
    bool until_steady = true;          // end at steady state (MODEL §6.3) ...
    double duration_s = 1e-3;          // ... or after this time; with until_steady, the time limit [s]
    bool fresh_reference = false;      // the state at the end of this stage is the fresh reference X0, A0, ...
    bool sweep_state = false;          // its end state is one point of a drying sweep (cellsim sweep)
};

// One initial state of a per-case sweep (MODEL §4.2 P1): parameter changes applied to the scene before it
// starts (geometry included); each runs the scene's protocol on its own.
struct SweepState {
    std::string label;
    std::vector<ParamChange> changes;
    bool fresh_reference = false;      // this case's end state is the fresh reference
};

struct Scene {
    std::string path;         // file it came from ("" for built in)
    std::string name, category, description;
    std::string preset;       // the accuracy preset applied (engine/scene/presets.hpp), "" = the file's own settings
    std::vector<std::string> effects;
    std::map<std::string, ParamSet> tables;  // core tables and one per listed effect
    std::vector<Stage> stages;
    std::vector<SweepState> states;   // [[state]] tables: per-case sweeps; empty for one continuous protocol
    int state_index = -1;             // the [[state]] this scene was made for (sceneForState); -1 = the file's own
    std::map<std::string, int> key_lines;  // "table.key" -> its line in the file (for messages); absent if not set there
    static constexpr int kFromOverride = -1;  // ... or set by --param

    const ParamSet& table(const std::string& name) const;
    // "file:line: [table] key 'key'" (the line when the file sets the key) for messages about a value.
    std::string where(const std::string& table, const std::string& key) const;
    ParamSet& table(const std::string& name);
    bool hasEffect(const std::string& name) const;
};

// The core (non-effect) tables and their parameters.
const std::vector<std::pair<std::string, const std::vector<ParamSpec>*>>& coreTables();

// Load and validate; throws InputError naming file, line, key, expected type/unit/range.
Scene loadScene(const std::string& path);
Scene parseScene(const std::string& toml_text, const std::string& source_name);

// Apply a "table.key=value" override (the --param flag). Throws InputError.
void applyOverride(Scene& scene, const std::string& assignment);

// The scene that sweep state `index` runs: its changes applied, the state list cleared, its last stage the
// state (its label and fresh-reference mark, no other stage a sweep state or the reference). Throws InputError.
Scene sceneForState(const Scene& scene, std::size_t index);

// Parse a textual value for a spec ("1e-6", "true", "van_t_hoff"); throws InputError with `where` in it.
double parseValueText(const ParamSpec& spec, const std::string& text, const std::string& where);

}  // namespace cellsim
