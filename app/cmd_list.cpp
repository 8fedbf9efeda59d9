// cellsim scenes / cellsim effects: what there is to run, and every parameter with unit, default and range.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/commands.hpp"
#include "app/scene_paths.hpp"
#include "engine/effects/effect.hpp"
#include "engine/core/input_error.hpp"
#include "engine/scene/scene.hpp"

namespace cellsim::app {

namespace {

std::string defaultText(const ParamSpec& s) {
    char buf[64];
    switch (s.type) {
    case ParamType::Boolean: return s.default_value != 0 ? "true" : "false";
    case ParamType::Choice: return "\"" + s.choices.at(static_cast<std::size_t>(s.default_value)) + "\"";
    case ParamType::Integer: std::snprintf(buf, sizeof buf, "%.0f", s.default_value); return buf;
    case ParamType::Real: break;
    }
    std::snprintf(buf, sizeof buf, "%g", s.default_value);
    return buf;
}

void printParams(const std::vector<ParamSpec>& specs) {
    for (const auto& s : specs) {
        std::printf("    %-30s = %-14s %s%s\n", s.key.c_str(), defaultText(s).c_str(),
                    ParamSet::describeExpected(s).c_str(), s.live ? "  [live]" : "");
        std::printf("        %s\n", s.help.c_str());
    }
}

}  // namespace

std::function<int()> addScenesCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("scenes", "list the scenes under assets/scenes, one line each");
    (void)cmd;
    return []() -> int {
        const std::string dir = sceneDirectory();
        for (const auto& file : listSceneFiles()) {
            const std::string rel = std::filesystem::relative(file, dir).replace_extension("").string();
            try {
                const Scene s = loadScene(file);
                std::printf("%-28s [%s] %s\n", rel.c_str(), s.category.c_str(), s.description.c_str());
            } catch (const InputError& e) {
                std::printf("%-28s INVALID: %s\n", rel.c_str(), e.what());
            }
        }
        return 0;
    };
}

std::function<int()> addEffectsCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("effects", "list every effect and core table with parameters, units, defaults, ranges");
    (void)cmd;
    return []() -> int {
        std::printf("Effects (list them in a scene's effects = [...]; each takes a table named after it):\n\n");
        for (const auto& e : effectRegistry()) {
            std::string phases;
            for (int p = 0; p < kPhaseCount; ++p)
                if (e.phases & phaseBit(static_cast<Phase>(p))) phases += std::string(phases.empty() ? "" : ", ") + phaseName(static_cast<Phase>(p));
            std::printf("%s  (phases: %s)\n    %s\n", e.name.c_str(), phases.c_str(), e.summary.c_str());
            printParams(e.params);
            std::printf("\n");
        }
        std::printf("Core tables (every scene has them):\n\n");
        for (const auto& [name, specs] : coreTables()) {
            std::printf("[%s]\n", name.c_str());
            printParams(*specs);
            std::printf("\n");
        }
        return 0;
    };
}

}  // namespace cellsim::app
