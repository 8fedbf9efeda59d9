#include "engine/scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "engine/effects/effect.hpp"
#include "engine/core/input_error.hpp"
#include "engine/scene/presets.hpp"

namespace cellsim {

namespace {

const std::vector<ParamSpec>* specsOf(const std::string& table) {
    for (const auto& [name, specs] : coreTables())
        if (name == table) return specs;
    if (const EffectInfo* e = findEffect(table)) return &e->params;
    return nullptr;
}

bool isCoreTable(const std::string& t) {
    for (const auto& [name, specs] : coreTables())
        if (name == t) return true;
    return false;
}

std::string validKeys(const std::vector<ParamSpec>& specs) {
    if (specs.empty()) return "(this effect has no parameters)";
    std::string s;
    for (const auto& p : specs) s += (s.empty() ? "" : ", ") + p.key;
    return s;
}

class Loader {
public:
    explicit Loader(std::string source) : source_(std::move(source)) {}

    [[noreturn]] void fail(const toml::source_region& where, const std::string& what) const {
        std::ostringstream o;
        o << source_;
        if (where.begin.line > 0) o << ":" << where.begin.line;
        o << ": " << what;
        throw InputError(o.str());
    }

    std::string describe(const toml::node& n) const {
        std::ostringstream o;
        if (n.is_string()) o << '"' << n.as_string()->get() << '"';
        else if (n.is_integer()) o << n.as_integer()->get();
        else if (n.is_floating_point()) o << n.as_floating_point()->get();
        else if (n.is_boolean()) o << (n.as_boolean()->get() ? "true" : "false");
        else o << "a " << n.type();
        return o.str();
    }

    // Converts one TOML value for spec s; fails with file:line, key, expected and got.
    double value(const ParamSpec& s, const toml::node& n, const std::string& where) const {
        const std::string prefix = where + ": ";
        switch (s.type) {
        case ParamType::Real:
        case ParamType::Integer: {
            double v = 0;
            if (n.is_integer()) v = static_cast<double>(n.as_integer()->get());
            else if (n.is_floating_point()) v = n.as_floating_point()->get();
            else fail(n.source(), prefix + "expected " + ParamSet::describeExpected(s) + "; got " + describe(n));
            const std::string err = ParamSet::validateNumber(s, v);
            if (!err.empty()) fail(n.source(), prefix + err + "; got " + describe(n));
            return v;
        }
        case ParamType::Boolean:
            if (!n.is_boolean()) fail(n.source(), prefix + "expected true or false; got " + describe(n));
            return n.as_boolean()->get() ? 1.0 : 0.0;
        case ParamType::Choice: {
            if (n.is_string()) {
                const auto& c = s.choices;
                const auto it = std::find(c.begin(), c.end(), n.as_string()->get());
                if (it != c.end()) return static_cast<double>(it - c.begin());
            }
            fail(n.source(), prefix + "expected " + ParamSet::describeExpected(s) + "; got " + describe(n));
        }
        }
        return 0;
    }

    std::string requireString(const toml::table& t, const char* key, bool required) const {
        const toml::node* n = t.get(key);
        if (!n) {
            if (required) fail(t.source(), std::string("missing key '") + key + "': expected a string");
            return {};
        }
        if (!n->is_string()) fail(n->source(), std::string("key '") + key + "': expected a string; got " + describe(*n));
        return n->as_string()->get();
    }

    void fillTable(ParamSet& set, const toml::table& t, const std::string& table_name,
                   std::map<std::string, int>& lines) const {
        for (auto&& [k, v] : t) {
            const std::string key(k.str());
            if (k.source().begin.line > 0) lines[table_name + "." + key] = static_cast<int>(k.source().begin.line);
            const int i = set.indexOf(key);
            if (i < 0)
                fail(k.source(), "unknown key '" + key + "' in [" + table_name + "]; valid keys: " + validKeys(set.specs()));
            set.setNumber(i, value(set.specs()[static_cast<std::size_t>(i)], v, "[" + table_name + "] key '" + key + "'"));
        }
    }

