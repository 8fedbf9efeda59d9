#pragma once
// The live plots: turgor against time, X/X0 against time, and A/A0 against X/X0 with reference data.
#include <vector>

#include "app/engine_thread/engine_frame.hpp"
#include "app/gui/reference_curves.hpp"

namespace cellsim::app::gui {

// Stacks the three plots in the space left in the current window; each at least min_height_px tall.
void drawPlots(const EngineFrame& f, const std::vector<ReferenceCurve>& references, float min_height_px);

}  // namespace cellsim::app::gui
