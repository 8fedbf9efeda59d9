#pragma once
// EngineFrame: everything the UI shows about the simulation at one measurement, copied out by the engine
// thread so the UI never reads engine state (DESIGN lesson 1). Every field is overwritten at each publish.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "app/engine_thread/commands.hpp"
#include "engine/core/diagnostics.hpp"
#include "engine/effects/effect.hpp"
#include "engine/run/protocol.hpp"
#include "engine/step/simulation.hpp"
#include "engine/snapshot.hpp"

namespace cellsim::app {

// The current value of one live parameter of the scene (what the sliders show).
struct LiveParameter {
    std::string table, key;
    double value = 0;   // SI, in the spec's unit
};

// Measurements of the run so far, for the plots; decimated (every other point dropped) when it grows long.
struct RunHistory {
    std::vector<double> time_s, turgor_Pa, mass_kg, area_m2;
    // A tissue's mean X_i/X0_i over its surface and over its inner cells (empty for a single cell; NaN where a
    // group has no cell, as a one-ring tissue has no inner cell).
    std::vector<double> surface_moisture, inner_moisture;
    std::size_t size() const { return time_s.size(); }
};

struct EngineFrame {
    std::uint64_t serial = 0;    // publish counter, 0 = nothing published yet
    std::uint64_t run_id = 0;    // +1 at every reset or scene load: the UI clears what it keeps per run

    // Scene (empty when it failed to load: see error)
    bool has_scene = false;
    std::string scene_path, scene_name, scene_category, scene_description;
    std::vector<std::string> effects;          // the effects the scene lists
    std::vector<LiveParameter> live_parameters;
    std::string accuracy_preset;               // the accuracy preset the scene runs with, "" = its own settings
    std::string accuracy_choice;               // what the user chose ("" = each scene's own), even if it did not apply
    std::string dried_recipe_missing;          // engine/scene/dried_recipe.hpp: "" when the scene can hold a dried cell

    Snapshot snapshot;           // flagged_fluid/flagged_wall set when a health check failed
    Measurements measurements;   // the newest measurement
    StepBudget budget;           // dt, stability limit, margin
    std::array<double, kPhaseCount> phase_ms_per_step{};  // wall time per step of each phase [ms]
    double water_balance_rel = 0;  // |M - M(0) - integral flux dt| / M
    double steps_per_second = 0;   // engine speed over the last half second [steps/s]

    // Health
    bool healthy = true;
    std::string failed_check;    // monitor name, e.g. "bond_stretch"
    std::string health_message;  // which check, which particles, step, time

    // Run state
    bool running = false;
    Speed speed;
    std::size_t stage_index = 0, stage_count = 0;
    std::string stage_label;     // "" after the last stage
    FreshReference fresh;        // X0, A0, ... once the fresh stage has ended (valid)
    double moisture_ratio = 0;   // X/X0 = M / M_fresh, 0 while the fresh reference is unknown
    double area_ratio = 0;       // A/A0, 0 while unknown
    RunHistory history;

    // Messages
    std::vector<std::string> notes;  // clamp notes of parameter changes (newest last, the last few only)
    std::vector<std::string> held;   // "table.key" the user set, held against the scene's protocol
    std::string error;               // engine exception (a scene that fails to load, ...); "" when none
};

}  // namespace cellsim::app