    // The parameter changes of a [stage.TABLE] or [state.TABLE] sub-table, validated against TABLE's specs.
    void changes(const toml::table& t, const ParamSet& set, const std::string& table, const std::string& where,
                 const char* kind, std::vector<ParamChange>& out) const {
        for (auto&& [pk, pv] : t) {
            const std::string pkey(pk.str());
            const int i = set.indexOf(pkey);
            if (i < 0)
                fail(pk.source(), where + ": unknown key '" + pkey + "' in [" + kind + "." + table +
                                      "]; valid keys: " + validKeys(set.specs()));
            const ParamSpec& spec = set.specs()[static_cast<std::size_t>(i)];
            out.push_back({table, pkey, value(spec, pv, where + " [" + table + "] key '" + pkey + "'")});
        }
    }

    Stage stage(const toml::table& t, const Scene& scene, std::size_t index) const {
        Stage st;
        st.label = "stage " + std::to_string(index + 1);
        const std::string where = "[[stage]] #" + std::to_string(index + 1);
        for (auto&& [k, v] : t) {
            const std::string key(k.str());
            if (key == "label") {
                if (!v.is_string()) fail(v.source(), where + " key 'label': expected a string; got " + describe(v));
                st.label = v.as_string()->get();
            } else if (key == "until") {
                const std::string u = v.is_string() ? v.as_string()->get() : "";
                if (u != "steady" && u != "time")
                    fail(v.source(), where + " key 'until': expected \"steady\" or \"time\"; got " + describe(v));
                st.until_steady = u == "steady";
            } else if (key == "duration_s" || key == "ramp_s") {
                const ParamSpec spec = realParam(key, "s", 0, key == "ramp_s" ? 0.0 : 1e-12, 10.0, "");
                (key == "duration_s" ? st.duration_s : st.ramp_s) = value(spec, v, where + " key '" + key + "'");
            } else if (key == "fresh_reference") {
                st.fresh_reference = value(boolParam(key, false, ""), v, where + " key 'fresh_reference'") != 0;
            } else if (key == "state") {
                st.sweep_state = value(boolParam(key, false, ""), v, where + " key 'state'") != 0;
            } else if (v.is_table()) {
                if (!scene.hasEffect(key))
                    fail(k.source(), where + ": table '" + key + "' is not an effect of this scene; effects listed: " +
                                         listEffects(scene));
                changes(*v.as_table(), scene.table(key), key, where, "stage", st.changes);
            } else {
                fail(k.source(), where + ": unknown key '" + key +
                                     "'; valid keys: label, until, duration_s, ramp_s, fresh_reference, state, "
                                     "or a table named after an effect");
            }
        }
        return st;
    }

    SweepState sweepState(const toml::table& t, const Scene& scene, std::size_t index) const {
        SweepState st;
        st.label = "state " + std::to_string(index + 1);
        const std::string where = "[[state]] #" + std::to_string(index + 1);
        for (auto&& [k, v] : t) {
            const std::string key(k.str());
            if (key == "label") {
                if (!v.is_string()) fail(v.source(), where + " key 'label': expected a string; got " + describe(v));
                st.label = v.as_string()->get();
            } else if (key == "fresh_reference") {
                st.fresh_reference = value(boolParam(key, false, ""), v, where + " key 'fresh_reference'") != 0;
            } else if (v.is_table() && scene.tables.count(key)) {
                changes(*v.as_table(), scene.table(key), key, where, "state", st.changes);
            } else {
                fail(k.source(), where + ": unknown key '" + key +
                                     "'; valid keys: label, fresh_reference, or a table of the scene (geometry, an "
                                     "effect, ...)");
            }
        }
        return st;
    }

    static std::string listEffects(const Scene& s) {
        std::string r;
        for (const auto& e : s.effects) r += (r.empty() ? "" : ", ") + e;
        return r.empty() ? "(none)" : r;
    }

