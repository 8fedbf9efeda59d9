#include "app/state_overrides.hpp"

#include <cstdio>
#include <set>
#include <sstream>

#include "engine/core/input_error.hpp"

namespace cellsim::app {

namespace {

// "table.key" of a --param assignment (applyOverride has already checked its form).
std::string paramTarget(const std::string& assignment) { return assignment.substr(0, assignment.find('=')); }

// Core-table values a loaded run still reads from the scene: the output interval and the thread count.
bool appliesToLoadedRun(const std::string& table, const std::string& key) {
    return table == "output" || (table == "numerics" && key == "threads");
}

}  // namespace

void applySceneOverState(Runner& runner, const Scene& scene, const std::vector<std::string>& params) {
    Simulation& sim = runner.sim();
    std::set<std::string> given;
    for (const auto& p : params) {
        const std::string target = paramTarget(p);
        const std::string table = target.substr(0, target.find('.'));
        const std::string key = target.substr(target.find('.') + 1);
        if (!sim.hasEffect(table) && !appliesToLoadedRun(table, key))
            throw InputError("--param " + p + ": [" + table + "] sets up a run and cannot change a loaded state; "
                             "run the scene from its start, or give it without --load-state");
        given.insert(target);
    }
    // Keys a stage or sweep state changes differ from the file by design once the protocol has run.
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
            const double value = wanted.number(static_cast<int>(i));
            const double saved = sim.parameter(effect, spec.key);
            if (value == saved) continue;
            std::ostringstream what;
            what.precision(6);
            what << (from_param ? "--param " + target : scene.where(effect, spec.key)) << " = " << value << " "
                 << spec.unit << ", the loaded state has " << saved << " " << spec.unit;
            if (!spec.live)
                throw InputError(what.str() + ": this parameter sets up a run and cannot change on a loaded state "
                                              "(it is not live); run the scene from its start, or restore the value");
            const std::string clamp = runner.setParameter(effect, spec.key, value);
            std::fprintf(stderr, "note: %s; applied from t = %.6g s%s%s\n", what.str().c_str(), sim.world().time_s,
                         clamp.empty() ? "" : ": ", clamp.c_str());
        }
    }
}

}  // namespace cellsim::app
