#pragma once
// The strip above the cell: health light (green, or red with the failing check), the time step against its
// stability limit, the water balance, the engine speed, and the cost of a step split by phase
// (DESIGN lesson 5: cost next to accuracy).
#include "app/engine_thread/engine_frame.hpp"

namespace cellsim::app::gui {

void drawStatus(const EngineFrame& f, double ui_frames_per_second, bool recording, int recorded_frames);

}  // namespace cellsim::app::gui