    Scene load(const toml::table& root) const {
        Scene scene;
        scene.path = source_;
        scene.name = requireString(root, "name", true);
        scene.category = requireString(root, "category", false);
        scene.description = requireString(root, "description", false);

        const toml::node* eff = root.get("effects");
        if (!eff || !eff->is_array())
            fail(eff ? eff->source() : root.source(),
                 "key 'effects': expected an array of effect names; valid names: " + effectNames());
        std::set<std::string> seen;
        for (const toml::node& n : *eff->as_array()) {
            if (!n.is_string()) fail(n.source(), "key 'effects': expected effect names (strings); got " + describe(n));
            const std::string name = n.as_string()->get();
            if (!findEffect(name)) fail(n.source(), "unknown effect '" + name + "'; valid names: " + effectNames());
            if (!seen.insert(name).second) fail(n.source(), "effect '" + name + "' is listed twice");
            scene.effects.push_back(name);
        }
        // Parameter sets with defaults for the core tables and each listed effect (nothing for others).
        for (const auto& [name, specs] : coreTables()) scene.tables.emplace(name, ParamSet(name, specs));
        for (const auto& e : scene.effects) scene.tables.emplace(e, ParamSet(e, specsOf(e)));

        for (auto&& [k, v] : root) {
            const std::string key(k.str());
            if (key == "name" || key == "category" || key == "description" || key == "effects" || key == "preset")
                continue;
            if (key == "stage" || key == "state") {
                if (!v.is_array_of_tables()) fail(v.source(), "key '" + key + "': expected [[" + key + "]] tables");
                continue;  // after all tables are read
            }
            if (!v.is_table()) fail(k.source(), "unknown top-level key '" + key + "'");
            if (isCoreTable(key) || scene.hasEffect(key)) {
                fillTable(scene.tables.at(key), *v.as_table(), key, scene.key_lines);
            } else if (findEffect(key)) {
                fail(k.source(), "table [" + key + "] configures effect '" + key +
                                     "', which is not in effects = [...]; listed: " + listEffects(scene));
            } else {
                std::string valid = "geometry, numerics, steady_state, output, stage, or an effect: " + effectNames();
                fail(k.source(), "unknown table [" + key + "]; valid: " + valid);
            }
        }
        if (const toml::node* st = root.get("stage")) {
            std::size_t i = 0;
            for (const toml::node& n : *st->as_array()) scene.stages.push_back(stage(*n.as_table(), scene, i++));
        }
        if (scene.stages.empty()) scene.stages.push_back(Stage{"run", {}, 0, true, 1e-3, false, false});
        if (const toml::node* st = root.get("state")) {
            std::size_t i = 0;
            for (const toml::node& n : *st->as_array()) scene.states.push_back(sweepState(*n.as_table(), scene, i++));
        }
        if (const std::string missing = missingEffectDependency(scene.effects); !missing.empty())
            fail(eff->source(), "key 'effects': " + missing);
        applyNamedPreset(root, scene);
        return scene;
    }

private:
    // preset = "classroom": the accuracy preset, applied over the tables above (it rescales from the scene's
    // own resolution, docs/accuracy.md); --param overrides given later win over it.
    void applyNamedPreset(const toml::table& root, Scene& scene) const {
        const toml::node* n = root.get("preset");
        if (!n) return;
        const std::string name = requireString(root, "preset", false);
        if (!findPreset(name)) fail(n->source(), "key 'preset': unknown accuracy preset \"" + name + "\"; valid: " + presetNames());
        try {
            applyPreset(scene, name);
        } catch (const InputError& e) {
            fail(n->source(), "key 'preset': " + std::string(e.what()));
        }
    }

