#pragma once
// What the window itself remembers between frames (never simulation state: that arrives in EngineFrames).
#include <chrono>
#include <cstdint>
#include <map>
#include <string>

#include "app/engine_thread/commands.hpp"
#include "engine/core/water_potential.hpp"
#include "render/render_options.hpp"

namespace cellsim::app::gui {

struct UiState {
    render::Field field = render::Field::Pressure;
    bool hide_ui = false;
    bool large_font = false;
    bool show_shortcuts = false;
    bool quit = false;
    bool screenshot_requested = false;       // F12: saved at the end of this frame
    Speed speed;                             // what the speed controls show (sent with cmd::SetSpeed)
    double temperature_K = kRoomTemperature_K;  // for the humidity <-> Psi_e conversion

    // A slider being dragged shows its own value, not the engine's (which lags a frame or two behind).
    std::map<std::string, double> editing;

    // One transient line at the bottom of the panel ("screenshot saved to ...").
    std::string notice;
    std::chrono::steady_clock::time_point notice_until{};
    void tell(std::string text, double seconds = 6.0) {
        notice = std::move(text);
        notice_until = std::chrono::steady_clock::now() +
                       std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                           std::chrono::duration<double>(seconds));
    }

    // Clamp notes: the newest one stays on screen for a while after it first appears.
    std::string last_note;
    std::chrono::steady_clock::time_point last_note_since{};

    // Per run: the view scale grows to the largest cell seen, so a drying cell is seen to shrink.
    std::uint64_t view_run_id = 0;
    double view_half_extent_m = 0;
};

}  // namespace cellsim::app::gui
