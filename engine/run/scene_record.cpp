#include "engine/run/scene_record.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "engine/core/input_error.hpp"

namespace cellsim {

namespace {

constexpr const char* kFirstLine = "cellsim scene record 1";

// %.17g: every double back exactly, so equal values compare equal after the round trip.
std::string exact(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

// Names and labels on one line of the record (a TOML string may hold a newline).
std::string oneLine(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    return s;
}

}  // namespace

std::string describeDefinition(const ParamSpec& s) {
    std::string d;
    switch (s.type) {
        case ParamType::Real: d = "real " + s.unit + " [" + exact(s.min) + ", " + exact(s.max) + "]"; break;
        case ParamType::Integer: d = "integer [" + exact(s.min) + ", " + exact(s.max) + "]"; break;
        case ParamType::Boolean: d = "boolean"; break;
        case ParamType::Choice:
            d = "choice ";
            for (std::size_t i = 0; i < s.choices.size(); ++i) d += (i ? "|" : "") + s.choices[i];
            break;
    }
    return s.live ? d + " live" : d;
}

std::string describeStage(const Stage& st) {
    // Appended piece by piece: GCC 12 warns (-Wrestrict, falsely) on "literal" + std::string here.
    std::string d = "'";
    d += oneLine(st.label);
    d += "', until ";
    d += st.until_steady ? "steady" : "time";
    d += ", duration_s " + exact(st.duration_s) + ", ramp_s " + exact(st.ramp_s);
    if (st.fresh_reference) d += ", fresh reference";
    if (st.sweep_state) d += ", sweep state";
    if (!st.changes.empty()) d += ", changes:";
    for (std::size_t i = 0; i < st.changes.size(); ++i) {
        d += i ? ", " : " ";
        d += st.changes[i].table + "." + st.changes[i].key + " = " + exact(st.changes[i].value);
    }
    return d;
}

SceneRecord recordScene(const Scene& scene) {
    SceneRecord r;
    r.scene_name = oneLine(scene.name);
    r.state_index = scene.state_index;
    for (const auto& [table, set] : scene.tables)
        for (std::size_t i = 0; i < set.specs().size(); ++i)
            r.params[table + "." + set.specs()[i].key] = {set.number(static_cast<int>(i)), describeDefinition(set.specs()[i])};
    for (const Stage& st : scene.stages) r.stages.push_back(describeStage(st));
    return r;
}

std::string sceneRecordText(const Scene& scene) {
    const SceneRecord r = recordScene(scene);
    std::string t = std::string(kFirstLine) + "\nscene " + r.scene_name + "\nstate " + std::to_string(r.state_index) + "\n";
    for (const auto& [key, p] : r.params) t += "param " + key + " " + exact(p.value) + " " + p.definition + "\n";
    for (const auto& s : r.stages) t += "stage " + s + "\n";
    return t;
}

SceneRecord parseSceneRecord(const std::string& text, const std::string& source) {
    std::istringstream in(text);
    std::string line;
    auto fail = [&](const std::string& what) -> void {
        throw InputError(source + ": state file: its scene record " + what);
    };
    if (!std::getline(in, line) || line != kFirstLine) fail("does not start with '" + std::string(kFirstLine) + "'");
    SceneRecord r;
    while (std::getline(in, line)) {
        const auto space = line.find(' ');
        const std::string kind = line.substr(0, space), rest = space == std::string::npos ? "" : line.substr(space + 1);
        if (kind == "scene") {
            r.scene_name = rest;
        } else if (kind == "state") {
            char* end = nullptr;
            const long v = std::strtol(rest.c_str(), &end, 10);
            if (rest.empty() || *end != '\0' || v < -1 || v > 1000000) fail("has a bad state line '" + line + "'");
            r.state_index = static_cast<int>(v);
        } else if (kind == "param") {
            const auto a = rest.find(' ');
            if (a == std::string::npos || a == 0) fail("has a bad param line '" + line + "'");
            const auto b = rest.find(' ', a + 1);
            const std::string number = rest.substr(a + 1, b == std::string::npos ? std::string::npos : b - a - 1);
            char* end = nullptr;
            const double v = std::strtod(number.c_str(), &end);
            if (number.empty() || *end != '\0') fail("has a bad value in '" + line + "'");
            r.params[rest.substr(0, a)] = {v, b == std::string::npos ? "" : rest.substr(b + 1)};
        } else if (kind == "stage") {
            r.stages.push_back(rest);
        } else {
            fail("has an unknown line '" + line.substr(0, 80) + "'");
        }
    }
    return r;
}

}  // namespace cellsim