    std::string source_;
};

}  // namespace

std::string Scene::where(const std::string& table_name, const std::string& key) const {
    std::string w = path.empty() ? name : path;
    const auto it = key_lines.find(table_name + "." + key);
    if (it != key_lines.end() && it->second == kFromOverride) return "--param " + table_name + "." + key;
    if (it != key_lines.end()) w += ":" + std::to_string(it->second);
    return w + ": [" + table_name + "] key '" + key + "'";
}

const ParamSet& Scene::table(const std::string& name) const {
    const auto it = tables.find(name);
    if (it == tables.end()) throw std::logic_error("scene has no table [" + name + "]");
    return it->second;
}

ParamSet& Scene::table(const std::string& name) {
    const auto it = tables.find(name);
    if (it == tables.end()) throw std::logic_error("scene has no table [" + name + "]");
    return it->second;
}

bool Scene::hasEffect(const std::string& name) const {
    return std::find(effects.begin(), effects.end(), name) != effects.end();
}

Scene parseScene(const std::string& text, const std::string& source_name) {
    toml::table root;
    try {
        root = toml::parse(text, source_name);
    } catch (const toml::parse_error& e) {
        std::ostringstream o;
        o << source_name << ":" << e.source().begin.line << ": TOML syntax error: " << e.description();
        throw InputError(o.str());
    }
    return Loader(source_name).load(root);
}

Scene loadScene(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw InputError(path + ": is a folder, expected a scene file (.toml) or a scene name (`cellsim scenes`)");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open scene file");
    std::stringstream ss;
    ss << in.rdbuf();
    return parseScene(ss.str(), path);
}

double parseValueText(const ParamSpec& spec, const std::string& text, const std::string& where) {
    switch (spec.type) {
    case ParamType::Boolean:
        if (text == "true" || text == "1") return 1;
        if (text == "false" || text == "0") return 0;
        throw InputError(where + ": expected true or false; got \"" + text + "\"");
    case ParamType::Choice: {
        const auto it = std::find(spec.choices.begin(), spec.choices.end(), text);
        if (it == spec.choices.end())
            throw InputError(where + ": expected " + ParamSet::describeExpected(spec) + "; got \"" + text + "\"");
        return static_cast<double>(it - spec.choices.begin());
    }
    case ParamType::Real:
    case ParamType::Integer: {
        std::size_t used = 0;
        double v = 0;
        try {
            v = std::stod(text, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used == 0 || used != text.size())
            throw InputError(where + ": expected " + ParamSet::describeExpected(spec) + "; got \"" + text + "\"");
        const std::string err = ParamSet::validateNumber(spec, v);
        if (!err.empty()) throw InputError(where + ": " + err + "; got " + text);
        return v;
    }
    }
    return 0;
}

Scene sceneForState(const Scene& scene, std::size_t index) {
    if (index >= scene.states.size())
        throw InputError(scene.path + ": sweep state " + std::to_string(index) + " does not exist (the scene has " +
                         std::to_string(scene.states.size()) + ")");
    Scene s = scene;
    for (const ParamChange& c : scene.states[index].changes) {
        ParamSet& set = s.table(c.table);
        set.setNumber(set.indexOf(c.key), c.value);
    }
    s.states.clear();
    s.state_index = static_cast<int>(index);
    for (auto& st : s.stages) st.sweep_state = st.fresh_reference = false;
    if (!s.stages.empty()) {
        s.stages.back().sweep_state = true;
        s.stages.back().label = scene.states[index].label;
        s.stages.back().fresh_reference = scene.states[index].fresh_reference;
    }
    return s;
}

void applyOverride(Scene& scene, const std::string& assignment) {
    const std::string where = "--param " + assignment;
    const auto eq = assignment.find('=');
    const auto dot = assignment.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq)
        throw InputError(where + ": expected table.key=value, e.g. osmotic_transport.permeability_m_Pa_s=1e-6");
    const std::string table = assignment.substr(0, dot);
    const std::string key = assignment.substr(dot + 1, eq - dot - 1);
    const std::string text = assignment.substr(eq + 1);
    const auto it = scene.tables.find(table);
    if (it == scene.tables.end()) {
        if (findEffect(table))
            throw InputError(where + ": effect '" + table + "' is not in this scene's effects");
        throw InputError(where + ": unknown table '" + table + "'; valid: geometry, numerics, steady_state, output, "
                                 "or an effect of the scene");
    }
    const int i = it->second.indexOf(key);
    if (i < 0)
        throw InputError(where + ": unknown key '" + key + "' in [" + table + "]; valid keys: " +
                         validKeys(it->second.specs()));
    it->second.setNumber(i, parseValueText(it->second.specs()[static_cast<std::size_t>(i)], text, where));
    scene.key_lines[table + "." + key] = Scene::kFromOverride;
}

}  // namespace cellsim
