#pragma once
// What the window itself remembers between frames (never simulation state: that arrives in EngineFrames).
#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "app/engine_thread/commands.hpp"
#include "engine/core/water_potential.hpp"
#include "render/render_options.hpp"

namespace cellsim::app::gui {

struct ItemRect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // window pixels, origin top left
};

struct UiState {
    render::Field field = render::Field::Pressure;
    // The colour range held fixed (lock button) while the cell dries, in the field's SI unit; it ends when the
    // field changes.
    bool colour_locked = false;
    render::Field locked_field = render::Field::Pressure;
    double locked_min_si = 0, locked_max_si = 1;
    bool hide_ui = false;
    bool large_font = false;
    bool show_shortcuts = false;
    bool quit = false;
    bool screenshot_requested = false;       // F12: saved at the end of this frame
    bool compare_toggle_requested = false;   // View > Compare (C): open or close the second cell
    Speed speed;                             // what the speed controls show (sent with cmd::SetSpeed)
    double temperature_K = kRoomTemperature_K;  // for the humidity <-> Psi_e conversion

    // A slider being dragged shows its own value, not the engine's (which lags a frame or two behind).
    std::map<std::string, double> editing;
    std::string typing;  // the logarithmic slider whose value is being typed (Ctrl+click), "" for none

    // Where the named controls were drawn this frame (for the --probe file that input tests read).
    std::map<std::string, ItemRect> item_rects;
    float panel_scroll_max_px = 0;  // how far the controls panel scrolls (0: everything fits)
    int hovered_cell = -1;          // the tissue cell under the pointer (its tooltip shown), -1 for none
    std::vector<ItemRect> cell_centres;  // each tissue cell's centroid in window pixels (x0, y0) this frame
    bool pointer_over_picture = false;   // the pointer over the (first) cell picture, and where that is [m]
    double pointer_x_m = 0, pointer_y_m = 0;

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
