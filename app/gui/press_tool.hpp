#pragma once
// The Press tool (docs/compression.md): in a scene that lists rigid_plates and/or probe, buttons to close,
// hold and open the plates, a read-out of the gap, strain and force, a live force-strain plot, and the mouse
// probe: with "Probe" on, dragging in the cell picture presses a round indenter where the pointer is.
#include <cstdint>
#include <vector>

#include "app/engine_thread/engine_frame.hpp"
#include "app/gui/gui_actions.hpp"
#include "render/view_transform.hpp"

namespace cellsim::app::gui {

class PressTool {
public:
    // True when the scene has something to press with (the section is drawn only then).
    static bool available(const EngineFrame& f);
    // The Press section, drawn where the caller's cursor is.
    void draw(const EngineFrame& f, GuiActions& actions, float plot_height_px);
    // The mouse over the cell picture: `view` maps the picture's pixels (origin at its top-left corner, in
    // framebuffer pixels) to metres; (x_px, y_px) is the pointer in those pixels, `inside` whether it is over
    // the picture. Drags the probe while the left button is held.
    void handleMouse(const EngineFrame& f, GuiActions& actions, const render::ViewTransform& view, double x_px,
                     double y_px, bool inside, bool left_down);

private:
    void record(const EngineFrame& f);

    std::uint64_t run_id_ = ~std::uint64_t{0}, serial_ = 0;
    std::vector<double> strain_pct_, force_mN_;   // this run's plate curve
    float speed_m_s_ = 0.1f, target_strain_ = 0.5f, target_force_mN_ = 2.0f;
    bool probe_on_ = false, dragging_ = false;
};

}  // namespace cellsim::app::gui
