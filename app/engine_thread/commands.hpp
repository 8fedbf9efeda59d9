#pragma once
// What the UI can ask of the engine thread. Plain values: the UI never touches the engine itself; the engine
// thread applies these between steps (DESIGN lesson 4: GUI edits go through a queue drained between steps).
#include <cstdint>
#include <string>
#include <variant>

namespace cellsim::app {

// How fast the engine runs.
struct Speed {
    enum class Mode {
        FlatOut,        // as fast as it can
        RealTime,       // simulated time advances at realtime_factor simulated seconds per wall second
        StepsPerFrame,  // steps_per_frame steps for every frame the UI shows (frameShown())
    };
    Mode mode = Mode::FlatOut;
    double realtime_factor = 1e-5;         // simulated s per wall-clock s (the cell lives on a µs scale)
    std::uint64_t steps_per_frame = 100;   // [steps]
};

namespace cmd {
struct SetParameter {   // table.key = value, e.g. osmotic_transport.external_potential_Pa = -3e5
    std::string table, key;
    double value = 0;   // SI, in the parameter's unit
};
struct SetRunning { bool running = true; };
struct Step { std::uint64_t steps = 1; };   // while paused: advance this many steps, then stay paused
struct Reset {};                              // reload the scene file and start again
struct LoadScene { std::string path; };       // a scene file (names are resolved by the UI)
struct SetSpeed { Speed speed; };
// The accuracy preset (engine/scene/presets.hpp: classroom, balanced, publication; "" = each scene file's own
// settings): reloads the current scene with it, and every scene loaded after it gets it too.
struct SetAccuracyPreset { std::string name; };
struct ReleaseHeld {};                        // let the scene's protocol drive the parameters again
}  // namespace cmd

using Command = std::variant<cmd::SetParameter, cmd::SetRunning, cmd::Step, cmd::Reset, cmd::LoadScene,
                             cmd::SetSpeed, cmd::ReleaseHeld, cmd::SetAccuracyPreset>;

}  // namespace cellsim::app
