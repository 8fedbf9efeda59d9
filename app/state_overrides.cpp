#include "app/state_overrides.hpp"

#include <cstdio>
#include <set>
#include <sstream>

#include "engine/core/input_error.hpp"

namespace cellsim::app {

namespace {

// "table.key" of a --param assignment (applyOverride has already checked its form).
std::string paramTarget(const std::string& assignment) { return assignment.substr(0, assignment.find('=')); }

// Core-table values a loaded run still reads from the scene: the output interval, the health limits (the
// runner's monitors) and the thread count. The other core values built the world the state holds.
bool readByLoadedRun(const std::string& table, const std::string& key) {
    return table == "output" || table == "health" || (table == "numerics" && key == "threads");
}

bool isCoreTable(const std::string& table) {
    for (const auto& t : coreTables())
        if (t.first == table) return true;
    return false;
}

std::string timeText(double t_s) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g s", t_s);
    return b;
}

std::string valueText(const ParamSpec& spec, double v) {
    if (spec.type == ParamType::Choice && v >= 0 && v < static_cast<double>(spec.choices.size()))
        return spec.choices[static_cast<std::size_t>(v)];
    if (spec.type == ParamType::Boolean) return v != 0 ? "true" : "false";
    std::ostringstream o;
    o.precision(6);
    o << v;
    if (spec.unit != "1") o << " " << spec.unit;
    return o.str();
}

// What the loaded state cannot take (one line each, thrown together) and what it takes (applied after all
// were checked, so a refusal changes nothing).
struct Verdicts {
    std::vector<std::string> refused;
    struct Change {
        std::string table, key, what;
        double value;
    };
    std::vector<Change> live_changes;  // effect parameters: set as a live change would be
    std::vector<std::string> notes;    // core values the loaded run reads from the scene, stages not reached yet
};

// The old rule for a format 4 state, which has no record of its scene: effect parameters are compared with the
// state's values; keys a stage or sweep state changes only when given with --param (they differ by design).
void compareWithoutRecord(const Runner& runner, const Scene& scene, const std::set<std::string>& given,
                          const std::vector<std::string>& params, Verdicts& v) {
    const Simulation& sim = runner.sim();
    for (const auto& p : params) {
        const std::string target = paramTarget(p);
        const std::string table = target.substr(0, target.find('.'));
        const std::string key = target.substr(target.find('.') + 1);
        if (!sim.hasEffect(table) && !(table == "output" || (table == "numerics" && key == "threads")))
            v.refused.push_back("--param " + p + ": [" + table + "] sets up a run and cannot change a loaded state");
    }
    std::set<std::string> protocol_keys;
    for (const auto& st : scene.stages)
        for (const auto& c : st.changes) protocol_keys.insert(c.table + "." + c.key);
    for (const auto& st : scene.states)
        for (const auto& c : st.changes) protocol_keys.insert(c.table + "." + c.key);
    for (const auto& effect : scene.effects) {
        const ParamSet& wanted = scene.table(effect);
        for (std::size_t i = 0; i < wanted.specs().size(); ++i) {
            const ParamSpec& spec = wanted.specs()[i];
            const std::string target = effect + "." + spec.key;
            const bool from_param = given.count(target) > 0;
            if (!from_param && protocol_keys.count(target)) continue;
            const double value = wanted.number(static_cast<int>(i)), saved = sim.parameter(effect, spec.key);
            if (value == saved) continue;
            const std::string what = (from_param ? "--param " + target : scene.where(effect, spec.key)) + " = " +
                                     valueText(spec, value) + ", the loaded state has " + valueText(spec, saved);
            if (!spec.live) v.refused.push_back(what + ": it sets up a run (it is not live)");
            else v.live_changes.push_back({effect, spec.key, what, value});
        }
    }
    v.notes.push_back("the state file (format 4) has no record of its scene: the core tables and the keys a stage "
                      "changes cannot be compared with the values it was saved with");
}

// With the record of the scene the state was saved from: every key and stage of the scene given now is
// compared with it, so an edit is seen also where the state's own value differs from the file by design.
void compareWithRecord(const Runner& runner, const Scene& scene, const SceneRecord& saved,
                       const std::set<std::string>& given, Verdicts& v) {
    const Simulation& sim = runner.sim();
    const Protocol& protocol = runner.protocol();
    // Stages the state has begun: their changes made the state's values of their keys, and their definitions
    // are history. The current stage ramps its keys until holding().
    const std::size_t begun = protocol.stageIndex() + (protocol.stageStarted() ? 1 : 0);
    std::set<std::string> stage_keys, ramping_keys;
    for (std::size_t s = 0; s < std::min(begun, scene.stages.size()); ++s)
        for (const auto& c : scene.stages[s].changes) stage_keys.insert(c.table + "." + c.key);
    if (!protocol.done() && protocol.stageStarted() && !protocol.holding())
        for (const auto& c : scene.stages[protocol.stageIndex()].changes) ramping_keys.insert(c.table + "." + c.key);

    std::set<std::string> seen;
    for (const auto& [table, set] : scene.tables) {
        const bool core = isCoreTable(table);
        if (!core && !sim.hasEffect(table)) continue;  // the effect list itself is checked by the load
        for (std::size_t i = 0; i < set.specs().size(); ++i) {
            const ParamSpec& spec = set.specs()[i];
            const std::string target = table + "." + spec.key;
            seen.insert(target);
            const double value = set.number(static_cast<int>(i));
            const bool from_param = given.count(target) > 0;
            const std::string where = from_param ? "--param " + target : scene.where(table, spec.key);
            const auto rec = saved.params.find(target);
            if (rec == saved.params.end() || rec->second.definition != describeDefinition(spec)) {
                // The binary that saved the state defines this key otherwise (or not at all).
                const std::string what = "[" + table + "] key '" + spec.key + "' is defined as '" +
                                         describeDefinition(spec) + "' in this cellsim, as '" +
                                         (rec == saved.params.end() ? "(no such key)" : rec->second.definition) +
                                         "' in the one that saved the state";
                if (core && readByLoadedRun(table, spec.key))
                    v.notes.push_back(what + "; the loaded run uses " + valueText(spec, value));
                else
                    v.refused.push_back(what + ": the saved numbers may mean something else here");
                continue;
            }
            const double recorded = rec->second.value;
            if (core) {
                if (value == recorded) continue;
                const std::string what = where + " = " + valueText(spec, value) + ", the state was saved with " +
                                         valueText(spec, recorded);
                if (readByLoadedRun(table, spec.key))
                    v.notes.push_back(what + "; applied from t = " + timeText(sim.world().time_s));
                else
                    v.refused.push_back(what + ": it set up the world the state holds");
                continue;
            }
            const double state_value = sim.parameter(table, spec.key);
            const std::string what = where + " = " + valueText(spec, value) + ", the loaded state has " +
                                     valueText(spec, state_value);
            if (stage_keys.count(target)) {
                // A stage set the state's value; the scene's value is where the run started.
                if (value == recorded) {
                    if (from_param && value != state_value)
                        v.notes.push_back("--param " + target + " = " + valueText(spec, value) +
                                          " is the value the state was saved with; a stage has changed it since, "
                                          "and the state's " + valueText(spec, state_value) + " stays");
                    continue;
                }
                if (!from_param)
                    v.refused.push_back(where + " = " + valueText(spec, value) + ", the state was saved with " +
                                        valueText(spec, recorded) + ": a stage the loaded state has begun sets this "
                                        "key (the state has " + valueText(spec, state_value) +
                                        "), so a new starting value cannot reach it; restore it, or give the value "
                                        "with --param to set it from the loaded time");
                else if (ramping_keys.count(target))
                    v.refused.push_back(what + ": the current stage is still ramping it, and its ramp would "
                                               "overwrite it at the next sample");
                else if (!spec.live)
                    v.refused.push_back(what + ": it sets up a run (it is not live)");
                else
                    v.live_changes.push_back({table, spec.key, what, value});
                continue;
            }
            // The state's value is the scene's as saved, or a live change made before saving: a --param that
            // differs from it, or a file value edited since the save, is applied.
            const bool changed = from_param ? value != state_value : value != recorded && value != state_value;
            if (!changed) continue;
            if (!spec.live) v.refused.push_back(what + ": it sets up a run (it is not live)");
            else v.live_changes.push_back({table, spec.key, what, value});
        }
    }
    for (const auto& [target, rec] : saved.params)
        if (!seen.count(target))
            v.refused.push_back(target + " (" + rec.definition + ") was a parameter of the state's run; this cellsim "
                                "or this scene has no such key");

    const std::size_t stages = std::max(scene.stages.size(), saved.stages.size());
    for (std::size_t s = 0; s < stages; ++s) {
        const std::string now = s < scene.stages.size() ? describeStage(scene.stages[s]) : "(none)";
        const std::string then = s < saved.stages.size() ? saved.stages[s] : "(none)";
        if (now == then) continue;
        const std::string what = scene.path + ": [[stage]] #" + std::to_string(s + 1) + " is " + now +
                                 "; the state was saved with " + then;
        if (s < begun)
            v.refused.push_back(what + ": the loaded state has begun that stage");
        else
            v.notes.push_back(what + "; the loaded state has not reached it: it runs as the file says now");
    }
}

}  // namespace

void applySceneOverState(Runner& runner, const Scene& scene, const std::vector<std::string>& params,
                         const std::string& state_path) {
    std::set<std::string> given;
    for (const auto& p : params) given.insert(paramTarget(p));
    Verdicts v;
    if (runner.savedScene()) compareWithRecord(runner, scene, *runner.savedScene(), given, v);
    else compareWithoutRecord(runner, scene, given, params, v);
    if (!v.refused.empty()) {
        std::string m = state_path + ": the scene " + (scene.path.empty() ? scene.name : scene.path) +
                        " differs from the one the state was saved from where a loaded state cannot follow:";
        for (const auto& r : v.refused) m += "\n  " + r;
        throw InputError(m + "\nrun the scene from its start, or restore the values");
    }
    for (const auto& n : v.notes) std::fprintf(stderr, "note: %s\n", n.c_str());
    for (const auto& c : v.live_changes) {
        const std::string clamp = runner.setParameter(c.table, c.key, c.value);
        std::fprintf(stderr, "note: %s; applied from t = %.6g s%s%s\n", c.what.c_str(), runner.sim().world().time_s,
                     clamp.empty() ? "" : ": ", clamp.c_str());
    }
}

}  // namespace cellsim::app
